// CvodeIntegrator on problems with known answers: convergence in rtol, Robertson's stiff kinetics
// with KLU Newton solves, roots and their directions, restarts after a right-hand-side switch,
// error mapping of callback exceptions, step-size bounds from afterStep, re-creation, the
// trajectory's rate (the Newton iteration: test_cvode_newton.cpp).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include "shearjam/core/Errors.hpp"
#include "shearjam/integrate/CvodeIntegrator.hpp"
#include "CvodeRun.hpp"
#include "ScalarOde.hpp"
#include "shearjam/linalg/KluSolver.hpp"

namespace {

using shearjam::Index;
using shearjam::Real;
using shearjam::integrate::CvodeIntegrator;
using shearjam::integrate::IntegratorSettings;
using shearjam::integrate::OdeSystem;
using shearjam::integrate::StepRequest;
using Status = CvodeIntegrator::StepStatus;
using shearjam::testing::ScalarSystem;

using shearjam::testing::runTo;
using shearjam::testing::withRtol;

Real decayErrorAtOne(Real rtol) {
  ScalarSystem decay;
  decay.lambda = -1;
  CvodeIntegrator integrator(decay, withRtol(rtol));
  const Real y0 = 1;
  integrator.initialize(0, &y0);
  runTo(integrator, 1.0);
  EXPECT_EQ(integrator.time(), 1.0);
  return std::abs(integrator.state()[0] - std::exp(-1.0)) / std::exp(-1.0);
}

// Robertson's chemical kinetics, the classic stiff test (SUNDIALS' cvRoberts_dns). The Newton
// matrix I - gamma J is assembled on a fixed 3x3 CSC pattern (explicit zeros kept) and solved by
// KLU; the Jacobian is re-evaluated only when CVODE asks for it (jacobianOk false).
class RobertsonSystem : public OdeSystem {
 public:
  shearjam::linalg::KluSolver klu;

  RobertsonSystem() {
    matrix_.rows = matrix_.cols = 3;
    matrix_.colPtr = {0, 3, 6, 9};
    matrix_.rowIdx = {0, 1, 2, 0, 1, 2, 0, 1, 2};
    matrix_.values.assign(9, 0.0);
  }
  Index size() const override { return 3; }
  void rhs(Real, const Real* y, Real* ydot) override {
    ydot[0] = -0.04 * y[0] + 1e4 * y[1] * y[2];
    ydot[2] = 3e7 * y[1] * y[1];
    ydot[1] = -ydot[0] - ydot[2];
  }
  bool newtonSetup(Real, const Real* y, Real gamma, bool jacobianOk) override {
    if (!jacobianOk) {
      // Column-major J: d(ydot_i)/d(y_j).
      jacobian_ = {-0.04, 0.04, 0.0,                                // column y0
                   1e4 * y[2], -1e4 * y[2] - 6e7 * y[1], 6e7 * y[1],  // column y1
                   1e4 * y[1], -1e4 * y[1], 0.0};                    // column y2
    }
    for (int k = 0; k < 9; ++k)
      matrix_.values[k] = (k % 4 == 0 ? 1.0 : 0.0) - gamma * jacobian_[k];  // k % 4 == 0: diagonal
    klu.factor(matrix_);
    return !jacobianOk;
  }
  void newtonSolve(Real* b) override { klu.solve(b); }
  void errorWeights(const Real* y, Real rtol, Real* w) const override {
    const Real atol[3] = {1e-12, 1e-18, 1e-10};
    for (int i = 0; i < 3; ++i) w[i] = 1 / (rtol * std::abs(y[i]) + atol[i]);
  }

 private:
  shearjam::linalg::CscMatrix matrix_;
  std::vector<Real> jacobian_ = std::vector<Real>(9, 0.0);
};

}  // namespace

TEST(CvodeIntegratorTest, DecayErrorShrinksAsToleranceTightens) {
  const Real e4 = decayErrorAtOne(1e-4), e6 = decayErrorAtOne(1e-6), e8 = decayErrorAtOne(1e-8);
  EXPECT_LT(e6, e4);
  EXPECT_LT(e8, e6);
  EXPECT_LT(e8, 1e-6);
}

