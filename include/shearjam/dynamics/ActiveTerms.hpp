#pragma once
// The terms of the effects a scene switches on (architecture.md, "Effects as terms"). An effect
// that is off is not in the list: nothing of it is constructed, evaluated or stored. The constructor
// (ActiveTerms.cpp) builds the list; optional direct effects are registered in
// physics/OptionalEffects.cpp.
#include <memory>
#include <string_view>
#include <type_traits>
#include <vector>

#include "shearjam/dynamics/Scene.hpp"
#include "shearjam/physics/Lubrication.hpp"
#include "shearjam/physics/PairTerm.hpp"
#include "shearjam/physics/TangentialSpring.hpp"

namespace shearjam {

class ActiveTerms {
 public:
  explicit ActiveTerms(const Scene& scene);

  // The hydrodynamic term, or null with lubrication off.
  const Lubrication* lubrication() const { return lubrication_.get(); }
  // The direct (rate-independent) terms, in the order their forces are summed.
  const std::vector<std::unique_ptr<const DirectPairTerm>>& direct() const { return direct_; }
  // The tangential spring, the one term with pair state (spring slots in the ODE state), or null.
  const TangentialSpringTerm* springs() const { return springs_; }

  // The names of every listed term ("lubrication", "contact", "friction", then the optional ones).
  std::vector<std::string_view> names() const;
  // The reduced gap the pair list must cover: the longest range of any term.
  Real reducedRange(Real smallestRadius) const;
  // Whether a direct term of this stress source is listed.
  bool hasSource(StressSource s) const;
  // The listed term of type T, or null (for tests and diagnostics; the model's loops never ask).
  template <class T>
  const T* find() const {
    if constexpr (std::is_same_v<T, Lubrication>) {
      return lubrication();
    } else {
      for (const auto& t : direct_)
        if (const T* found = dynamic_cast<const T*>(t.get())) return found;
      return nullptr;
    }
  }

 private:
  std::unique_ptr<const Lubrication> lubrication_;
  std::vector<std::unique_ptr<const DirectPairTerm>> direct_;
  const TangentialSpringTerm* springs_ = nullptr;
};

}  // namespace shearjam
