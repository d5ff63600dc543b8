#!/usr/bin/env bash
# Installs the Debian 12 packages shearjam builds against, and python3-matplotlib for
# scripts/figures.py and a single-node Slurm for the job-array test (needs root or sudo).
set -euo pipefail
SUDO=""
if [[ $(id -u) -ne 0 ]]; then SUDO="sudo"; fi
$SUDO apt-get update
DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y --no-install-recommends \
  g++ cmake make git ca-certificates \
  libsundials-dev libsuitesparse-dev libeigen3-dev libboost-program-options-dev \
  libgtest-dev libbenchmark-dev nlohmann-json3-dev python3-matplotlib \
  slurmctld slurmd slurm-client munge
