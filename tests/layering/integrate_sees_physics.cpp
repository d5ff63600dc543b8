// Compiled by tests/layer_build_test.sh against the integrate layer's include tree: integrate may
// not use physics (docs/architecture.md), so the header is not there and this must fail to compile.
#include "shearjam/physics/PairGeometry.hpp"
