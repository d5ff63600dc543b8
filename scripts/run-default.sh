#!/usr/bin/env bash
# Installs the dependencies, builds (Release) and runs the default case into ./out.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/install-deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
cmake --build build -j"$(nproc)" --target shearjam
# --overwrite: running the script again replaces the previous default run in ./out.
./build/shearjam run --out out --overwrite "$@"
