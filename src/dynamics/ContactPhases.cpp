#include "shearjam/dynamics/ContactPhases.hpp"

#include <algorithm>

namespace shearjam {

ContactPhase ContactPhases::ofGap(Real gap) const {
  if (!(gap < 0)) return ContactPhase::Open;
  return -gap < rampWidth_ ? ContactPhase::Engaging : ContactPhase::Engaged;
}

Real ContactPhases::excursion(ContactPhase p, Real gap) const {
  // The edges are h = 0 and d = -h = d_e; a phase's excursion is the signed distance past the
  // nearer one (an Engaged pair without a ramp has only the edge h = 0).
  switch (p) {
    case ContactPhase::Open: return -gap;
    case ContactPhase::Engaging: return std::max(gap, -gap - rampWidth_);
    case ContactPhase::Engaged: return rampWidth_ > 0 ? rampWidth_ + gap : gap;
  }
  return 0;
}

void ContactPhases::reset(const std::vector<PairGeometry>& pairs) {
  phases_.resize(pairs.size());
  for (std::size_t k = 0; k < pairs.size(); ++k) phases_[k] = ofGap(pairs[k].gap);
}

bool ContactPhases::advance(const std::vector<PairGeometry>& pairs) {
  bool changed = false;
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    const ContactPhase now = ofGap(pairs[k].gap), before = phases_[k];
    if (now == before) continue;
    changed = true;
    if (before == ContactPhase::Open)
      ++counts_.onsets;
    else if (now == ContactPhase::Open)
      ++counts_.openings;
    else
      ++counts_.rampCrossings;
    // An onset straight past the ramp's end (or an opening from beyond it) crosses both kinks.
    if ((before == ContactPhase::Open && now == ContactPhase::Engaged && rampWidth_ > 0) ||
        (before == ContactPhase::Engaged && now == ContactPhase::Open && rampWidth_ > 0))
      ++counts_.rampCrossings;
    phases_[k] = now;
  }
  return changed;
}

}  // namespace shearjam
