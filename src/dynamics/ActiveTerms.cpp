#include "shearjam/dynamics/ActiveTerms.hpp"

#include <algorithm>
#include <stdexcept>

#include "shearjam/core/Errors.hpp"
#include "shearjam/physics/NormalContact.hpp"

namespace shearjam {

// The effects the model is built around, one line each, then the optional direct effects of the
// scene (physics/OptionalEffects.cpp lists them). The order of the direct terms is the order in which
// a pair's forces are summed (normal contact, spring, the optional ones), which fixes the last bits.
ActiveTerms::ActiveTerms(const Scene& scene) {
  if (scene.lubrication) lubrication_ = std::make_unique<const Lubrication>(*scene.lubrication);
  if (scene.contact) direct_.push_back(std::make_unique<const NormalContactTerm>(*scene.contact));
  if (scene.friction) {
    if (!scene.contact) throw InputError("friction needs contacts");
    auto springs = std::make_unique<const TangentialSpringTerm>(*scene.friction, *scene.contact);
    springs_ = springs.get();
    direct_.push_back(std::move(springs));
  }
  for (const OptionalEffectSetting& o : scene.optional) {
    std::unique_ptr<const DirectPairTerm> term = o.effect->makeTerm(o.values);
    if (term->stressSource() != StressSource::NonContact)
      throw std::logic_error(std::string(term->name()) + ": an optional effect's stresslet is not a contact's");
    direct_.push_back(std::move(term));
  }
}

std::vector<std::string_view> ActiveTerms::names() const {
  std::vector<std::string_view> out;
  if (lubrication_) out.push_back(lubrication_->name());
  for (const auto& t : direct_) out.push_back(t->name());
  return out;
}

Real ActiveTerms::reducedRange(Real smallestRadius) const {
  Real range = lubrication_ ? lubrication_->reducedRange(smallestRadius) : 0;
  for (const auto& t : direct_) range = std::max(range, t->reducedRange(smallestRadius));
  return range;
}

bool ActiveTerms::hasSource(StressSource s) const {
  return std::any_of(direct_.begin(), direct_.end(), [s](const auto& t) { return t->stressSource() == s; });
}

}  // namespace shearjam
