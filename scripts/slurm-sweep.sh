#!/usr/bin/env bash
# Runs a sweep on a Slurm cluster as a job array: one array element per run of the manifest
# (`shearjam sweep --task K`), then one job that aggregates sweep.tsv once every element has ended.
# Finished runs are skipped and interrupted ones resumed, so submitting again continues a sweep.
# Usage: scripts/slurm-sweep.sh SWEEP.ini DIR [sbatch options, e.g. --partition=NAME --time=4:00:00]
# Prints the array's and the aggregation's job ids. Needs `shearjam` on PATH on the compute nodes, or
# SHEARJAM=/path/to/shearjam.
set -euo pipefail
if [[ $# -lt 2 ]]; then
  echo "usage: $0 SWEEP.ini DIR [sbatch options]" >&2
  exit 2
fi
SWEEP=$1; DIR=$2; shift 2
BIN=${SHEARJAM:-shearjam}
BIN=$(command -v "$BIN" || { echo "$0: $BIN not found (set SHEARJAM)" >&2; exit 2; })
"$BIN" sweep "$SWEEP" --out "$DIR" --plan-only
DIR=$(cd "$DIR" && pwd)
TASKS=$(( $(wc -l < "$DIR/manifest.tsv") - 1 ))
if [[ $TASKS -lt 1 ]]; then
  echo "$0: $DIR/manifest.tsv lists no runs" >&2
  exit 2
fi
# The log folder must exist before submitting: Slurm drops the output of jobs whose -o folder is missing.
mkdir -p "$DIR/logs"
ARRAY=$(sbatch --parsable "$@" --job-name=shearjam-sweep --array=0-$((TASKS - 1)) \
  -o "$DIR/logs/%A_%a.out" --wrap "\"$BIN\" sweep --task \$SLURM_ARRAY_TASK_ID --out \"$DIR\"")
AGGREGATE=$(sbatch --parsable "$@" --job-name=shearjam-aggregate --dependency=afterany:"$ARRAY" \
  -o "$DIR/logs/aggregate_%j.out" --wrap "\"$BIN\" sweep --aggregate --out \"$DIR\"")
echo "array $ARRAY ($TASKS runs), aggregation $AGGREGATE; results in $DIR/sweep.tsv"
