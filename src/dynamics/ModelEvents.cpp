#include "shearjam/dynamics/ModelEvents.hpp"

#include <algorithm>
#include <cmath>

namespace shearjam {

Index ModelEvents::count() const {
  return RootIndex::firstSpring + (locatesSwitches() ? 2 * state_.layout().springCapacity : 0);
}

std::vector<int> ModelEvents::directions() const {
  std::vector<int> d(count(), -1);
  d[RootIndex::strainLimit] = +1;
  return d;
}

bool jammed(const Evaluation& e, Real shearRate, const RootSettings& s) {
  return e.maxNonaffineVelocity < s.velocityThreshold && std::abs(shearRate) < s.rateThreshold;
}

Real jamRootValue(const Evaluation& e, Real shearRate, const RootSettings& s) {
  // The larger of the two log-ratios: negative while both are below their thresholds.
  auto logRatio = [](Real v, Real threshold) { return std::log(std::max(v, Real(1e-300)) / threshold); };
  return std::max(logRatio(e.maxNonaffineVelocity, s.velocityThreshold), logRatio(std::abs(shearRate), s.rateThreshold));
}

// Stick/slip switches (model.md §4), two functions per slot. A sticking spring has the slip
// function g = mu k_n (-h) - k_t |s| and the contact-onset function h; a sliding one the stick
// function below (-1 out of contact, so that a sliding contact that opens sticks again). A free
// slot sits at (-1, +1), which no owner or mode change turns into a spurious sign change.
void ModelEvents::unlistedSwitchFunctions(std::vector<Real>& out) const {
  const SpringSlots& slots = state_.slots();
  out.resize(2 * state_.layout().springCapacity);
  for (Index slot = 0; slot < state_.layout().springCapacity; ++slot) {
    out[2 * slot] = -1;
    out[2 * slot + 1] = slots.owner(slot).i >= 0 ? -1 : 1;
  }
}

void ModelEvents::pairSwitchFunctions(const PairGeometry& g, SpringMode mode, Real s, Real slidingVelocity,
                                      Real coneRate, Real* two) const {
  if (mode == SpringMode::Stick) {
    two[0] = springs_->slipMargin(g, s);
    // At contact onset the cone has zero radius: g only touches zero there, from below, so it
    // cannot see a contact that forms sliding (its spring then grew far outside the cone and the
    // tangential force jumped at the next opening). The gap falling through zero can.
    two[1] = g.gap;
  } else if (NormalContact::inContact(g)) {
    // A sliding spring sticks again when v_t turns inwards faster than the cone moves: the kink
    // of the sliding rule, located here so that Newton never iterates across it.
    two[1] = TangentialSpring::outwardExcess(s, slidingVelocity, coneRate);
  }
}

void ModelEvents::rootValues(const Evaluation& e, Real shearRate, Real* g) const {
  g[RootIndex::jammed] = jamRootValue(e, shearRate, settings_);
  g[RootIndex::strainLimit] = std::abs(e.strain - settings_.stageStartStrain) - settings_.maxStageStrain;
  if (locatesSwitches()) std::copy(e.switchFunctions.begin(), e.switchFunctions.end(), g + RootIndex::firstSpring);
}

bool ModelEvents::applySpringRoots(const std::vector<int>& found, const Evaluation& e, std::vector<Real>& y,
                                   Real springTolerance) {
  if (!locatesSwitches()) return false;
  const StateLayout& L = state_.layout();
  bool changed = false;
  const auto& slotOf = state_.slots().slotOf();
  for (std::size_t k = 0; k < e.pairs.size(); ++k) {
    const Index slot = slotOf[k];
    if (slot < 0) continue;
    const SpringMode mode = state_.mode(slot);
    const bool slipFound = found[RootIndex::firstSpring + 2 * slot] != 0;
    const bool stickFound = found[RootIndex::firstSpring + 2 * slot + 1] != 0;
    if (stickFound && mode == SpringMode::Slide && !NormalContact::inContact(e.pairs[k])) {
      // A sliding contact opened (its stick function fell to -1): it sticks again, so that its
      // re-touch is an onset with its own check. Not a slip switch; the spring relaxes out of
      // contact. Modes change only here, when the protocol applies a step's roots.
      state_.setMode(slot, SpringMode::Stick);
      changed = true;
    } else if (stickFound && mode == SpringMode::Stick) {
      // A contact forms. Its spring starts at s = 0 (model.md §4), on the degenerate cone; it slides
      // from the start when the surfaces move tangentially faster than the cone opens.
      const PairGeometry& g = e.pairs[k];
      PairVector pairRates;
      pairRates << e.rates.segment<3>(3 * g.i), e.rates.segment<3>(3 * g.j);
      const auto rate = springs_->contactRate(g, mode, y[L.spring(slot)], pairRates, e.shearRate);
      Real& s = y[L.spring(slot)];
      if (TangentialSpring::slidesAtOnset(rate.slidingVelocity, rate.coneRate)) {
        state_.setMode(slot, SpringMode::Slide);
        ++slipSwitches_;
        s = TangentialSpring::onsetSlidingSpring(rate.slidingVelocity);
        changed = true;
      } else if (std::abs(s) > springTolerance || g.gap == 0) {
        // A spring left from an earlier contact is dropped. And CVODE cannot go on from a root
        // function that is exactly zero (the gap's last bit): restart there.
        s = 0;
        changed = true;
      }
    } else if (slipFound && mode == SpringMode::Stick) {
      state_.setMode(slot, SpringMode::Slide);
      ++slipSwitches_;
      // Put the spring exactly on the cone |k_t s| = mu F_n.
      Real& s = y[L.spring(slot)];
      s = springs_->onCone(e.pairs[k], s);
      changed = true;
    } else if (stickFound && mode == SpringMode::Slide) {
      state_.setMode(slot, SpringMode::Stick);
      y[L.spring(slot)] = TangentialSpring::stuckAgain(y[L.spring(slot)]);
      changed = true;
    }
  }
  return changed;
}

}  // namespace shearjam
