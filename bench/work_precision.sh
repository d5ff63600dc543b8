#!/usr/bin/env bash
# Work-precision: the strain to the first jammed state and what it costs, as the relative tolerance
# tightens (one configuration, stage 1 only). Usage: bench/work_precision.sh [N] [phi] [seed] [mu]
# Prints one row per tolerance: rtol, jammed, strain, steps, rhs, factorizations, Newton failures,
# error-test failures, wall seconds.
set -euo pipefail
N=${1:-64}; PHI=${2:-0.82}; SEED=${3:-1}; MU=${4:-inf}
BIN=${SHEARJAM:-$(dirname "$0")/../build/shearjam}
OUT=$(mktemp -d)
printf "rtol\tjammed\tstrain\tsteps\trhs_evals\tfactorizations\tnonlinear_failures\terror_test_failures\twall_s\n"
for rtol in 1e-3 1e-4 1e-5 1e-6 1e-7; do
  "$BIN" run --quiet --out "$OUT/$rtol" --set system.particles="$N" --set system.area_fraction="$PHI" \
    --set system.seed="$SEED" --set effects.friction="$MU" --set protocol.stage=1 --set integrator.rtol="$rtol"
  python3 - "$OUT/$rtol/summary.json" "$rtol" <<'PY'
import json, sys
s = json.load(open(sys.argv[1])); st = s["stages"][0]; v = s["solver"]
print("\t".join(str(x) for x in [sys.argv[2], st["jammed"], "%.6f" % st["strain"], v["steps"], v["rhs_evals"],
      v["factorizations"], v["nonlinear_failures"], v["error_test_failures"], "%.2f" % s["wall_seconds"]]))
PY
done
rm -rf "$OUT"
