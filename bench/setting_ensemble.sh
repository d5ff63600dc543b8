#!/usr/bin/env bash
# One case-file key over several values and seeds: per run the end, strain and Z of every stage,
# the steps, events, steps per event, Newton iterations, failures and rejected cycles, the longest
# stretch where the sampled shear rate and the strain disagree (bench/stalled_samples.py) and the
# CPU seconds.
# Usage: bench/setting_ensemble.sh KEY "values" [N] [phi] ["seeds"]
#   e.g. bench/setting_ensemble.sh integrator.newton_max_rate "0 0.9" 250 0.77 "1 2 3 4 5 6 7 8"
# Environment: CASE (a case file; default none: stage +1, max_strain 2), SET (extra key=value
# overrides, space separated), JOBS (runs at a time, default 1), KEEP (keep the runs in that folder).
set -euo pipefail
KEY=$1; VALUES=$2; N=${3:-250}; PHI=${4:-0.77}; SEEDS=${5:-"1 2 3 4 5 6 7 8"}
BIN=${SHEARJAM:-$(dirname "$0")/../build/shearjam}
STALLS=$(dirname "$0")/stalled_samples.py
OUT=${KEEP:-$(mktemp -d)}
one_run() {  # value seed
  local dir="$OUT/v$1-s$2" args=()
  [[ -f "$dir/summary.json" ]] && return 0
  if [[ -n "${CASE:-}" ]]; then args+=("$CASE"); else args+=(--set protocol.stage=1 --set protocol.max_strain=2); fi
  for kv in ${SET:-}; do args+=(--set "$kv"); done
  mkdir -p "$OUT"
  /usr/bin/time -f "%U %S" -o "$dir.cpu" "$BIN" run --quiet --overwrite --out "$dir" "${args[@]}" \
    --set system.particles="$N" --set system.area_fraction="$PHI" --set system.seed="$2" \
    --set "$KEY=$1" >/dev/null 2>&1 || true
}
export -f one_run
export BIN OUT N PHI CASE SET KEY
for v in $VALUES; do for s in $SEEDS; do echo "$v $s"; done; done | xargs -P "${JOBS:-1}" -n 2 bash -c 'one_run "$@"' _
printf "%s\tseed\tstage ends\tstrains\tZ\tsteps\tevents\tsteps_per_event\tnewton_iterations\tnewton_failures\tnewton_cycles\tlongest_disagreement_t0\tcpu_s\n" "$KEY"
for v in $VALUES; do
  for s in $SEEDS; do
    /usr/bin/python3 - "$OUT/v$v-s$s" "$v" "$s" "$("$STALLS" "$OUT/v$v-s$s/timeseries.tsv" 2>/dev/null | cut -f3)" <<'PY'
import json, sys
d, v, s, stall = sys.argv[1:5]
try:
    r = json.load(open(f"{d}/summary.json"))
except OSError:
    print(f"{v}\t{s}\tfailed"); sys.exit()
st = r["stages"]; w = r["solver"]
cpu = sum(float(x) for x in open(f"{d}.cpu").read().split()[-2:])
events = sum(x["work"]["events"] for x in st)
ends = ",".join(x["end"] for x in st)
strains = ",".join(f"{x['strain']:.4f}" for x in st)
zs = ",".join(f"{x['Z']:.3f}" for x in st)
print(f"{v}\t{s}\t{ends}\t{strains}\t{zs}\t{w['steps']}\t{events}\t{w['steps'] / max(events, 1):.3f}\t"
      f"{w['nonlinear_iterations']}\t{w['nonlinear_failures']}\t{w.get('newton_cycles', 0)}\t{stall}\t{cpu:.1f}")
PY
  done
done
