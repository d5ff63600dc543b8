#!/usr/bin/env bash
# The smoke sweep as a Slurm job array on a real single-node Slurm: start the daemons, submit with
# scripts/slurm-sweep.sh, wait for the array and the aggregation, check sweep.tsv (four runs done),
# stop the daemons. Usage: tests/slurm_sweep_test.sh SHEARJAM_BINARY SOURCE_DIR
set -euo pipefail
BIN=$1; SRC=$2
# Starting the daemons needs root; elsewhere the test reports itself skipped (CTest's code 77).
[[ $(id -u) -eq 0 ]] || { echo "skipped: starting Slurm needs root"; exit 77; }
WORK=$(mktemp -d)
# The daemons stop whatever happens; the work folder stays on failure for the logs.
trap '"$SRC/tests/slurm_single_node.sh" stop' EXIT
"$SRC/tests/slurm_single_node.sh" start
chmod a+rx "$WORK"
SHEARJAM="$BIN" "$SRC/scripts/slurm-sweep.sh" "$SRC/cases/sweep_smoke.ini" "$WORK/sweep" | tee "$WORK/submit.txt"
for _ in $(seq 1 300); do
  [[ -z $(squeue -h -o %i 2>/dev/null) ]] && break
  sleep 1
done
if [[ -n $(squeue -h -o %i) ]]; then
  echo "jobs still queued after 300 s:" >&2; squeue >&2; exit 1
fi
[[ -f "$WORK/sweep/sweep.tsv" ]] || { echo "no sweep.tsv; logs:" >&2; cat "$WORK"/sweep/logs/* >&2; exit 1; }
done_rows=$(awk -F'\t' 'NR > 1 && $7 == "done"' "$WORK/sweep/sweep.tsv" | wc -l)
runs=$(awk -F'\t' 'NR > 1 && $7 == "done" {print $1}' "$WORK/sweep/sweep.tsv" | sort -u | wc -l)
if [[ $runs -ne 4 ]]; then
  echo "expected 4 finished runs in sweep.tsv, found $runs ($done_rows rows)" >&2
  cat "$WORK/sweep/sweep.tsv" "$WORK"/sweep/logs/* >&2
  exit 1
fi
echo "slurm sweep ok: $runs runs, $done_rows rows"
rm -rf "$WORK"
