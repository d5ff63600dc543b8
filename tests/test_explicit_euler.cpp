// ExplicitEulerIntegrator on problems with known answers: first-order convergence as the
// displacement cap shrinks, the cap and the step bounds honoured, roots reported at the end of the
// step that crosses them (directions as CVODE reports them), restarts; and the paper's scheme
// through the whole stress protocol against the BDF route.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <vector>

#include "ScalarOde.hpp"
#include "UserCaseRun.hpp"
#include "shearjam/core/Errors.hpp"
#include "shearjam/integrate/ExplicitEulerIntegrator.hpp"

namespace {

using shearjam::Index;
using shearjam::Real;
using shearjam::integrate::ExplicitEulerIntegrator;
using shearjam::integrate::IntegratorSettings;
using shearjam::integrate::OdeSystem;
using shearjam::integrate::StepRequest;
using shearjam::integrate::StepStatus;

// Euler never asks for a Newton matrix: the shared scalar ODE's Newton callbacks stay unused.
using shearjam::testing::ScalarSystem;

IntegratorSettings withCap(Real cap) {
  IntegratorSettings s;
  s.method = shearjam::integrate::Method::ExplicitEuler;
  s.maxDisplacement = cap;
  return s;
}

Real runTo(ExplicitEulerIntegrator& euler, Real tEnd) {
  while (euler.step(tEnd).status != StepStatus::StopTime) {
  }
  return euler.state()[0];
}

TEST(ExplicitEuler, FirstOrderInTheDisplacementCap) {
  // y' = -y from 1: exp(-1) at t = 1. Halving the cap halves the step, and the error with it.
  std::vector<Real> errors;
  for (const Real cap : {1e-2, 5e-3, 2.5e-3}) {
    ScalarSystem ode;
    ode.lambda = -1;
    ExplicitEulerIntegrator euler(ode, withCap(cap));
    const Real y0 = 1;
    euler.initialize(0, &y0);
    errors.push_back(std::abs(runTo(euler, 1.0) - std::exp(-1.0)));
  }
  const Real order1 = std::log2(errors[0] / errors[1]), order2 = std::log2(errors[1] / errors[2]);
  EXPECT_NEAR(order1, 1.0, 0.1);
  EXPECT_NEAR(order2, 1.0, 0.1);
}

TEST(ExplicitEuler, NoStepMovesTheStateFurtherThanTheCap) {
  ScalarSystem ode;
  ode.lambda = 0;
  ode.source = 3;  // y grows at rate 3: h = cap / 3 exactly
  ExplicitEulerIntegrator euler(ode, withCap(1e-3));
  const Real y0 = 0;
  euler.initialize(0, &y0);
  long steps = 0;
  Real previous = 0;
  while (euler.step(0.1).status != StepStatus::StopTime) {
    ++steps;
    EXPECT_LE(std::abs(euler.state()[0] - previous), 1e-3 * (1 + 1e-12));
    EXPECT_NEAR(euler.lastStepSize(), 1e-3 / 3, 1e-15);
    previous = euler.state()[0];
  }
  EXPECT_EQ(euler.time(), 0.1);  // lands on the stop time exactly
  EXPECT_EQ(steps, 299);          // 0.1 / (1e-3 / 3) = 300 steps, the last one the StopTime return
  EXPECT_NEAR(euler.state()[0], 0.3, 1e-12);
  EXPECT_EQ(euler.counters().steps, 300);
  EXPECT_EQ(euler.counters().rhs_evals, 300);
  EXPECT_EQ(euler.counters().linear_setups, 0);
}

TEST(ExplicitEuler, StepBoundsFromTheSettingsAndFromAfterStep) {
  ScalarSystem ode;
  ode.lambda = 0;
  ode.source = 1e-6;  // so slow that the cap alone would allow h = 1000
  IntegratorSettings s = withCap(1e-3);
  s.maxStep = 0.1;
  ExplicitEulerIntegrator euler(ode, s);
  const Real y0 = 0;
  euler.initialize(0, &y0);
  euler.step(10);
  EXPECT_DOUBLE_EQ(euler.lastStepSize(), 0.1);
  ode.onStep = [](Real, Real) { return StepRequest{false, 0.02}; };
  euler.step(10);  // the request arrives after this step and bounds the next one
  euler.step(10);
  EXPECT_DOUBLE_EQ(euler.lastStepSize(), 0.02);
}

TEST(ExplicitEuler, RootsAreReportedAtTheEndOfTheStepThatCrossesThem) {
  ScalarSystem ode;
  ode.lambda = 0;
  ode.source = 1;                                         // y = t
  ode.rootFunctions = {[](Real, Real y) { return y - 0.25; },   // rises through zero at t = 0.25
                       [](Real, Real y) { return 0.5 - y; },    // falls at t = 0.5
                       [](Real, Real y) { return y - 0.75; }};  // rises, but only falling ones wanted
  ode.directions = {0, -1, -1};
  ExplicitEulerIntegrator euler(ode, withCap(0.1));  // h = 0.1
  const Real y0 = 0;
  euler.initialize(0, &y0);
  std::vector<std::pair<Real, std::vector<int>>> roots;
  while (true) {
    const auto r = euler.step(1.0);
    if (r.status == StepStatus::Root) roots.emplace_back(r.t, r.rootsFound);
    if (r.status == StepStatus::StopTime) break;
  }
  ASSERT_EQ(roots.size(), 2u);
  EXPECT_NEAR(roots[0].first, 0.3, 1e-12);  // first state past 0.25
  EXPECT_EQ(roots[0].second, (std::vector<int>{1, 0, 0}));
  EXPECT_NEAR(roots[1].first, 0.5, 1e-12);  // g reaches exactly zero: found (CVODE too)
  EXPECT_EQ(roots[1].second, (std::vector<int>{0, -1, 0}));
}

TEST(ExplicitEuler, ARestartAtARootDoesNotReportItAgain) {
  ScalarSystem ode;
  ode.lambda = 0;
  ode.source = 1;
  ode.rootFunctions = {[](Real, Real y) { return y - 0.5; }};
  ExplicitEulerIntegrator euler(ode, withCap(0.125));
  const Real y0 = 0;
  euler.initialize(0, &y0);
  while (euler.step(1.0).status != StepStatus::Root) {
  }
  EXPECT_EQ(euler.time(), 0.5);  // 4 steps of 0.125 land on the root: g = 0 there
  euler.restart(euler.time(), euler.state());
  EXPECT_EQ(euler.counters().restarts, 1);
  long rootsAfter = 0;
  while (true) {
    const auto r = euler.step(1.0);
    rootsAfter += r.status == StepStatus::Root;
    if (r.status == StepStatus::StopTime) break;
  }
  EXPECT_EQ(rootsAfter, 0);  // g leaves zero upwards: no new crossing
}

TEST(ExplicitEuler, AStateThatBlowsUpIsANumericalErrorNamingTheTime) {
  ScalarSystem ode;
  ode.lambda = -1e300;  // h = cap / |rate| is fine, but the product overflows
  IntegratorSettings s = withCap(1e-3);
  ExplicitEulerIntegrator euler(ode, s);
  const Real y0 = 1e300;
  euler.initialize(0, &y0);
  try {
    euler.step(1.0);
    FAIL() << "no error";
  } catch (const shearjam::NumericalError& e) {
    EXPECT_NE(std::string(e.what()).find("not finite"), std::string::npos) << e.what();
  }
}

// The paper's scheme through the stress protocol: the same model, outputs and counters. On a dense
// suspension that jams within a small strain, its jammed state agrees with the BDF route's to
// within what the first-order error of a 1e-3 a cap allows, and it takes more (cheaper) steps.
TEST(ExplicitEuler, DenseSuspensionJamsLikeTheBdfRoute) {
  using shearjam::testing::UserCaseRun;
  UserCaseRun bdf({"system.area_fraction=0.86", "protocol.stage=1"});
  UserCaseRun euler({"system.area_fraction=0.86", "protocol.stage=1", "integrator.method=explicit_euler"});
  const auto a = bdf.run(), b = euler.run();
  ASSERT_EQ(a.stages.size(), 1u);
  ASSERT_EQ(b.stages.size(), 1u);
  EXPECT_TRUE(a.stages[0].jammed());
  EXPECT_TRUE(b.stages[0].jammed());
  // Measured: the strains agree to 7e-5 of their value, Z exactly, sigma_xy/P to 1e-7.
  EXPECT_NEAR(b.stages[0].strain, a.stages[0].strain, 1e-3 * std::abs(a.stages[0].strain));
  EXPECT_NEAR(b.stages[0].Z, a.stages[0].Z, 1e-12);
  EXPECT_NEAR(b.stages[0].sigmaXYoverP, a.stages[0].sigmaXYoverP, 1e-5);
  EXPECT_GT(b.counters.steps, a.counters.steps);
  EXPECT_EQ(b.counters.linear_setups, 0);
  EXPECT_EQ(b.counters.rhs_evals, b.counters.steps);  // one evaluation per step
}

}  // namespace
