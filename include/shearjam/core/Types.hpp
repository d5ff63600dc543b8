#pragma once
// Scalar and index types used everywhere in shearjam.
#include <cstddef>

namespace shearjam {
using Real = double;
using Index = std::ptrdiff_t;
}  // namespace shearjam