TEST(CvodeIntegratorTest, RobertsonWithKlu) {
  RobertsonSystem robertson;
  CvodeIntegrator integrator(robertson, withRtol(1e-6));
  const Real y0[3] = {1, 0, 0};
  integrator.initialize(0, y0);

  runTo(integrator, 40.0);
  const Real* y = integrator.state();
  // Reference at t = 40 (Hairer & Wanner; cvRoberts_dns prints the same to its 5 digits).
  EXPECT_NEAR(y[0], 0.7158271, 1e-3 * 0.7158271);
  EXPECT_NEAR(y[1], 9.185535e-6, 1e-3 * 9.185535e-6);
  EXPECT_NEAR(y[2], 0.2841637, 1e-3 * 0.2841637);

  for (Real tOut = 400; tOut <= 4.00001e10; tOut *= 10) runTo(integrator, tOut);
  EXPECT_EQ(integrator.time(), 4e10);
  // Late times: y2 is quasi-steady, 1e4 y2 ~ 0.04 y1, so y1' ~ -3e7 (4e-6 y1)^2 and
  // y1 ~ 1 / (4.8e-4 t) = 5.208e-8 at t = 4e10 (the value cvRoberts_dns approaches as tolerances
  // tighten; its loose default run prints 5.2e-8 to 6.9e-8 depending on the version).
  EXPECT_NEAR(y[0], 5.208e-8, 0.02 * 5.208e-8);
  EXPECT_NEAR(y[0] + y[1] + y[2], 1.0, 1e-6);
  EXPECT_GT(y[1], 0.0);

  const auto c = integrator.counters();
  EXPECT_GT(c.steps, 100);
  EXPECT_LT(c.steps, 5000);
  EXPECT_EQ(robertson.klu.factorizations(), c.linear_setups);  // one KLU factorisation per setup
  EXPECT_EQ(robertson.klu.solves(), c.linear_solves);
  EXPECT_GT(c.jacobian_evals, 0);
  EXPECT_LT(c.jacobian_evals, c.linear_setups);  // CVODE lags the Jacobian: gamma-only rebuilds
  EXPECT_GE(c.nonlinear_iterations, c.steps);
}

TEST(CvodeIntegratorTest, RootAtKnownTime) {
  ScalarSystem ramp;
  ramp.source = 1;
  ramp.rootFunctions = {[](Real, Real y) { return y - 0.75; }};
  CvodeIntegrator integrator(ramp, withRtol(1e-8));
  const Real y0 = 0;
  integrator.initialize(0, &y0);
  CvodeIntegrator::StepResult r;
  do r = integrator.step(1.0);
  while (r.status == Status::Step);
  ASSERT_EQ(r.status, Status::Root);
  EXPECT_NEAR(r.t, 0.75, 1e-8);
  EXPECT_EQ(integrator.time(), r.t);
  EXPECT_NEAR(integrator.state()[0], 0.75, 1e-8);
  EXPECT_EQ(r.rootsFound, std::vector<int>{1});  // rising
  runTo(integrator, 1.0);
  EXPECT_NEAR(integrator.state()[0], 1.0, 1e-8);
  EXPECT_GT(integrator.counters().root_evals, 0);
}

TEST(CvodeIntegratorTest, RootDirectionIsHonoured) {
  ScalarSystem ramp;
  ramp.source = 1;
  // Both functions cross zero; only falling crossings are wanted: g0 rises at 0.25, g1 falls at 0.5.
  ramp.rootFunctions = {[](Real, Real y) { return y - 0.25; }, [](Real, Real y) { return 0.5 - y; }};
  ramp.directions = {-1, -1};
  CvodeIntegrator integrator(ramp, withRtol(1e-8));
  const Real y0 = 0;
  integrator.initialize(0, &y0);
  std::vector<CvodeIntegrator::StepResult> roots;
  for (auto r = integrator.step(1.0); r.status != Status::StopTime; r = integrator.step(1.0))
    if (r.status == Status::Root) roots.push_back(r);
  ASSERT_EQ(roots.size(), 1u);
  EXPECT_NEAR(roots[0].t, 0.5, 1e-8);
  EXPECT_EQ(roots[0].rootsFound, (std::vector<int>{0, -1}));
}

