// Compiled by tests/layer_build_test.sh against the integrate layer's include tree: a layer it uses
// (core) and its own headers are there, so this compiles.
#include "shearjam/core/Types.hpp"
#include "shearjam/integrate/OdeSystem.hpp"
