#pragma once
// What a simulation contains: the cell, the particles and the effects that are switched on. An
// effect that is absent (std::nullopt) is never constructed, stores no state and costs nothing.
#include <optional>
#include <vector>

#include "shearjam/geometry/NeighbourList.hpp"
#include "shearjam/physics/Lubrication.hpp"
#include "shearjam/physics/NormalContact.hpp"
#include "shearjam/physics/Repulsion.hpp"
#include "shearjam/physics/TangentialSpring.hpp"

namespace shearjam {

struct Scene {
  Real lx = 0, ly = 0;
  std::vector<Real> radius;
  std::optional<LubricationParameters> lubrication;
  std::optional<NormalContactParameters> contact;
  std::optional<TangentialSpringParameters> friction;  // needs contact; absent means mu = 0
  std::optional<RepulsionParameters> repulsion;
  Real skin = declaredDefault(pairListParameters(), "system", "skin");  // pair-list skin, in a
};

}  // namespace shearjam
