// Jamming is a state, not a crossing (JamConfirmation.hpp): a rate that passes through zero while
// the velocities are small is not a jam; a state that stays below both thresholds is. The root
// function reads the rate of the computed trajectory where the stepper gives one.
#include <gtest/gtest.h>

#include <cmath>

#include "UserCaseRun.hpp"
#include "shearjam/dynamics/StressControlledModel.hpp"
#include "shearjam/protocol/JamConfirmation.hpp"
#include "shearjam/protocol/RecentStrain.hpp"
#include "shearjam/run/ResultJson.hpp"

namespace shearjam {
namespace {

constexpr Real kRateThreshold = 1e-8;

// Feeds a rate signal gdot(t) sampled at steps of dt, with max|V| below its threshold throughout;
// a candidate wherever |gdot| falls below the threshold. Returns the verdict at the end.
JamConfirmation::Verdict feed(JamConfirmation& c, Real (*gdot)(Real), Real dt, int steps) {
  JamConfirmation::Verdict last = JamConfirmation::Verdict::Flowing;
  bool wasBelow = false;
  for (int k = 1; k <= steps; ++k) {
    const Real t = k * dt;
    const bool below = std::abs(gdot(t)) < kRateThreshold;
    last = c.observe(1.0, t, below, below && !wasBelow);
    wasBelow = below;
    if (last == JamConfirmation::Verdict::Confirmed) break;
  }
  return last;
}

// The rate flickers through zero (-7.8e-6 to +7.8e-6, as seen at N = 128, phi = 0.80): it is
// below 1e-8 only at the one step that lands next to the zero.
Real flickering(Real t) { return 7.8e-6 * std::sin(2 * M_PI * (t - 0.5) / 4); }
// A rate that decays exponentially: a real jam.
Real decaying(Real t) { return 1e-3 * std::exp(-2 * t); }

TEST(JamConfirmation, RateCrossingZeroIsNotAJam) {
  JamConfirmation c;
  // dt = 0.5 puts a step exactly on the zero at t = 0.5, then 1e-6 away from it.
  const JamConfirmation::Verdict v = feed(c, flickering, 0.5, 40);
  EXPECT_NE(v, JamConfirmation::Verdict::Confirmed);
  EXPECT_GE(c.unconfirmed, 2) << "each pass through zero is a rejected candidate";
}

TEST(JamConfirmation, DecayingRateIsConfirmedAfterTheWindow) {
  JamConfirmation c;
  const Real dt = 0.1;
  JamConfirmation::Verdict v = JamConfirmation::Verdict::Flowing;
  Real confirmedAt = -1;
  bool wasBelow = false;
  for (int k = 1; k <= 200 && v != JamConfirmation::Verdict::Confirmed; ++k) {
    const Real t = k * dt;
    const bool below = decaying(t) < kRateThreshold;
    v = c.observe(1.0, t, below, below && !wasBelow);
    wasBelow = below;
    if (v == JamConfirmation::Verdict::Confirmed) confirmedAt = t;
  }
  ASSERT_EQ(v, JamConfirmation::Verdict::Confirmed);
  const Real crossing = std::log(1e-3 / kRateThreshold) / 2;  // 5.76
  EXPECT_GE(confirmedAt, crossing + 1.0 - 1e-12);
  EXPECT_LT(confirmedAt, crossing + 1.0 + 2 * dt);
  EXPECT_EQ(c.unconfirmed, 0);
}

TEST(JamConfirmation, NeedsSeveralStepsEvenWhenOneStepCoversTheWindow) {
  JamConfirmation c;
  EXPECT_EQ(c.observe(1.0, 0, true, true), JamConfirmation::Verdict::Pending);
  EXPECT_EQ(c.observe(1.0, 5, true, false), JamConfirmation::Verdict::Pending);
  EXPECT_EQ(c.observe(1.0, 10, true, false), JamConfirmation::Verdict::Pending);
  EXPECT_EQ(c.observe(1.0, 15, true, false), JamConfirmation::Verdict::Confirmed);
}

TEST(JamConfirmation, ZeroWindowConfirmsAtOnce) {
  JamConfirmation c;
  EXPECT_EQ(c.observe(0, 1, true, true), JamConfirmation::Verdict::Confirmed);
}

// A real stage: its time to jam is that of the located jam, at least the window (1 t0) before the
// confirmation that ends the stage; a stage that ends unjammed has none.
TEST(JamConfirmation, AJammedStageReportsTheTimeOfItsJamNotOfItsConfirmation) {
  testing::UserCaseRun jams({"system.area_fraction=0.80", "protocol.stage=1"});
  const StageResult s = jams.run().stages.at(0);
  ASSERT_TRUE(s.jammed());
  ASSERT_TRUE(s.timeToJam.has_value());
  EXPECT_GT(*s.timeToJam, 0);
  EXPECT_LE(*s.timeToJam + 1.0, s.duration);
  EXPECT_EQ(app::stageResultFromJson(app::stageResultJson(s)).timeToJam, s.timeToJam);  // summary.json, checkpoints
  testing::UserCaseRun flows({"system.area_fraction=0.80", "protocol.stage=1", "protocol.max_strain=0.005"});
  const StageResult f = flows.run().stages.at(0);
  ASSERT_EQ(f.end, StageEnd::StrainLimit);
  EXPECT_FALSE(f.timeToJam.has_value());
}

}  // namespace
}  // namespace shearjam

