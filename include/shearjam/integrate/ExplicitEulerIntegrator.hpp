#pragma once
// Forward Euler over an OdeSystem, the scheme the paper's authors run (Seto et al. 2019, §2): each
// step moves the state by h f(t, y) with h = maxDisplacement / OdeSystem::displacementRate, so
// that nothing moves further than the cap in one step, and never past maxStep or tStop. Kept as
// an honest baseline for the BDF route (docs/numerics.md, "Explicit Euler").
//
// Roots are not located inside a step: a root function that changed sign over the step is
// reported at the step's end (the thresholds are checked after every step, as the paper does).
// Counters: steps, rhs_evals, root_evals and restarts; the Newton counters stay zero.
#include <vector>

#include "shearjam/integrate/Stepper.hpp"

namespace shearjam::integrate {

class ExplicitEulerIntegrator final : public Stepper {
 public:
  ExplicitEulerIntegrator(OdeSystem& ode, IntegratorSettings settings);

  void initialize(Real t0, const Real* y0) override;
  StepResult step(Real tStop) override;
  void restart(Real t, const Real* y) override;

  const Real* state() const override { return y_.data(); }
  Real time() const override { return t_; }
  SolverCounters counters() const override { return counters_; }
  Real lastStepSize() const { return lastStep_; }

 private:
  void evaluateRoots(const std::vector<Real>& y, std::vector<Real>& g);

  OdeSystem& ode_;
  IntegratorSettings settings_;
  std::vector<Real> y_, ydot_, gBefore_, gAfter_;
  std::vector<int> directions_;
  Real t_ = 0;
  Real requestedMaxStep_ = 0;  // from the last StepRequest
  Real lastStep_ = 0;
  bool initialized_ = false;
  SolverCounters counters_;
};

}  // namespace shearjam::integrate