TEST(CvodeIntegratorTest, StopTimeInsideStepAfterRootIsInterpolated) {
  ScalarSystem ramp;
  ramp.source = 1;
  ramp.rootFunctions = {[](Real, Real y) { return y - 0.75; }};
  CvodeIntegrator integrator(ramp, withRtol(1e-8));
  const Real y0 = 0;
  integrator.initialize(0, &y0);
  while (integrator.step(10.0).status != Status::Root) {
  }
  // CVODE's internal step has gone past the root; a stop time just after the root lies inside it.
  runTo(integrator, 0.76);
  EXPECT_EQ(integrator.time(), 0.76);
  EXPECT_NEAR(integrator.state()[0], 0.76, 1e-8);
  runTo(integrator, 10.0);
  EXPECT_NEAR(integrator.state()[0], 10.0, 1e-6);
}

TEST(CvodeIntegratorTest, RestartAfterRightHandSideSwitch) {
  ScalarSystem ramp;
  ramp.source = 1;
  ramp.rootFunctions = {[](Real, Real y) { return y - 1.0; }};
  ramp.directions = {1};
  CvodeIntegrator integrator(ramp, withRtol(1e-6));
  const Real y0 = 0;
  integrator.initialize(0, &y0);
  CvodeIntegrator::StepResult r;
  do r = integrator.step(2.0);
  while (r.status == Status::Step);
  ASSERT_EQ(r.status, Status::Root);
  ASSERT_NEAR(r.t, 1.0, 1e-8);

  const auto before = integrator.counters();
  ramp.source = -2;  // the discontinuity
  integrator.restart(r.t, integrator.state());
  const auto atRestart = integrator.counters();
  EXPECT_EQ(atRestart.steps, before.steps);  // CVodeReInit zeroed CVODE's counters, ours stay
  EXPECT_EQ(atRestart.restarts, 1);

  int rootsAfterRestart = 0;
  for (r = integrator.step(2.0); r.status != Status::StopTime; r = integrator.step(2.0))
    rootsAfterRestart += r.status == Status::Root;
  EXPECT_EQ(rootsAfterRestart, 0);  // g = y - 1 falls now, and only rising crossings count
  EXPECT_NEAR(integrator.state()[0], -1.0, 1e-6);
  const auto after = integrator.counters();
  EXPECT_GT(after.steps, before.steps);
  EXPECT_GT(after.rhs_evals, before.rhs_evals);
  EXPECT_EQ(after.restarts, 1);
}

TEST(CvodeIntegratorTest, RestartRequestedByAfterStep) {
  ScalarSystem ramp;
  ramp.source = 1;
  ramp.rootFunctions = {[](Real, Real y) { return y - 1.0; }};
  bool switched = false;
  ramp.onStep = [&](Real, Real y) {
    StepRequest request;
    if (!switched && std::abs(y - 1.0) < 1e-9) {  // at the root: switch and ask for a restart
      switched = true;
      ramp.source = -2;
      request.restart = true;
    }
    return request;
  };
  CvodeIntegrator integrator(ramp, withRtol(1e-6));
  const Real y0 = 0;
  integrator.initialize(0, &y0);
  runTo(integrator, 2.0);
  EXPECT_TRUE(switched);
  EXPECT_NEAR(integrator.state()[0], -1.0, 1e-6);
  EXPECT_EQ(integrator.counters().restarts, 1);
}

TEST(CvodeIntegratorTest, RecoverableErrorMakesCvodeRetry) {
  ScalarSystem decay;
  decay.lambda = -1;
  int thrown = 0;
  decay.beforeRhs = [&](Real t) {
    if (t > 0.3 && thrown == 0) {
      ++thrown;
      throw shearjam::RecoverableError("contact overlap too large");
    }
  };
  CvodeIntegrator integrator(decay, withRtol(1e-8));
  const Real y0 = 1;
  integrator.initialize(0, &y0);
  runTo(integrator, 1.0);
  EXPECT_EQ(thrown, 1);
  EXPECT_NEAR(integrator.state()[0], std::exp(-1.0), 1e-6);
}

TEST(CvodeIntegratorTest, FatalRhsErrorThrowsNumericalErrorNamingIt) {
  ScalarSystem decay;
  decay.lambda = -1;
  decay.beforeRhs = [](Real t) {
    if (t > 0.5) throw std::runtime_error("viscosity table exhausted");
  };
  CvodeIntegrator integrator(decay, withRtol(1e-6));
  const Real y0 = 1;
  integrator.initialize(0, &y0);
  try {
    runTo(integrator, 1.0);
    FAIL() << "no exception";
  } catch (const shearjam::NumericalError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("viscosity table exhausted"), std::string::npos) << what;
    EXPECT_NE(what.find("right-hand side at t = 0.5"), std::string::npos) << what;
    EXPECT_NE(what.find("CV_RHSFUNC_FAIL"), std::string::npos) << what;
  }
}

