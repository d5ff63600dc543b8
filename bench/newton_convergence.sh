#!/usr/bin/env bash
# Newton's convergence coefficient ([integrator] newton_convergence, CVODE's nonlinear convergence
# coefficient): does a tighter test cost steps, and does the looser one let states through that
# do not solve the step? For each coefficient and seed, the case file CASE (default: stage +1 to
# the first jam or strain 2) at N and phi; per run the end of every stage, its strain, Z, steps,
# Newton iterations and failures, and the CPU seconds.
# Usage: bench/newton_convergence.sh [N] [phi] ["coefficients"] ["seeds"]   (250 0.77 "0.1 0.01" "1 2 3 4 5 6 7 8")
# Environment: CASE (a case file; default none: stage +1, max_strain 2), SET (extra key=value
# overrides, space separated), JOBS (runs at a time, default 1), KEEP (keep the runs in that folder).
set -euo pipefail
N=${1:-250}; PHI=${2:-0.77}; COEFS=${3:-"0.1 0.01"}; SEEDS=${4:-"1 2 3 4 5 6 7 8"}
BIN=${SHEARJAM:-$(dirname "$0")/../build/shearjam}
OUT=${KEEP:-$(mktemp -d)}
one_run() {  # coefficient seed
  local dir="$OUT/c$1-s$2" args=()
  [[ -f "$dir/summary.json" ]] && return 0
  if [[ -n "${CASE:-}" ]]; then args+=("$CASE"); else args+=(--set protocol.stage=1 --set protocol.max_strain=2); fi
  for kv in ${SET:-}; do args+=(--set "$kv"); done
  mkdir -p "$OUT"
  /usr/bin/time -f "%U %S" -o "$dir.cpu" "$BIN" run --quiet --overwrite --out "$dir" "${args[@]}" \
    --set system.particles="$N" --set system.area_fraction="$PHI" --set system.seed="$2" \
    --set integrator.newton_convergence="$1" >/dev/null 2>&1 || true
}
export -f one_run
export BIN OUT N PHI CASE SET
for c in $COEFS; do for s in $SEEDS; do echo "$c $s"; done; done | xargs -P "${JOBS:-1}" -n 2 bash -c 'one_run "$@"' _
printf "coefficient\tseed\tstage ends\tstrains\tZ\tsteps\tnewton_iterations\tnewton_failures\tcpu_s\n"
for c in $COEFS; do
  for s in $SEEDS; do
    /usr/bin/python3 - "$OUT/c$c-s$s" "$c" "$s" <<'PY'
import json, sys
d, c, s = sys.argv[1:4]
try:
    r = json.load(open(f"{d}/summary.json"))
except OSError:
    print(f"{c}\t{s}\tfailed"); sys.exit()
st = r["stages"]; v = r["solver"]
cpu = sum(float(x) for x in open(f"{d}.cpu").read().split()[-2:])
ends = ",".join(x["end"] for x in st)
strains = ",".join(f"{x['strain']:.4f}" for x in st)
zs = ",".join(f"{x['Z']:.3f}" for x in st)
print(f"{c}\t{s}\t{ends}\t{strains}\t{zs}\t{v['steps']}\t{v['nonlinear_iterations']}\t{v['nonlinear_failures']}\t{cpu:.1f}")
PY
  done
done
