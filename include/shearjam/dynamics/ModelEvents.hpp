#pragma once
// The root functions of the stress-controlled model and what the protocol does at them (model.md
// §4, §6, §7; numerics.md "Roots", "Friction and switches"): the jam and the stage's strain limit,
// and with finite mu two functions per spring slot for the stick/slip switches, which change the
// slots' modes and edit the state.
#include <limits>
#include <vector>

#include "shearjam/dynamics/Evaluation.hpp"
#include "shearjam/dynamics/StateStore.hpp"
#include "shearjam/physics/TangentialSpring.hpp"

namespace shearjam {

// Thresholds and limits for the root functions. No defaults: the protocol sets them from its
// StagePlan, which takes them from the case schema, at every stage start.
struct RootSettings {
  Real velocityThreshold = std::numeric_limits<Real>::quiet_NaN();  // max_i |V_i| in a gdot0
  Real rateThreshold = std::numeric_limits<Real>::quiet_NaN();      // |gdot| in gdot0
  Real stageStartStrain = 0;
  Real maxStageStrain = std::numeric_limits<Real>::quiet_NaN();     // gamma_max of the current stage
};

// The jam criterion (model.md §6): max_i |V_i| below v_th and |gdot| below gdot_th. The protocol
// confirms a jam with the predicate; the root function is its continuous form, log-scaled because
// both decay exponentially near jamming. shearRate is the computed trajectory's strain rate where
// the stepper gives one (OdeSystem::roots), else e.shearRate: at rest, with steps of 1e3-1e4 t0,
// the rate evaluated at an accepted state carries the force balance of a position error far below
// the tolerance (+-6e-8 against the 1e-8 threshold) while the strain it integrates stands still
// (docs/performance.md, "Newton's convergence test").
bool jammed(const Evaluation& e, Real shearRate, const RootSettings& s);
Real jamRootValue(const Evaluation& e, Real shearRate, const RootSettings& s);

// Indices of the root functions.
struct RootIndex {
  static constexpr Index jammed = 0;
  static constexpr Index strainLimit = 1;
  static constexpr Index firstSpring = 2;  // then two per spring slot: slip onset, stick onset
};

class ModelEvents {
 public:
  // `springs` may be null (no friction); the events then have no spring functions.
  ModelEvents(const TangentialSpringTerm* springs, StateStore& state) : springs_(springs), state_(state) {}

  RootSettings& settings() { return settings_; }
  const RootSettings& settings() const { return settings_; }
  Index count() const;
  std::vector<int> directions() const;
  // Whether the stick/slip switches are located (finite mu): two root functions per spring slot.
  bool locatesSwitches() const { return springs_ && springs_->finiteFriction(); }
  // The switch functions of every slot as they are without a listed pair (two per slot; out is
  // resized and every entry written).
  void unlistedSwitchFunctions(std::vector<Real>& out) const;
  // The two switch functions of a listed pair's slot: geometry g, spring s in `mode`, and in
  // contact its sliding velocity and cone rate (the pass after the solve calls it).
  void pairSwitchFunctions(const PairGeometry& g, SpringMode mode, Real s, Real slidingVelocity, Real coneRate,
                           Real* two) const;
  // The root functions g of evaluation e, moving at shearRate (see jammed()).
  void rootValues(const Evaluation& e, Real shearRate, Real* g) const;
  // Apply the stick/slip switches of the roots found at the state y of evaluation e; true when a
  // mode changed or y was edited (the caller then restarts from y). A spring left over from an
  // earlier contact that is larger than springTolerance is dropped at onset.
  bool applySpringRoots(const std::vector<int>& found, const Evaluation& e, std::vector<Real>& y,
                        Real springTolerance);
  // Stick-to-slide switches applied so far.
  long slipSwitches() const { return slipSwitches_; }

 private:
  const TangentialSpringTerm* springs_;
  StateStore& state_;
  RootSettings settings_;
  long slipSwitches_ = 0;
};

}  // namespace shearjam
