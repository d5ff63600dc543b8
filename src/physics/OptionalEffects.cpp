#include "shearjam/physics/OptionalEffect.hpp"

#include "shearjam/physics/Repulsion.hpp"

namespace shearjam {

// The registry of optional direct effects: one line each.
const std::vector<OptionalEffect>& optionalEffects() {
  static const std::vector<OptionalEffect> all{repulsionEffect()};
  return all;
}

}  // namespace shearjam
