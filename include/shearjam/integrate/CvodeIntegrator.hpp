#pragma once
// CVODE (BDF, Newton) over an OdeSystem. Owns every SUNDIALS handle; knows nothing about particles.
//
// The Newton systems are the OdeSystem's: CVODE's linear-system callback calls newtonSetup and a
// small custom direct SUNLinearSolver calls newtonSolve, so CVODE keeps its Jacobian lagging,
// lagged-gamma correction and counters while no difference-quotient Jacobian is ever formed
// (numerics.md, "Newton solves").
//
// Errors: a RecoverableError thrown by a callback makes CVODE retry with a smaller step; any other
// exception is fatal. When CVODE gives up, step() throws NumericalError naming CVODE's flag, its
// message, the time, the last step size and the callback failure that caused it.
#include <memory>
#include <vector>

#include "shearjam/core/Types.hpp"
#include "shearjam/integrate/IntegratorSettings.hpp"
#include "shearjam/integrate/OdeSystem.hpp"
#include "shearjam/integrate/SolverCounters.hpp"
#include "shearjam/integrate/Stepper.hpp"

namespace shearjam::integrate {

class CvodeIntegrator final : public Stepper {
 public:
  CvodeIntegrator(OdeSystem& ode, IntegratorSettings settings);
  ~CvodeIntegrator() override;
  CvodeIntegrator(const CvodeIntegrator&) = delete;
  CvodeIntegrator& operator=(const CvodeIntegrator&) = delete;
  CvodeIntegrator(CvodeIntegrator&&) noexcept;
  CvodeIntegrator& operator=(CvodeIntegrator&&) noexcept;

  // (Re)creates the CVODE memory for ode.size() unknowns at (t0, y0). Call again when the size
  // changed (CVODE 6.4 cannot resize, numerics.md "State"); counters are kept.
  void initialize(Real t0, const Real* y0) override;

  using StepStatus = integrate::StepStatus;
  using StepResult = integrate::StepResult;

  // Advances by one internal step without passing tStop (>= time()). If tStop lies inside the step
  // already taken (after a root return), the state there is interpolated instead. After every
  // state CVODE returns, calls ode.afterStep(t, y) and honours its StepRequest (restart:
  // CVodeReInit at t; maxStep: a bound that already applies to the next step).
  StepResult step(Real tStop) override;

  // CVodeReInit at (t, y) after a discontinuity of the right-hand side or an edit of the state
  // (y may be state()). Counts a restart.
  void restart(Real t, const Real* y) override;

  const Real* state() const override;  // y at time()
  Real time() const override;          // time of the last returned state
  bool trajectoryRate(Real* out) const override;  // the interpolant's derivative at time()
  Index size() const;

  // Dense output inside the last internal step (CVodeGetDky, k = 0).
  void interpolate(Real t, Real* out) const;

  // Replaces IntegratorSettings::maxStep (0: none); afterStep requests still tighten it.
  void setMaxStep(Real h);

  SolverCounters counters() const override;  // totals, including the live CVODE memory
  std::string largestLocalError() const override;
  Real lastStepSize() const;        // 0 before the first step
  int lastOrder() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;  // stable address: CVODE holds pointers into it
};

}  // namespace shearjam::integrate