TEST(CvodeIntegratorTest, FatalNewtonSolveErrorThrowsNumericalError) {
  ScalarSystem decay;
  decay.lambda = -1;
  long solves = 0;
  decay.beforeNewtonSolve = [&] {
    if (++solves == 20) throw std::runtime_error("factorisation lost");
  };
  CvodeIntegrator integrator(decay, withRtol(1e-6));
  const Real y0 = 1;
  integrator.initialize(0, &y0);
  try {
    runTo(integrator, 1.0);
    FAIL() << "no exception";
  } catch (const shearjam::NumericalError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("Newton solve"), std::string::npos) << what;
    EXPECT_NE(what.find("factorisation lost"), std::string::npos) << what;
    EXPECT_NE(what.find("CV_LSOLVE_FAIL"), std::string::npos) << what;
  }
}

// Runs to tEnd and expects a NumericalError whose message names every one of `words`.
void expectFailureNaming(CvodeIntegrator& integrator, Real tEnd, const std::vector<std::string>& words) {
  try {
    runTo(integrator, tEnd);
    FAIL() << "no exception";
  } catch (const shearjam::NumericalError& e) {
    for (const std::string& w : words) EXPECT_NE(std::string(e.what()).find(w), std::string::npos) << e.what();
  }
}

TEST(CvodeIntegratorTest, PersistentRecoverableErrorEventuallyFails) {
  ScalarSystem decay;
  decay.lambda = -1;
  decay.beforeRhs = [](Real t) {
    if (t > 0.5) throw shearjam::RecoverableError("always too large");
  };
  CvodeIntegrator integrator(decay, withRtol(1e-6));
  const Real y0 = 1;
  integrator.initialize(0, &y0);
  expectFailureNaming(integrator, 1.0, {"always too large"});
}

// CVODE treats any failure of a root function as fatal. A recoverable one (the model could not be
// evaluated at the step's end, for instance) goes back to the last returned state and retries with
// a quarter of the step, as a failed right-hand side does.
TEST(CvodeIntegratorTest, RecoverableRootFailureRetriesWithASmallerStep) {
  ScalarSystem decay;
  decay.lambda = -1;
  CvodeIntegrator* running = nullptr;
  long failures = 0;
  // Fails at every state more than 0.05 past the last returned one: only smaller steps get through.
  decay.rootFunctions = {[&](Real t, Real) -> Real {
    if (t - running->time() > 0.05) {
      ++failures;
      throw shearjam::RecoverableError("overlap too large at the step's end");
    }
    return 1;
  }};
  CvodeIntegrator integrator(decay, withRtol(1e-6));
  running = &integrator;
  const Real y0 = 1;
  integrator.initialize(0, &y0);
  runTo(integrator, 2.0);
  EXPECT_GT(failures, 0);
  EXPECT_NEAR(integrator.state()[0], std::exp(-2.0), 1e-5);
  EXPECT_EQ(integrator.counters().restarts, failures);  // one restart per retry
}

TEST(CvodeIntegratorTest, PersistentRecoverableRootFailureEndsTheRunPromptly) {
  ScalarSystem decay;
  decay.lambda = -1;
  long calls = 0;
  decay.rootFunctions = {[&](Real t, Real) -> Real {
    ++calls;
    if (t > 0.5) throw shearjam::RecoverableError("always too large");
    return 1;
  }};
  CvodeIntegrator integrator(decay, withRtol(1e-6));
  const Real y0 = 1;
  integrator.initialize(0, &y0);
  expectFailureNaming(integrator, 1.0, {"always too large", "CV_RTFUNC_FAIL"});
  EXPECT_LT(calls, 200);  // a few retries, not a creep towards t = 0.5
}

