#!/usr/bin/env bash
# How much should CVODE cut the step after a Newton convergence failure ([integrator]
# step_ratio_after_newton_failure, CVODE's eta_cf)? Stage +1 from the contact-free packing to the
# first jam or strain G at phi (mu = inf), for each ratio and seed; steps and factorisations per
# unit strain (the runs end at different strains when one jams first).
# Usage: bench/newton_step_ratio.sh [N] [phi] [G] ["ratios"] ["seeds"]   (defaults 250 0.77 0.4 "0.25 0.5 0.7" "1 2 3 4 5")
set -euo pipefail
N=${1:-250}; PHI=${2:-0.77}; G=${3:-0.4}; RATIOS=${4:-"0.25 0.5 0.7"}; SEEDS=${5:-"1 2 3 4 5"}
BIN=${SHEARJAM:-$(dirname "$0")/../build/shearjam}
OUT=${KEEP:-$(mktemp -d)}
printf "ratio\tseed\tend\tstrain\tsteps\tnewton_failures\tsteps_per_strain\tfactorizations_per_strain\twall_s\n"
for ratio in $RATIOS; do
  for seed in $SEEDS; do
    dir="$OUT/ratio$ratio/seed$seed"
    [[ -f "$dir/summary.json" ]] || "$BIN" run --quiet --overwrite --out "$dir" --set system.particles="$N" \
      --set system.area_fraction="$PHI" --set system.seed="$seed" --set protocol.stage=1 \
      --set protocol.max_strain="$G" --set integrator.step_ratio_after_newton_failure="$ratio" >/dev/null
    /usr/bin/python3 - "$dir" "$ratio" "$seed" <<'PY'
import json, sys
d, ratio, seed = sys.argv[1:4]
s = json.load(open(f"{d}/summary.json")); c = s["solver"]; st = s["stages"][0]; g = abs(st["strain"])
print(f"{ratio}\t{seed}\t{st['end']}\t{g:.3f}\t{c['steps']}\t{c['nonlinear_failures']}\t{c['steps'] / g:.0f}"
      f"\t{c['factorizations'] / g:.0f}\t{s['wall_seconds']:.1f}")
PY
  done
done
