#!/usr/bin/env bash
# What contact events cost under each way of handling them ([integrator] contact_events): stage 1
# (stress +1) to the first jammed state or the strain cap, for each variant and seed; then per
# variant the mean steps per event (the figure of merit: summary.json's stages[0].work), steps per
# unit strain, Newton failures, error-test failures and Newton setups per step, restarts, and wall
# time. Single trajectories are chaotic: read ensembles, not one run.
# Usage: bench/event_handling.sh [N] [phi] ["variants"] [seeds] [max_strain] [rtol]
# A variant is a contact_events value, optionally with extra settings after a colon:
# "inside located located:integrator.event_step_ratio=0.3". SET adds `key=value` overrides to every
# run; JOBS runs that many at a time; KEEP keeps the runs in that folder (finished ones are reused).
set -euo pipefail
N=${1:-250}; PHI=${2:-0.77}; VARIANTS=${3:-"inside located"}; SEEDS=${4:-4}; CAP=${5:-2}; RTOL=${6:-1e-4}
BIN=${SHEARJAM:-$(dirname "$0")/../build/shearjam}
OUT=${KEEP:-$(mktemp -d)}
one_run() {  # variant seed
  local variant=${1%%:*} extra=() dir="$OUT/${1//[:=]/_}-$2"
  [[ "$1" == *:* ]] && for kv in ${1#*:}; do extra+=(--set "$kv"); done
  for kv in ${SET:-}; do extra+=(--set "$kv"); done
  [[ -f "$dir/summary.json" ]] && return 0
  "$BIN" run --quiet --overwrite --out "$dir" --set system.particles="$N" --set system.area_fraction="$PHI" \
    --set system.seed="$2" --set protocol.stage=1 --set protocol.max_strain="$CAP" \
    --set integrator.rtol="$RTOL" --set integrator.contact_events="$variant" "${extra[@]}"
}
export -f one_run
export BIN OUT N PHI CAP RTOL SET
for v in $VARIANTS; do for seed in $(seq 1 "$SEEDS"); do echo "$v $seed"; done; done |
  xargs -P "${JOBS:-1}" -L1 bash -c 'one_run "$@"' _
/usr/bin/python3 - "$OUT" "$VARIANTS" "$SEEDS" <<'PY'
import json, math, sys
out, variants, seeds = sys.argv[1], sys.argv[2].split(), int(sys.argv[3])
def mean_se(v):
    m = sum(v) / len(v)
    se = math.sqrt(sum((x - m) ** 2 for x in v) / (len(v) - 1) / len(v)) if len(v) > 1 else float("nan")
    return "%.3g ± %.2g" % (m, se)
print("variant\tjammed\tsteps/event\tsteps/strain\tnewton_fail/step\terr_fail/step\tsetups/step\trestarts/step\twall_s")
for v in variants:
    dirs = [f"{out}/{v.replace(':', '_').replace('=', '_')}-{s}" for s in range(1, seeds + 1)]
    st = [json.load(open(d + "/summary.json"))["stages"][0] for d in dirs]
    walls = [json.load(open(d + "/summary.json"))["wall_seconds"] for d in dirs]
    w = [s["work"] for s in st]
    per = lambda k: mean_se([x[k] / max(x["steps"], 1) for x in w])
    print("\t".join([v, f"{sum(s['jammed'] for s in st)}/{seeds}", mean_se([x["steps_per_event"] for x in w]),
                     mean_se([x["steps"] / max(abs(s["strain"]), 1e-12) for x, s in zip(w, st)]),
                     per("nonlinear_failures"), per("error_test_failures"), per("linear_setups"), per("restarts"),
                     mean_se(walls)]))
PY
