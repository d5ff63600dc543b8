#pragma once
// What a simulation contains: the cell, the particles and the effects that are switched on. An
// effect that is absent (std::nullopt, or not in `optional`) is never constructed, stores no state
// and costs nothing.
#include <optional>
#include <string_view>
#include <vector>

#include "shearjam/geometry/NeighbourList.hpp"
#include "shearjam/physics/Lubrication.hpp"
#include "shearjam/physics/NormalContact.hpp"
#include "shearjam/physics/OptionalEffect.hpp"
#include "shearjam/physics/TangentialSpring.hpp"

namespace shearjam {

struct Scene {
  Real lx = 0, ly = 0;
  std::vector<Real> radius;
  std::optional<LubricationParameters> lubrication;
  std::optional<NormalContactParameters> contact;
  std::optional<TangentialSpringParameters> friction;  // needs contact; absent means mu = 0
  std::vector<OptionalEffectSetting> optional;  // the switched-on optional direct effects (repulsion, ...)
  Real skin = declaredDefault(pairListParameters(), "system", "skin");  // pair-list skin, in a

  // The switched-on optional effect of this name, or null.
  const OptionalEffectSetting* optionalEffect(std::string_view name) const {
    for (const OptionalEffectSetting& o : optional)
      if (o.effect->name == name) return &o;
    return nullptr;
  }
};

}  // namespace shearjam
