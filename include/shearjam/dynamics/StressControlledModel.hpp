#pragma once
// The stress-controlled suspension as an ODE (model.md §5, paper Eqs. 3–6; Mari et al., PNAS 112,
// 15326 (2015)). Per configuration: assemble R from the active terms, factorise it once, solve for
// the rate-independent and unit-rate velocities, fix gdot from the imposed stress, and return the
// state rates. It never sees a time step.
//
// Its parts, one file each: this class is the OdeSystem adapter (StressControlledModel.cpp) and
// computes an evaluation (ModelEvaluation.cpp); the terms of the switched-on effects are in
// ActiveTerms, their forces in DirectForces, the state layout and spring slots in StateStore, the
// root functions and stick/slip switches in ModelEvents, the Newton matrix in NewtonSystem.
#include <memory>
#include <vector>

#include "shearjam/dynamics/ActiveTerms.hpp"
#include "shearjam/dynamics/ContactPhases.hpp"
#include "shearjam/dynamics/Evaluation.hpp"
#include "shearjam/dynamics/ModelEvents.hpp"
#include "shearjam/dynamics/ModelView.hpp"
#include "shearjam/dynamics/ResistanceMatrix.hpp"
#include "shearjam/dynamics/Scene.hpp"
#include "shearjam/dynamics/StateStore.hpp"
#include "shearjam/dynamics/ToleranceScales.hpp"
#include "shearjam/integrate/OdeSystem.hpp"

namespace shearjam {

class NewtonSystem;

class StressControlledModel final : public integrate::OdeSystem {
 public:
  explicit StressControlledModel(Scene scene);
  ~StressControlledModel() override;

  // The initial state for given unwrapped centres, angles and strain; builds the pair list.
  std::vector<Real> makeState(const std::vector<Vec2>& positions, const std::vector<Real>& angles,
                              Real strain);

  void setImposedStress(Real sigma) { imposedStress_ = sigma; invalidate(); }
  Real imposedStress() const { return imposedStress_; }
  RootSettings& rootSettings() { return events_.settings(); }
  const RootSettings& rootSettings() const { return events_.settings(); }
  ToleranceScales& toleranceScales() { return scales_; }

  // The evaluation at y (memoised on the last y). With switchFunctions (the root functions ask),
  // also the stick/slip switch functions, formed in the pass after the solve: right-hand sides do
  // not need them, and an evaluation memoised without them gets them in a loop of their own.
  const Evaluation& evaluate(const Real* y, bool switchFunctions = false);
  // What the readers of an evaluation need of the model (the Newton system, the stress breakdown,
  // the sample): valid while the model lives; R as of the latest evaluation.
  ModelView view() const { return {box_, terms_, state_, resistance_, coefficients_}; }

  // --- OdeSystem
  Index size() const override { return state_.layout().size(); }
  void rhs(Real t, const Real* y, Real* ydot) override;
  bool newtonSetup(Real t, const Real* y, Real gamma, bool jacobianOk) override;
  void newtonSolve(Real* b) override;
  void errorWeights(const Real* y, Real rtol, Real* w) const override;
  // The fastest relative motion at y, in a per t0: the largest non-affine particle speed, the
  // largest spring rate and |gdot| times the largest radius (the affine motion across a particle).
  Real displacementRate(const Real* y, const Real* ydot) const override;
  Index numRoots() const override { return events_.count(); }
  void roots(Real t, const Real* y, const Real* trajectoryRate, Real* g) override;
  std::vector<int> rootDirections() const override { return events_.directions(); }
  // Moves the contact phases to y's (counting the events); with located events a phase change is
  // a restart.
  integrate::StepRequest afterStep(Real t, const Real* y) override;
  // Located contact events (ContactPhases.hpp): only with mu = infinity, where the spring's kinks
  // are the contacts' own (finite mu locates its switches with root functions).
  void lockModes(bool on) override;
  bool locksModes() const override { return lockPhases_; }
  // The largest excursion of a listed pair past the edges of its held phase, in units of the event
  // tolerance rtol x (the ramp width d_e, or the position scale without a ramp).
  Real modeExcursion(const Real* y, Real rtol) override;
  // "y of particle 12", "spring slot 7 (pair 3-19, sliding)", "strain".
  std::string describeComponent(Index i) const override;

