#!/bin/sh
# Random damage to a real checkpoint, 10^4 mutants by default: each must be refused (exit
# status 2 of `shearjam run --resume`) or resume to the result of the run that never stopped.
# Prints the counts (refused / resumed identical / resumed to another result); exits non-zero on
# any silent difference or on anything but a refusal.
#   scripts/fuzz-checkpoint.sh [BUILD_DIR] [MUTANTS] [SEED]
set -eu
build=${1:-build}
SHEARJAM_CHECKPOINT_MUTANTS=${2:-10000} SHEARJAM_CHECKPOINT_SEED=${3:-21} \
  exec "$build/shearjam_tests" --gtest_filter='Cli.CheckpointMutantsAreRefusedOrResumeToTheSameResult'
