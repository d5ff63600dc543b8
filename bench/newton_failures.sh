#!/usr/bin/env bash
# What sets the BDF step while a mu = inf suspension flows: the Newton (nonlinear) failures, and
# what they come from. Runs stage +1 from the contact-free packing to the first jammed state or
# strain G for variants of the model and of the Newton matrix, and prints the solver counters:
# the Newton failures per accepted step say how often a step had to be retried with a smaller one.
# Variants: the defaults; the dense finite-difference Newton matrix ([integrator] newton_matrix,
# exact where the model's own matrix neglects dR/dy); more Newton iterations; a looser spring
# tolerance; a slow spring relaxation out of contact;
# a wider and no spring-engagement ramp; finite friction; no friction.
# Usage: bench/newton_failures.sh [N] [phi] [rtol] [G] ["seeds"]   (defaults 128 0.77 1e-3 0.6 "1 2")
set -euo pipefail
N=${1:-128}; PHI=${2:-0.77}; RTOL=${3:-1e-3}; G=${4:-0.6}; SEEDS=${5:-"1 2"}
BIN=${SHEARJAM:-$(dirname "$0")/../build/shearjam}
OUT=${KEEP:-$(mktemp -d)}
declare -A VARIANT=(
  [defaults]=""
  [finite_difference_newton]="integrator.newton_matrix=finite_difference"
  [newton_iterations_20]="integrator.max_nonlinear_iterations=20"
  [spring_scale_10]="integrator.scale_spring=10"
  [relaxation_time_1]="friction.relaxation_time=1"
  [engagement_1e-2]="friction.engagement_overlap=1e-2"
  [engagement_0]="friction.engagement_overlap=0"
  [mu_0.5]="effects.friction=0.5"
  [mu_0]="effects.friction=off"
)
ORDER="defaults finite_difference_newton newton_iterations_20 spring_scale_10 relaxation_time_1 engagement_1e-2 engagement_0 mu_0.5 mu_0"
printf "variant\tseed\tend\tstrain\tsteps\tnewton_failures\terror_test_failures\tnewton_failures_per_step\tjacobian_evals\trestarts\twall_s\n"
for v in $ORDER; do
  for seed in $SEEDS; do
    dir="$OUT/$v/seed$seed"
    sets=(--set system.particles="$N" --set system.area_fraction="$PHI" --set system.seed="$seed"
          --set protocol.stage=1 --set protocol.max_strain="$G" --set integrator.rtol="$RTOL")
    [[ -n "${VARIANT[$v]}" ]] && sets+=(--set "${VARIANT[$v]}")
    [[ -f "$dir/summary.json" ]] || "$BIN" run --quiet --overwrite --out "$dir" "${sets[@]}" >/dev/null
    /usr/bin/python3 - "$dir" "$v" "$seed" <<'PY'
import json, sys
d, v, seed = sys.argv[1:4]
s = json.load(open(f"{d}/summary.json")); c = s["solver"]; st = s["stages"][0]
print(f"{v}\t{seed}\t{st['end']}\t{st['strain']:.3f}\t{c['steps']}\t{c['nonlinear_failures']}\t{c['error_test_failures']}"
      f"\t{c['nonlinear_failures'] / c['steps']:.2f}\t{c['jacobian_evals']}\t{c['restarts']}\t{s['wall_seconds']:.1f}")
PY
  done
done