  // Apply the stick/slip switches of the roots found at y. Returns true when a mode changed: y is
  // then edited (a spring that starts sliding is put exactly on the cone, one that sticks again
  // just inside it) and the caller restarts the integrator from y. rtol is the integrator's
  // relative tolerance: a spring left over from an earlier contact that is larger than rtol times
  // the spring scale is dropped at onset, whichever integrator runs.
  bool applySpringRoots(const std::vector<int>& rootsFound, std::vector<Real>& y, Real rtol);

  // The springs of y by pair (for checkpoints), and their restoration into a state of this model's
  // current layout (StateStore::records, StateStore::restore).
  using SpringRecord = shearjam::SpringRecord;
  std::vector<SpringRecord> springRecords(const Real* y) const { return state_.records(y); }
  void restoreSprings(const std::vector<SpringRecord>& records, std::vector<Real>& y);

  // When the spring capacity ran out at a rebuild: the grown state to restart from (size changes).
  bool needsResize() const { return state_.needsResize(); }
  std::vector<Real> resizeState(const std::vector<Real>& y);

  // --- accessors for the protocol, the run's files and the tests (the Newton system, the stress
  // breakdown and the sample read view())
  const Scene& scene() const { return scene_; }
  const ActiveTerms& terms() const { return terms_; }
  const StateLayout& layout() const { return state_.layout(); }
  const LeesEdwardsBox& box() const { return box_; }
  const NeighbourList& pairList() const { return *pairList_; }
  const SpringSlots& springSlots() const { return state_.slots(); }
  const ResistanceMatrix& resistance() const { return resistance_; }
  SpringMode springMode(Index slot) const { return state_.mode(slot); }
  long factorizations() const;
  long pairListBuilds() const { return pairList_->builds(); }
  // Stick-to-slide switches applied so far (finite mu).
  long slipSwitches() const { return events_.slipSwitches(); }
  // Contact onsets, openings and ramp crossings between the accepted states so far.
  const ContactEventCounts& contactEvents() const { return phases_.counts(); }

 private:
  void invalidate() { cache_.state.clear(); }
  bool cached(const Real* y) const;
  void rebuildPairList(const std::vector<Vec2>& positions, Real strain);
  // ModelEvaluation.cpp: one evaluation, its steps in order.
  void computeEvaluation(const Real* y, Evaluation& e, bool switchFunctions);
  void readState(const Real* y, Evaluation& e) const;
  // The listed pairs' geometry for these centres and strain (phases not locked).
  void pairGeometryAt(const std::vector<Vec2>& positions, Real strain, std::vector<PairGeometry>& pairs) const;
  Real passOverPairs(const Real* y, Evaluation& e);
  void solveVelocities(Evaluation& e);
  void controlStress(Evaluation& e, Real strainStressletXY) const;
  void computeParticleRates(const Real* y, Evaluation& e) const;
  void computeSpringRates(const Real* y, Evaluation& e, bool switchFunctions) const;
  void formSwitchFunctions(const Real* y, Evaluation& e) const;

  Scene scene_;
  LeesEdwardsBox box_;
  ActiveTerms terms_;
  std::unique_ptr<NeighbourList> pairList_;
  StateStore state_;
  ModelEvents events_;
  ResistanceMatrix resistance_;
  std::vector<ResistanceCoefficients> coefficients_;  // per listed pair, lubrication only
  std::unique_ptr<NewtonSystem> newton_;
  long patternVersion_ = 0;
  // The listed pairs' phases at the last accepted state; the laws use them while lockPhases_.
  ContactPhases phases_;
  bool lockPhases_ = false;
  std::vector<Vec2> scratchPositions_;
  std::vector<PairGeometry> scratchPairs_;

  Real imposedStress_ = 0;
  ToleranceScales scales_;
  Evaluation cache_;
};

}  // namespace shearjam
