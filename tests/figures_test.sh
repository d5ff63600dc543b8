#!/usr/bin/env bash
# scripts/figures.py writes every figure, PNG and PDF, from a real run and a real sweep:
# a reversal run of 32 discs (fig2, fig4) and the smoke sweep (fig3, fig4 pooled, fig5).
# Usage: tests/figures_test.sh SHEARJAM_BINARY SOURCE_DIR
set -euo pipefail
BIN=$1; SRC=$2
WORK=$(mktemp -d)
trap 'rm -rf "$WORK"' EXIT
"$BIN" run --quiet --set system.particles=32 --set system.area_fraction=0.78 --out "$WORK/run"
"$BIN" sweep "$SRC/cases/sweep_smoke.ini" --out "$WORK/sweep" --jobs 2 2>/dev/null
check() {
  /usr/bin/python3 "$SRC/scripts/figures.py" "$1" "$2" --out "$WORK/$3"
  for ext in png pdf; do
    [[ -s "$WORK/$3.$ext" ]] || { echo "no $3.$ext" >&2; exit 1; }
  done
}
check fig2 "$WORK/run" fig2
check fig4 "$WORK/run" fig4_run
check fig3 "$WORK/sweep" fig3
check fig4 "$WORK/sweep" fig4_sweep
check fig5 "$WORK/sweep" fig5
# A sweep without mu = 0 runs has no fig6: a clear error, exit 2.
set +e
/usr/bin/python3 "$SRC/scripts/figures.py" fig6 "$WORK/sweep" --out "$WORK/fig6" 2> "$WORK/err"
status=$?
set -e
[[ $status -eq 2 ]] && grep -q "no mu = 0 runs" "$WORK/err" || { echo "fig6 without mu = 0 runs: status $status" >&2; exit 1; }
echo "figures ok"
