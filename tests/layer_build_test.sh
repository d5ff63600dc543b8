#!/usr/bin/env bash
# The build enforces the layers: a source of the integrate layer compiles against integrate's include
# tree when it includes a layer integrate uses, and fails to compile when it includes physics.
# Usage: tests/layer_build_test.sh BUILD_DIR
set -u
build=$1
log=$(mktemp)
trap 'rm -f "$log"' EXIT
if ! cmake --build "$build" --target shearjam_layer_probe_allowed >"$log" 2>&1; then
  cat "$log"; echo "FAIL: an include of a layer that integrate uses did not compile"; exit 1
fi
if cmake --build "$build" --target shearjam_layer_probe_upward >"$log" 2>&1; then
  echo "FAIL: integrate included a physics header and compiled: the build does not enforce the layers"; exit 1
fi
if ! grep -q 'shearjam/physics/PairGeometry.hpp: No such file' "$log"; then
  cat "$log"; echo "FAIL: the upward include failed, but not because the header was out of reach"; exit 1
fi
echo "an include of a layer integrate may not use fails to compile:"
grep -m1 'No such file' "$log"