// A right-hand side that jumps just after the step's start (a spring leaving contact switches to
// its fast relaxation): CVODE must shrink the step by many orders of magnitude to cross the jump
// at a tight tolerance, a factor 5-10 per error-test failure. CVODE's own limit of 7 failures per
// step is not enough for this one; the project's default is.
TEST(CvodeIntegratorTest, ARightHandSideJumpNeedsMoreErrorTestFailuresThanCvodesDefault) {
  auto runWith = [](int maxErrorTestFailures) {
    ScalarSystem jump;
    jump.lambda = 0;
    jump.beforeRhs = [&jump](Real t) { jump.source = t < 0.5 ? 1.0 : 1e6; };
    IntegratorSettings s = withRtol(1e-8);
    s.maxErrorTestFailures = maxErrorTestFailures;
    CvodeIntegrator integrator(jump, s);
    const Real y0 = 0;
    integrator.initialize(0, &y0);
    // Arrive just before the jump with the history of the smooth part, as a step that ends just
    // before a contact opens does: every step from there crosses the jump, so it cannot creep up.
    runTo(integrator, 0.5 - 1e-12);
    runTo(integrator, 0.5 + 1e-6);
    return integrator.state()[0];
  };
  EXPECT_THROW(runWith(7), shearjam::NumericalError);
  const Real y = runWith(IntegratorSettings{}.maxErrorTestFailures);
  EXPECT_NEAR(y, 0.5 + 1e6 * 1e-6, 1e-4);
}

TEST(CvodeIntegratorTest, AfterStepMaxStepIsHonoured) {
  ScalarSystem decay;
  decay.lambda = -1;
  auto boundAt = [](Real t) { return t < 0.5 ? 0.01 : 0.002; };
  decay.onStep = [&](Real t, Real) { return StepRequest{false, boundAt(t)}; };
  CvodeIntegrator integrator(decay, withRtol(1e-6));
  const Real y0 = 1;
  integrator.initialize(0, &y0);
  Real boundInForce = 0;  // no bound before the first afterStep
  Real largest = 0;
  long steps = 0;
  for (;;) {
    const auto r = integrator.step(1.0);
    const Real h = integrator.lastStepSize();
    if (boundInForce > 0) {
      EXPECT_LE(h, boundInForce * (1 + 1e-12)) << "t = " << r.t;
    }
    largest = std::max(largest, h);
    ++steps;
    boundInForce = boundAt(r.t);
    if (r.status == Status::StopTime) break;
  }
  EXPECT_GT(steps, 50 + 250);  // 0.5 / 0.01 + 0.5 / 0.002, roughly
  EXPECT_GT(largest, 0.009);   // the bound is not far tighter than asked
  // Many small low-order steps, each at the local tolerance: the global error is some 10 rtol.
  EXPECT_NEAR(integrator.state()[0], std::exp(-1.0), 5e-5);
}

TEST(CvodeIntegratorTest, SettingsMaxStepIsHonoured) {
  ScalarSystem decay;
  decay.lambda = -1;
  IntegratorSettings settings;
  settings.maxStep = 0.05;
  CvodeIntegrator integrator(decay, settings);
  const Real y0 = 1;
  integrator.initialize(0, &y0);
  while (integrator.step(3.0).status != Status::StopTime)
    EXPECT_LE(integrator.lastStepSize(), 0.05 * (1 + 1e-12));
  integrator.setMaxStep(0);  // bound lifted: steps grow past it
  Real largest = 0;
  while (integrator.step(30.0).status != Status::StopTime)
    largest = std::max(largest, integrator.lastStepSize());
  EXPECT_GT(largest, 0.05);
}

TEST(CvodeIntegratorTest, InterpolatesInsideLastStep) {
  ScalarSystem decay;
  decay.lambda = -1;
  CvodeIntegrator integrator(decay, withRtol(1e-8));
  const Real y0 = 1;
  integrator.initialize(0, &y0);
  Real out = 0;
  integrator.interpolate(0.0, &out);  // before any step: the initial state
  EXPECT_EQ(out, 1.0);
  for (int k = 0; k < 20; ++k) integrator.step(1.0);
  const Real t = integrator.time() - 0.5 * integrator.lastStepSize();
  integrator.interpolate(t, &out);
  EXPECT_NEAR(out, std::exp(-t), 1e-6);
  EXPECT_THROW(integrator.interpolate(integrator.time() + 1.0, &out), shearjam::NumericalError);
}

