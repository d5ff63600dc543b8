#pragma once
// The ODE state: x, y, theta of every particle | a fixed-capacity block of spring slots | strain.
// Positions and angles are unwrapped (numerics.md: never wrap inside the state).
#include "shearjam/core/Types.hpp"

namespace shearjam {

struct StateLayout {
  Index particles = 0;
  Index springCapacity = 0;  // 0 when the scene has no friction

  Index size() const { return 3 * particles + springCapacity + 1; }
  Index x(Index i) const { return 3 * i; }
  Index y(Index i) const { return 3 * i + 1; }
  Index angle(Index i) const { return 3 * i + 2; }
  Index spring(Index slot) const { return 3 * particles + slot; }
  Index strain() const { return 3 * particles + springCapacity; }
};

}  // namespace shearjam
