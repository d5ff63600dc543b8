#!/usr/bin/env bash
# Does the step count per unit time grow with N while the suspension flows? For each N: stage +1 at
# phi (default 0.77, mu = inf) from the contact-free packing to strain G1; steps per unit time and
# per unit strain between strains G0 and G1, from the time series (a row every 5 steps). The
# contact-free start has no contacts for the first few per cent of strain: the default window
# 0.15-0.25 is one where the contact network is building up and the flow still goes on.
# Usage: bench/steps_per_time.sh ["N list"] [phi] [G0] [G1]
set -euo pipefail
SIZES=${1:-"250 500 1000 2000 4000"}; PHI=${2:-0.77}; G0=${3:-0.15}; G1=${4:-0.25}
BIN=${SHEARJAM:-$(dirname "$0")/../build/shearjam}
OUT=${KEEP:-$(mktemp -d)}
printf "N\tphi\tend\tsteps_per_time\tsteps_per_strain\tmean_shear_rate\tfactorizations_per_step\twall_s\n"
for n in $SIZES; do
  dir="$OUT/N$n"
  [[ -f "$dir/summary.json" ]] || "$BIN" run --quiet --overwrite --out "$dir" --set system.particles="$n" \
    --set system.area_fraction="$PHI" --set protocol.stage=1 --set protocol.max_strain="$G1" --set output.sample_steps=5
  /usr/bin/python3 - "$dir" "$n" "$PHI" "$G0" "$G1" <<'PY'
import json, sys
d, n, phi = sys.argv[1:4]
g0, g1 = float(sys.argv[4]), float(sys.argv[5])
rows = [l.rstrip("\n").split("\t") for l in open(f"{d}/timeseries.tsv")]
h = rows[0]; col = {k: h.index(k) for k in ("time", "strain", "steps", "factorizations")}
window = [r for r in rows[1:] if g0 <= abs(float(r[col["strain"]])) <= g1]
a, b = window[0], window[-1]
dt = float(b[col["time"]]) - float(a[col["time"]]); dg = abs(float(b[col["strain"]]) - float(a[col["strain"]]))
ds = int(b[col["steps"]]) - int(a[col["steps"]]); df = int(b[col["factorizations"]]) - int(a[col["factorizations"]])
s = json.load(open(f"{d}/summary.json"))
print(f"{n}\t{phi}\t{s['stages'][0]['end']}\t{ds / dt:.0f}\t{ds / dg:.0f}\t{dg / dt:.4f}\t{df / ds:.2f}\t{s['wall_seconds']:.1f}")
PY
done
