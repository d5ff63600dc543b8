#pragma once
// The ODE state's layout and the spring slots in it (architecture.md, "The numerical core";
// numerics.md "State"): where every unknown sits in y, which listed pair owns which slot and in
// which mode (stick or slide) its spring is, the growth of the slot block when it runs out, and the
// springs by pair for checkpoints. The mode changes themselves are the events' (ModelEvents).
#include <vector>

#include "shearjam/core/Vec2.hpp"
#include "shearjam/dynamics/DirectForces.hpp"
#include "shearjam/dynamics/SpringSlots.hpp"
#include "shearjam/dynamics/StateLayout.hpp"
#include "shearjam/physics/TangentialSpring.hpp"

namespace shearjam {

// One spring of a state, by pair (for checkpoints).
struct SpringRecord {
  PairIndex pair;
  Real value = 0;
  SpringMode mode = SpringMode::Stick;
};

class StateStore {
 public:
  // `springs`: whether the scene has tangential springs (mu > 0); without, no slot is ever stored.
  StateStore(Index particles, bool springs);

  const StateLayout& layout() const { return layout_; }
  const SpringSlots& slots() const { return slots_; }
  bool hasSprings() const { return springs_; }

  // A fresh slot block for a first pair list of `pairCount` pairs: about twice that, so that
  // rebuilds rarely run out (numerics.md), every spring sticking.
  void startSlots(std::size_t pairCount);
  // Slots for a new pair list (pairs keep theirs; a freed slot forgets its mode). When the capacity
  // ran out, needsResize() holds until grow().
  void assignSlots(const std::vector<PairIndex>& pairs);
  bool needsResize() const { return needsResize_; }
  // y in a layout with a larger slot block that holds every listed pair (pairs as last assigned).
  std::vector<Real> grow(const std::vector<Real>& y, const std::vector<PairIndex>& pairs);

  // The state of unwrapped centres, angles and strain, every spring zero.
  std::vector<Real> initialState(const std::vector<Vec2>& positions, const std::vector<Real>& angles, Real strain) const;

  // Spring value and mode of every slot that has an owner.
  std::vector<SpringRecord> records(const Real* y) const;
  // Put recorded springs into y; pairs no longer listed are dropped (their springs had relaxed far
  // out of contact).
  void restore(const std::vector<SpringRecord>& records, const std::vector<PairIndex>& pairs, std::vector<Real>& y);

  // Every listed pair's spring at y, for the direct terms.
  SpringView springView(const Real* y) const;
  SpringMode mode(Index slot) const { return modes_.empty() ? SpringMode::Stick : modes_[slot]; }
  void setMode(Index slot, SpringMode m) { modes_[slot] = m; }

 private:
  bool springs_ = false;
  StateLayout layout_;
  SpringSlots slots_;
  std::vector<SpringMode> modes_;  // per slot, with springs only
  bool needsResize_ = false;
};

}  // namespace shearjam
