#!/usr/bin/env bash
# The paper's rule for the contact stiffness (model.md §4): the smallest k_n whose largest overlap
# stays below 2 % of a. For each k_n, area fraction and seed: stage 1 (stress +1) until jammed or
# until the strain cap, mu = inf, k_t = k_n / 2. Prints one row per run: k_n, phi, seed, jammed, the
# stage's strain, the initial configuration's largest overlap, the largest overlap over every time-series sample of the stage (summary.json's
# max_overlap is the stage's last state), steps, wall seconds.
# Usage: bench/stiffness_scan.sh [N] [max_strain] ["k_n values"] ["phi values"] ["seeds"]
set -euo pipefail
N=${1:-128}; CAP=${2:-1}; KNS=${3:-"100 200 500 1000 2000"}; PHIS=${4:-"0.77 0.80 0.84"}; SEEDS=${5:-"1 2 3"}
BIN=${SHEARJAM:-$(dirname "$0")/../build/shearjam}
OUT=$(mktemp -d)
trap 'rm -rf "$OUT"' EXIT
printf "k_n\tphi\tseed\tjammed\tstrain\tinitial_overlap\tmax_overlap\tsteps\twall_s\n"
for kn in $KNS; do
  for phi in $PHIS; do
    for seed in $SEEDS; do
      dir="$OUT/$kn-$phi-$seed"
      "$BIN" run --quiet --out "$dir" --set system.particles="$N" --set system.area_fraction="$phi" \
        --set system.seed="$seed" --set contact.normal_stiffness="$kn" --set protocol.stage=1 \
        --set protocol.max_strain="$CAP"
      python3 - "$dir" "$kn" "$phi" "$seed" <<'PY'
import csv, json, sys
s = json.load(open(sys.argv[1] + "/summary.json")); st = s["stages"][0]
rows = csv.DictReader(open(sys.argv[1] + "/timeseries.tsv"), delimiter="\t")
overlaps = [float(r["max_overlap"]) for r in rows]
print("\t".join(str(x) for x in sys.argv[2:5] + [st["jammed"], "%.4f" % st["strain"], "%.4f" % overlaps[0],
      "%.4f" % max(overlaps),
      s["solver"]["steps"], "%.1f" % s["wall_seconds"]]))
PY
    done
  done
done
