#include "shearjam/dynamics/ActiveTerms.hpp"

#include <algorithm>

#include "shearjam/core/Errors.hpp"
#include "shearjam/physics/NormalContact.hpp"
#include "shearjam/physics/Repulsion.hpp"

namespace shearjam {

// The registry of effects: one line each. The order of the direct terms is the order in which a
// pair's forces are summed (normal contact, spring, repulsion), which fixes the results' last bits.
ActiveTerms::ActiveTerms(const Scene& scene) {
  if (scene.lubrication) lubrication_ = std::make_unique<const Lubrication>(*scene.lubrication);
  if (scene.contact) direct_.push_back(std::make_unique<const NormalContactTerm>(*scene.contact));
  if (scene.friction) {
    if (!scene.contact) throw InputError("friction needs contacts");
    auto springs = std::make_unique<const TangentialSpringTerm>(*scene.friction, scene.ly, *scene.contact);
    springs_ = springs.get();
    direct_.push_back(std::move(springs));
  }
  if (scene.repulsion) direct_.push_back(std::make_unique<const RepulsionTerm>(*scene.repulsion));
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
