// CvodeIntegrator's Newton iteration: the step cut after a convergence failure reaches CVODE, and
// iterations that stop contracting fail when newton_max_rate asks it (NewtonCycleTest.hpp).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "CvodeRun.hpp"
#include "ScalarOde.hpp"
#include "shearjam/integrate/CvodeIntegrator.hpp"

namespace {

using shearjam::Real;
using shearjam::integrate::CvodeIntegrator;
using shearjam::integrate::IntegratorSettings;
using Status = CvodeIntegrator::StepStatus;
using shearjam::testing::ScalarSystem;

using shearjam::testing::runTo;
using shearjam::testing::withRtol;

}  // namespace

namespace {

// y' = -1000 y with a Newton matrix built from -20 instead of -1000: Newton diverges whenever the
// step is large, so the step is set by convergence failures and the cut that follows each one.
class WrongJacobianDecay : public ScalarSystem {
 public:
  WrongJacobianDecay() { lambda = -1000; }
  bool newtonSetup(Real, const Real*, Real gamma, bool) override {
    gamma_ = gamma;
    return true;
  }
  void newtonSolve(Real* b) override { b[0] /= 1 - gamma_ * (-20); }

 private:
  Real gamma_ = 0;
};

shearjam::integrate::SolverCounters wrongJacobianRun(Real stepRatio) {
  WrongJacobianDecay ode;
  IntegratorSettings s = withRtol(1e-6);
  s.stepRatioAfterNewtonFailure = stepRatio;
  CvodeIntegrator integrator(ode, s);
  const Real y0 = 1;
  integrator.initialize(0, &y0);
  runTo(integrator, 1.0);
  EXPECT_NEAR(integrator.state()[0], 0.0, 1e-6);
  return integrator.counters();
}

}  // namespace

TEST(CvodeIntegratorTest, StepRatioAfterNewtonFailureReachesCvode) {
  const auto quarter = wrongJacobianRun(0.25), half = wrongJacobianRun(0.5);
  EXPECT_GT(quarter.nonlinear_failures, 0);
  EXPECT_GT(half.nonlinear_failures, 0);
  // A milder cut after each failure: more failures (the step is cut less), and a different path.
  EXPECT_NE(quarter.steps, half.steps);
  EXPECT_GT(half.nonlinear_failures, quarter.nonlinear_failures);
}

namespace {

// y' = -k (y - cos t), stiff, tracking cos t, with a Newton matrix built from half the stiffness:
// the modified Newton iteration converges, with its error changing sign, at the rate
// (k gamma / 2) / (1 + k gamma / 2), so at every step beyond gamma = 2 / k its correction shrinks
// by less than half per iteration, the signature of the cycling across a kink in the model.
class HalfStiffnessNewton : public ScalarSystem {
 public:
  static constexpr Real k = 1e4;
  void rhs(Real t, const Real* y, Real* ydot) override { ydot[0] = -k * (y[0] - std::cos(t)); }
  bool newtonSetup(Real, const Real*, Real gamma, bool) override {
    gamma_ = gamma;
    return true;
  }
  void newtonSolve(Real* b) override { b[0] /= 1 + gamma_ * k / 2; }
  // The slow solution: y = cos t + sin t / k to first order in 1/k.
  static Real slowSolution(Real t) { return (k * k * std::cos(t) + k * std::sin(t)) / (k * k + 1); }

 private:
  Real gamma_ = 0;
};

struct CycleRun {
  shearjam::integrate::SolverCounters counters;
  Real worstError = 0;  // largest |y - slow solution| over the returned states after t = 1
};

CycleRun halfStiffnessRun(Real maxRate) {
  HalfStiffnessNewton ode;
  ode.atol = 1e-8;
  IntegratorSettings s = withRtol(1e-6);
  s.newtonMaxRate = maxRate;
  CvodeIntegrator integrator(ode, s);
  const Real y0 = 1;
  integrator.initialize(0, &y0);
  CycleRun run;
  while (integrator.step(5).status != Status::StopTime)
    if (integrator.time() > 1)
      run.worstError = std::max(run.worstError, std::abs(integrator.state()[0] -
                                                         HalfStiffnessNewton::slowSolution(integrator.time())));
  run.counters = integrator.counters();
  return run;
}

}  // namespace

TEST(CvodeIntegratorTest, NewtonIterationsThatStopContractingFail) {
  const CycleRun cvodeTest = halfStiffnessRun(0), cycleTest = halfStiffnessRun(0.5);
  // CVODE's own test accepts such iterations; with newton_max_rate they fail and the step is cut.
  EXPECT_EQ(cvodeTest.counters.newton_cycles, 0);
  EXPECT_GT(cycleTest.counters.newton_cycles, 0);
  EXPECT_GT(cycleTest.counters.nonlinear_failures, cvodeTest.counters.nonlinear_failures);
  // Both stay on the slow solution within the tolerance (rtol 1e-6 of |y| <= 1, atol 1e-8), and the
  // iterates the test rejects were the inaccurate ones: measured 4.8e-7 with CVODE's test alone
  // (its coefficient 0.1), 1.8e-8 with the cycle test, for 2.7x the steps.
  EXPECT_LT(cvodeTest.worstError, 1e-6);
  EXPECT_LT(cycleTest.worstError, 0.1 * cvodeTest.worstError);
}
