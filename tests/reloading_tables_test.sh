#!/usr/bin/env bash
# scripts/reloading_tables.py: the table of docs/validation/reloading/README.md comes out of the
# shipped sweep tables row for row, and the script refuses odd arguments.
# Usage: tests/reloading_tables_test.sh SOURCE_DIR
set -euo pipefail
SRC=$1
PY=/usr/bin/python3
D="$SRC/docs/validation/reloading"
fail() { echo "reloading tables: $*" >&2; exit 1; }
out=$("$PY" "$SRC/scripts/reloading_tables.py" "same, k_n = 150" "$D/sweep_same_kn150.tsv" \
  "opposite, k_n = 150" "$D/sweep_opposite_kn150.tsv" "same, k_n = 500" "$D/sweep_same_kn500.tsv" \
  "same, k_n = 1500" "$D/sweep_same_kn1500.tsv")
rows=$(printf '%s\n' "$out" | grep -c '^| same\|^| opposite') || true
[ "$rows" -eq 6 ] || fail "expected 6 rows, got $rows"
while IFS= read -r line; do
  grep -qxF -- "$line" "$D/README.md" || fail "README lacks the row: $line"
done <<< "$out"
if "$PY" "$SRC/scripts/reloading_tables.py" "only a label" > /dev/null 2>&1; then fail "an odd argument count was accepted"; fi
echo "reloading tables: README matches the shipped tables"
