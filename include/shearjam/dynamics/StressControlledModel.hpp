#pragma once
// The stress-controlled suspension as an ODE (model.md §5, paper Eqs. 3–6; Mari et al., PNAS 112,
// 15326 (2015)). Per configuration: assemble R from the active terms, factorise it once, solve for
// the rate-independent and unit-rate velocities, fix gdot from the imposed stress, and return the
// state rates. It owns the state layout (positions | springs | strain) and never sees a time step.
#include "shearjam/core/ParameterDecl.hpp"
#include <memory>
#include <optional>
#include <vector>

#include "shearjam/dynamics/Evaluation.hpp"
#include "shearjam/dynamics/ResistanceMatrix.hpp"
#include "shearjam/dynamics/Scene.hpp"
#include "shearjam/dynamics/SpringSlots.hpp"
#include "shearjam/dynamics/StateLayout.hpp"
#include "shearjam/dynamics/ToleranceScales.hpp"
#include "shearjam/integrate/OdeSystem.hpp"

namespace shearjam {

class NewtonSystem;

// Thresholds and limits for the root functions (model.md §6, §7).
struct RootSettings {
  Real velocityThreshold = 1e-3;  // max_i |V_i| in a gdot0
  Real rateThreshold = 1e-8;      // |gdot| in gdot0
  Real stageStartStrain = 0;
  Real maxStageStrain = 5;        // gamma_max of the current stage
};

// Indices of the root functions.
struct RootIndex {
  static constexpr Index jammed = 0;
  static constexpr Index strainLimit = 1;
  static constexpr Index firstSpring = 2;  // then two per spring slot: slip onset, stick onset
};

class StressControlledModel final : public integrate::OdeSystem {
 public:
  explicit StressControlledModel(Scene scene);
  ~StressControlledModel() override;

  // The initial state for given unwrapped centres, angles and strain; builds the pair list.
  std::vector<Real> makeState(const std::vector<Vec2>& positions, const std::vector<Real>& angles,
                              Real strain);

  void setImposedStress(Real sigma) { imposedStress_ = sigma; invalidate(); }
  Real imposedStress() const { return imposedStress_; }
  RootSettings& rootSettings() { return roots_; }
  ToleranceScales& toleranceScales() { return scales_; }

  // The evaluation at y (memoised on the last y).
  const Evaluation& evaluate(const Real* y);

  // --- OdeSystem
  Index size() const override { return layout_.size(); }
  void rhs(Real t, const Real* y, Real* ydot) override;
  bool newtonSetup(Real t, const Real* y, Real gamma, bool jacobianOk) override;
  void newtonSolve(Real* b) override;
  void errorWeights(const Real* y, Real rtol, Real* w) const override;
  // The fastest relative motion at y, in a per t0: the largest non-affine particle speed, the
  // largest spring rate and |gdot| times the largest radius (the affine motion across a particle).
  Real displacementRate(const Real* y, const Real* ydot) const override;
  Index numRoots() const override;
  void roots(Real t, const Real* y, Real* g) override;
  std::vector<int> rootDirections() const override;
  integrate::StepRequest afterStep(Real t, const Real* y) override;
  // "y of particle 12", "spring slot 7 (pair 3-19, sliding)", "strain".
  std::string describeComponent(Index i) const override;

  // Apply the stick/slip switches of the roots found at y. Returns true when a mode changed: y is
  // then edited (a spring that starts sliding is put exactly on the cone, one that sticks again
  // just inside it) and the caller restarts the integrator from y.
  bool applySpringRoots(const std::vector<int>& rootsFound, std::vector<Real>& y);

  // The springs of y by pair (for checkpoints): spring value and mode of every slot that has an owner.
  struct SpringRecord {
    PairIndex pair;
    Real value = 0;
    SpringMode mode = SpringMode::Stick;
  };
  std::vector<SpringRecord> springRecords(const Real* y) const;
  // Put recorded springs into y (a state of this model's current layout); pairs that are not
  // listed any more are dropped (their springs had relaxed far out of contact).
  void restoreSprings(const std::vector<SpringRecord>& records, std::vector<Real>& y);

  // When the spring capacity ran out at a rebuild: the grown state to restart from (size changes).
  bool needsResize() const { return needsResize_; }
  std::vector<Real> resizeState(const std::vector<Real>& y);

  // --- accessors for the Newton system, the stress breakdown and the analysis
  const Scene& scene() const { return scene_; }
  const StateLayout& layout() const { return layout_; }
  const LeesEdwardsBox& box() const { return box_; }
  const NeighbourList& pairList() const { return *pairList_; }
  const SpringSlots& springSlots() const { return slots_; }
  const ResistanceMatrix& resistance() const { return resistance_; }
  const std::optional<Lubrication>& lubrication() const { return lubrication_; }
  const std::optional<NormalContact>& contact() const { return contact_; }
  const std::optional<TangentialSpring>& friction() const { return friction_; }
  const std::optional<Repulsion>& repulsion() const { return repulsion_; }
  const std::vector<ResistanceCoefficients>& pairCoefficients() const { return coefficients_; }
  SpringMode springMode(Index slot) const { return modes_.empty() ? SpringMode::Stick : modes_[slot]; }
  // Spring value of listed pair k at y (0 without friction or without a slot).
  Real springValue(const Real* y, std::size_t pairIndex) const;
  long factorizations() const;
  long pairListBuilds() const { return pairList_->builds(); }
  // Stick-to-slide switches applied so far (finite mu).
  long slipSwitches() const { return slipSwitches_; }

 private:
  void invalidate() { cache_.state.clear(); }
  void rebuildPairList(const std::vector<Vec2>& positions, Real strain);
  void computeEvaluation(const Real* y, Evaluation& e);
  // The steps of computeEvaluation, in order.
  void readState(const Real* y, Evaluation& e) const;
  Real addContactForces(const Real* y, Evaluation& e) const;
  Real addRepulsionForces(Evaluation& e) const;
  Real addStrainForcing(Evaluation& e) const;
  void solveVelocities(Evaluation& e);
  void controlStress(Evaluation& e, Real contactW, Real strainStressletXY) const;
  void computeParticleRates(const Real* y, Evaluation& e) const;
  void computeSpringRates(const Real* y, Evaluation& e) const;

  Scene scene_;
  LeesEdwardsBox box_;
  std::optional<Lubrication> lubrication_;
  std::optional<NormalContact> contact_;
  std::optional<TangentialSpring> friction_;
  std::optional<Repulsion> repulsion_;
  std::unique_ptr<NeighbourList> pairList_;
  SpringSlots slots_;
  std::vector<SpringMode> modes_;  // per slot, finite mu only
  StateLayout layout_;
  ResistanceMatrix resistance_;
  std::vector<ResistanceCoefficients> coefficients_;  // per listed pair, lubrication only
  std::unique_ptr<NewtonSystem> newton_;
  long patternVersion_ = 0;
  bool needsResize_ = false;

  Real imposedStress_ = 0;
  RootSettings roots_;
  ToleranceScales scales_;
  // rtol times the spring scale, from the integrator's last errorWeights call: a spring left over
  // from an earlier contact that is larger than this is dropped at onset, with a restart.
  mutable Real springTolerance_ = 0;
  Evaluation cache_;
  long slipSwitches_ = 0;
};

}  // namespace shearjam
