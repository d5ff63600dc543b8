#!/usr/bin/env bash
# Which tolerance is loose enough? Single trajectories are chaotic, so compare ensembles: for each
# rtol (scales at their defaults), area fraction and seed, stage 1 (stress +1) to the first jammed
# state or the strain cap; then the ensemble mean and standard error of what users report (the
# first jamming strain, Z and sigma_xy/P of the jammed state) and the cost, per rtol, against the
# tightest rtol listed.
# Usage: bench/tolerance_ensemble.sh [N] [mu] ["phis"] ["rtols", tightest last] [seeds] [max_strain]
# Extra `key=value` overrides in the environment variable SET (space separated); JOBS runs that
# many at a time (default 1); KEEP keeps the runs in that folder (finished ones are not rerun).
set -euo pipefail
N=${1:-250}; MU=${2:-inf}; PHIS=${3:-"0.77 0.80"}; RTOLS=${4:-"1e-3 1e-4 1e-5 1e-7"}; SEEDS=${5:-8}
CAP=${6:-2}
BIN=${SHEARJAM:-$(dirname "$0")/../build/shearjam}
OUT=${KEEP:-$(mktemp -d)}
EXTRA=()
for kv in ${SET:-}; do EXTRA+=(--set "$kv"); done
one_run() {  # phi rtol seed
  local dir="$OUT/$1-$2-$3"
  [[ -f "$dir/summary.json" ]] && return 0
  "$BIN" run --quiet --overwrite --out "$dir" --set system.particles="$N" --set system.area_fraction="$1" \
    --set system.seed="$3" --set effects.friction="$MU" --set protocol.stage=1 \
    --set protocol.max_strain="$CAP" --set integrator.rtol="$2" "${EXTRA[@]}"
}
export -f one_run
export BIN OUT N MU CAP
export EXTRA_ARGS="${EXTRA[*]:-}"
for phi in $PHIS; do
  for rtol in $RTOLS; do
    for seed in $(seq 1 "$SEEDS"); do echo "$phi $rtol $seed"; done
  done
done | xargs -P "${JOBS:-1}" -L1 bash -c 'EXTRA=($EXTRA_ARGS); one_run "$@"' _
/usr/bin/python3 - "$OUT" "$PHIS" "$RTOLS" "$SEEDS" <<'PY'
import json, math, sys
out, phis, rtols, seeds = sys.argv[1], sys.argv[2].split(), sys.argv[3].split(), int(sys.argv[4])
def stats(v):
    if not v: return float("nan"), float("nan")
    m = sum(v) / len(v)
    se = math.sqrt(sum((x - m) ** 2 for x in v) / (len(v) - 1) / len(v)) if len(v) > 1 else float("nan")
    return m, se
print("phi\trtol\tjammed\tgamma_J\tZ\tsigma_xy/P\tsteps\twall_s\tagrees_with_tightest")
for phi in phis:
    rows = {}
    for rtol in rtols:
        runs = [json.load(open(f"{out}/{phi}-{rtol}-{s}/summary.json")) for s in range(1, seeds + 1)]
        jammed = [r["stages"][0] for r in runs if r["stages"][0]["jammed"]]
        rows[rtol] = dict(n=len(jammed), g=stats([abs(j["strain"]) for j in jammed]),
                          z=stats([j["Z"] for j in jammed]), a=stats([j["sigma_xy_over_P"] for j in jammed]),
                          steps=sum(r["solver"]["steps"] for r in runs) / len(runs),
                          wall=sum(r["wall_seconds"] for r in runs) / len(runs))
    ref = rows[rtols[-1]]
    for rtol in rtols:
        r = rows[rtol]
        agree = all(abs(r[k][0] - ref[k][0]) <= math.hypot(r[k][1], ref[k][1]) for k in "gza")
        f = lambda s: "%.4f ± %.4f" % s
        print(f"{phi}\t{rtol}\t{r['n']}/{seeds}\t{f(r['g'])}\t{f(r['z'])}\t{f(r['a'])}\t{r['steps']:.0f}\t{r['wall']:.1f}\t{agree}")
PY
