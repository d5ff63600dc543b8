#!/usr/bin/env bash
# scripts/validation_report.py, the one command behind docs/validation.md's tables and figures:
#  1. the shipped tables (docs/validation/sweep_*.tsv) give the document's results table;
#  2. on a small campaign (N = 16, a reversal sweep with a zero-stress stage and a friction
#     sweep) it rewrites a document's tables (run counts, Wilson intervals, the fixed-interval
#     Z_min, the zero-stress stages at rest) and draws Figs. 2-5, and --check then holds and fails
#     once a cell is changed;
#  3. the same reversal sweep as second_jam (Figs. 2 and 4, the tables of both jammed states):
#     scripts/jammed_states.py ships its small data folder, and the report from that folder gives
#     the same tables and the same Figs. 2 and 4, pixel for pixel, as from the run folders;
#  4. the scripts read older tables' rows (a zero-stress stage marked jammed) as at rest, and
#     scripts/phi_sj.py finds phi_SJ and its interval where the jam fraction and its Wilson
#     bounds cross 1/2.
# Usage: tests/validation_report_test.sh SHEARJAM_BINARY SOURCE_DIR
set -euo pipefail
BIN=$1; SRC=$2
PY=/usr/bin/python3
WORK=$(mktemp -d)
trap 'rm -rf "$WORK"' EXIT
fail() { echo "validation report: $*" >&2; exit 1; }

"$PY" "$SRC/scripts/validation_report.py" "$SRC/docs/validation" --doc "$SRC/docs/validation.md" --check

mkdir -p "$WORK/data"
cat > "$WORK/mu_inf.ini" <<'INI'
[sweep]
case =
particles = 16
area_fraction = 0.77 0.86
seed = 1 2
set = protocol.max_strain=0.3
INI
cat > "$WORK/friction.ini" <<'INI'
[sweep]
case =
particles = 16
area_fraction = 0.80
friction = 0.5
seed = 1
set = protocol.stage=1
set = protocol.max_strain=0.05
INI
cat > "$WORK/frictionless.ini" <<'INI'
[sweep]
case =
particles = 16
area_fraction = 0.86
friction = off
seed = 1
set = protocol.max_strain=0.3
INI
"$BIN" sweep "$WORK/mu_inf.ini" --out "$WORK/data/mu_inf" --jobs 2 2>/dev/null
"$BIN" sweep "$WORK/frictionless.ini" --out "$WORK/data/frictionless" --jobs 2 2>/dev/null
"$BIN" sweep "$WORK/friction.ini" --out "$WORK/data/friction" --jobs 2 2>/dev/null
ln -s "$WORK/data/mu_inf" "$WORK/data/second_jam"
printf '# Doc\n\n<!-- begin generated tables -->\nstale\n<!-- end generated tables -->\n\nkept\n<!-- begin generated jammed states -->\nstale\n<!-- end generated jammed states -->\n<!-- begin generated frictionless -->\nstale\n<!-- end generated frictionless -->\n' > "$WORK/doc.md"
"$PY" "$SRC/scripts/validation_report.py" "$WORK/data" --doc "$WORK/doc.md" --figures "$WORK/figs" > "$WORK/out.txt"
doc=$(cat "$WORK/doc.md")
grep -q "stale" <<< "$doc" && fail "the old tables were not replaced"
grep -q "^kept$" <<< "$doc" || fail "text after the tables was lost"
row=$(grep "^| inf | 0.86 | 2 |" <<< "$doc") || fail "no row for mu = inf, phi = 0.86 over 2 runs:"$'\n'"$doc"
# Both runs at 0.86 jam at once: 2/2 with the Wilson interval [0.34, 1.00].
grep -q "| 2/2 \[0.34, 1.00\] |" <<< "$row" || fail "jam fraction without its Wilson interval: $row"
grep -q "± [0-9.e-]* (2)" <<< "$row" || fail "a mean without its run count: $row"
grep -q "not in data" <<< "$row" && fail "the fixed-interval Z_min of a new sweep is missing: $row"
grep -q "Fixed strain interval of Z_min: 0.01." <<< "$doc" || fail "the Z_min interval is not stated"
grep -q "sigma = 0 stages at rest" <<< "$doc" || fail "no column for the zero-stress stages"
grep -q "^| 0.5 | 0.80 | 1 |" <<< "$doc" || fail "no row for the friction sweep"
frictionless=$(sed -n '/begin generated frictionless/,/end generated frictionless/p' "$WORK/doc.md")
grep -q "^| 0 | 0.86 | 1 |" <<< "$frictionless" || fail "no frictionless block:"$'\n'"$frictionless"
grep -q "^| 0 | 0.86 |" <<< "$(sed -n '/begin generated tables/,/end generated tables/p' "$WORK/doc.md")" &&
  fail "the frictionless sweep was pooled into the first campaign's table"
grep -q "| phi (mu = inf) | jammed runs pooled |" <<< "$doc" || fail "no anisotropy table from the run folders"
for f in fig2 fig3 fig4 fig5 fig6; do
  for ext in png pdf; do [[ -s "$WORK/figs/$f.$ext" ]] || fail "no $f.$ext"; done