namespace shearjam {
namespace {

// The second reading of the trajectory's rate: the secant over the last two steps. A two-step
// cycle at rest (the strain +d, -d, +d, h = 4.27 t0, as measured at k_n = 1500) reads zero where
// the interpolant's derivative reads +-d/h; a steady or decaying flow reads at least its rate at
// the step's end, so taking the smaller of the two changes nothing there.
TEST(RecentStrain, TheSecantOverTwoStepsSeesATwoStepCycleStandStill) {
  RecentStrain r;
  EXPECT_FALSE(r.twoStepRate());
  const Real h = 4.27, d = 1.5e-7;
  for (int k = 0; k < 6; ++k) {
    r.push(k * h, 0.12 + (k % 2 ? d : 0));
    if (k < 2) EXPECT_FALSE(r.twoStepRate()) << k;
  }
  ASSERT_TRUE(r.twoStepRate());
  EXPECT_LT(*r.twoStepRate(), 1e-15);          // the cycle's mean rate: 0
  EXPECT_GT(d / h, 3 * kRateThreshold);        // what a one-step reading gives: above the threshold
  RecentStrain decay;  // gdot = exp(-t / 10): the secant exceeds the end point's rate
  Real strain = 0;
  for (int k = 0; k <= 20; ++k) {
    const Real t = k * 2.0;
    strain = 10 * (1 - std::exp(-t / 10));
    decay.push(t, strain);
    if (k >= 2) EXPECT_GT(*decay.twoStepRate(), std::exp(-t / 10)) << t;
  }
  decay.clear();
  EXPECT_FALSE(decay.twoStepRate());
}

// Two free discs in a sheared box: they move affinely (max|V| = 0) at gdot = sigma = 1.
TEST(JamRoot, ReadsTheTrajectorysStrainRateWhereTheStepperGivesOne) {
  Scene scene;
  scene.lx = scene.ly = 40;
  scene.radius = {1, 1};
  scene.contact = NormalContactParameters{150};
  StressControlledModel model(scene);
  model.setImposedStress(1);
  model.rootSettings() = RootSettings{1e-3, kRateThreshold, 0, 5};
  const std::vector<Real> y = model.makeState({{10, 20}, {30, 20}}, {0, 0}, 0);
  ASSERT_NEAR(model.evaluate(y.data()).shearRate, 1, 1e-12);
  std::vector<Real> g(model.numRoots()), rate(y.size(), 0);
  // Without a trajectory the rate evaluated at the state decides: flowing.
  model.roots(0, y.data(), nullptr, g.data());
  EXPECT_NEAR(g[RootIndex::jammed], std::log(1 / kRateThreshold), 1e-9);
  // A trajectory whose strain stands still is jammed, whatever the evaluated rate says.
  model.roots(0, y.data(), rate.data(), g.data());
  EXPECT_LT(g[RootIndex::jammed], 0);
  rate[model.layout().strain()] = 1e-6;
  model.roots(0, y.data(), rate.data(), g.data());
  EXPECT_NEAR(g[RootIndex::jammed], std::log(1e-6 / kRateThreshold), 1e-9);
}

}  // namespace
}  // namespace shearjam