TEST(CvodeIntegratorTest, ReinitializeWithNewSizeKeepsCounters) {
  // A system whose size changes between runs (as when the spring capacity runs out).
  class Decays : public OdeSystem {
   public:
    Index n = 1;
    Index size() const override { return n; }
    void rhs(Real, const Real* y, Real* ydot) override {
      for (Index i = 0; i < n; ++i) ydot[i] = -static_cast<Real>(i + 1) * y[i];
    }
    bool newtonSetup(Real, const Real*, Real gamma, bool) override {
      gamma_ = gamma;
      return true;
    }
    void newtonSolve(Real* b) override {
      for (Index i = 0; i < n; ++i) b[i] /= 1 + gamma_ * static_cast<Real>(i + 1);
    }
    void errorWeights(const Real* y, Real rtol, Real* w) const override {
      for (Index i = 0; i < n; ++i) w[i] = 1 / (rtol * std::abs(y[i]) + 1e-12);
    }

   private:
    Real gamma_ = 0;
  } system;

  CvodeIntegrator integrator(system, withRtol(1e-8));
  const Real y1 = 1;
  integrator.initialize(0, &y1);
  runTo(integrator, 1.0);
  const auto first = integrator.counters();
  ASSERT_GT(first.steps, 0);

  system.n = 2;
  const Real y2[2] = {integrator.state()[0], 1.0};
  integrator.initialize(1.0, y2);
  EXPECT_EQ(integrator.size(), 2);
  EXPECT_EQ(integrator.counters().steps, first.steps);
  runTo(integrator, 2.0);
  EXPECT_NEAR(integrator.state()[0], std::exp(-2.0), 1e-6);
  EXPECT_NEAR(integrator.state()[1], std::exp(-2.0), 1e-6);
  EXPECT_GT(integrator.counters().steps, first.steps);
  EXPECT_EQ(integrator.counters().restarts, 0);
}

TEST(CvodeIntegratorTest, StepToCurrentTimeReturnsStopTime) {
  ScalarSystem decay;
  decay.lambda = -1;
  CvodeIntegrator integrator(decay, withRtol(1e-6));
  const Real y0 = 1;
  integrator.initialize(0, &y0);
  EXPECT_EQ(integrator.step(0.0).status, Status::StopTime);
  EXPECT_THROW(integrator.step(-1.0), std::invalid_argument);
  runTo(integrator, 0.5);
  EXPECT_EQ(integrator.step(0.5).status, Status::StopTime);
  EXPECT_EQ(integrator.time(), 0.5);
}


namespace {

// y' = -y with one root function that records the trajectory rate CVODE passes it.
class RecordsTrajectoryRate : public ScalarSystem {
 public:
  RecordsTrajectoryRate() {
    lambda = -1;
    rootFunctions.push_back([](Real, Real y) { return y - 1e-3; });  // never crossed before t = 5
  }
  void roots(Real t, const Real* y, const Real* rate, Real* g) override {
    seen.push_back({t, y[0], rate ? rate[0] : std::nan("")});
    ScalarSystem::roots(t, y, rate, g);
  }
  struct Seen {
    Real t, y, rate;
  };
  std::vector<Seen> seen;
};

}  // namespace

TEST(CvodeIntegratorTest, RootFunctionsAndTheProtocolSeeTheInterpolantsDerivative) {
  RecordsTrajectoryRate ode;
  ode.atol = 1e-10;
  CvodeIntegrator integrator(ode, withRtol(1e-6));
  const Real y0 = 1;
  integrator.initialize(0, &y0);
  Real rate = 0;
  EXPECT_FALSE(integrator.trajectoryRate(&rate));  // no step yet: no interpolant
  runTo(integrator, 2.0);
  ASSERT_TRUE(integrator.trajectoryRate(&rate));
  // The trajectory of y' = -y moves at -y, to within the tolerance.
  EXPECT_NEAR(rate, -integrator.state()[0], 1e-4 * integrator.state()[0]);
  ASSERT_GT(ode.seen.size(), 10u);
  for (const auto& s : ode.seen) {
    ASSERT_FALSE(std::isnan(s.rate)) << "no rate at t = " << s.t;
    EXPECT_NEAR(s.rate, -s.y, 1e-3 * std::abs(s.y)) << "at t = " << s.t;
  }
  // After a restart the interpolant is gone until the next step.
  integrator.restart(integrator.time(), integrator.state());
  EXPECT_FALSE(integrator.trajectoryRate(&rate));
}