done
states=$(sed -n '/begin generated jammed states/,/end generated jammed states/p' "$WORK/doc.md")
grep -q "| phi (mu = inf) | anisotropy, first jammed (runs; axis) |" <<< "$states" || fail "no table of both jammed states"
grep -q "^| 0.86 | [0-9.]* (2; [0-9]*) | [0-9.]* (2; [0-9]*) | [0-9.]* ± [0-9.]* (2) |" <<< "$states" ||
  fail "no anisotropy of both states and overlap over the 2 runs at phi = 0.86:"$'\n'"$states"

mkdir -p "$WORK/shipped"
cp "$WORK/data/mu_inf/sweep.tsv" "$WORK/shipped/sweep_mu_inf.tsv"
cp "$WORK/data/friction/sweep.tsv" "$WORK/shipped/sweep_friction.tsv"
cp "$WORK/data/frictionless/sweep.tsv" "$WORK/shipped/sweep_frictionless.tsv"
"$PY" "$SRC/scripts/jammed_states.py" "$WORK/data/second_jam" --out "$WORK/shipped/second_jam" --phi 0.77 0.86 > /dev/null
[[ -d "$WORK/shipped/second_jam/runs" ]] && fail "the shipped data folder holds run folders"
ls "$WORK/shipped/second_jam/networks/"*phi0.86*.tsv > /dev/null || fail "no network file at phi = 0.86"
cp "$WORK/doc.md" "$WORK/doc_shipped.md"
"$PY" "$SRC/scripts/validation_report.py" "$WORK/shipped" --doc "$WORK/doc_shipped.md" --figures "$WORK/figs_shipped" > /dev/null
cmp -s "$WORK/doc.md" "$WORK/doc_shipped.md" || fail "the shipped data give other tables: $(diff "$WORK/doc.md" "$WORK/doc_shipped.md")"
for f in fig2 fig4 fig6; do
  cmp -s "$WORK/figs/$f.png" "$WORK/figs_shipped/$f.png" || fail "$f from the shipped data differs from $f from the runs"
done

"$PY" "$SRC/scripts/validation_report.py" "$WORK/data" --doc "$WORK/doc.md" --check > /dev/null
sed -i 's/^| inf | 0.86 | 2 |/| inf | 0.86 | 3 |/' "$WORK/doc.md"
if "$PY" "$SRC/scripts/validation_report.py" "$WORK/data" --doc "$WORK/doc.md" --check 2> "$WORK/err"; then
  fail "--check passed a document whose table was changed"
fi
grep -q "differ" "$WORK/err" || fail "--check did not say why: $(cat "$WORK/err")"

"$PY" - "$SRC/scripts" <<'PY'
import sys
sys.path.insert(0, sys.argv[1])
from phi_sj import threshold
# phi_SJ where half the runs jam, and where the Wilson bounds cross 1/2: N = 250's grid.
assert threshold({0.74: (0, 10), 0.75: (3, 10), 0.76: (10, 10)}) == ["0.7529", "0.7468", "0.7564"], \
    threshold({0.74: (0, 10), 0.75: (3, 10), 0.76: (10, 10)})
# A grid whose lowest point already has half jamming bounds phi_SJ from above only.
assert threshold({0.76: (5, 10), 0.77: (10, 10)})[0] == "< 0.76"
assert threshold({0.76: (0, 10), 0.77: (1, 10)}) == ["> 0.77", "> 0.77", "> 0.77"]
from figures import at_rest, jammed, zmin_every_step, zmin_fixed_interval
from validation_tables import wilson
# An older table's zero-stress stage that stopped: jammed 1, end jammed, no at_rest column.
old = {0: {"stress": "1", "jammed": "1", "end": "jammed", "Z_min": "0"},
       1: {"stress": "0", "jammed": "1", "end": "jammed", "Z_min": "2.5"}}
assert jammed(old, 0) and not at_rest(old, 0)
assert at_rest(old, 1) and not jammed(old, 1)
assert zmin_every_step(old[1]) == 2.5 and zmin_fixed_interval(old[1]) != zmin_fixed_interval(old[1])  # nan
new = {1: {"stress": "0", "jammed": "0", "end": "at_rest", "at_rest": "1", "Z_min": "2.6",
           "Z_min_every_step": "2.4", "Z_min_strain_interval": "0.01"}}
assert at_rest(new, 1) and not jammed(new, 1)
assert zmin_fixed_interval(new[1]) == 2.6 and zmin_every_step(new[1]) == 2.4
# Wilson intervals (95 %): 0/8 -> [0, 0.324], 5/8 -> [0.306, 0.863], 8/8 -> [0.676, 1].
for (k, n), (lo, hi) in {(0, 8): (0.0, 0.3244), (5, 8): (0.3057, 0.8632), (8, 8): (0.6756, 1.0)}.items():
    a, b = wilson(k, n)
    assert abs(a - lo) < 1e-3 and abs(b - hi) < 1e-3, (k, n, a, b)
PY
echo "validation report ok"
