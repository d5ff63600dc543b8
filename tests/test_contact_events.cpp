// Located contact events ([integrator] contact_events = located; numerics.md, "Located contact
// events"): with mu = infinity the model holds every pair's contact phase between accepted steps,
// so the right-hand side is smooth inside a step, and the integrator cuts a step that carries a pair
// past a phase edge back to the crossing, located on the step's interpolant, and restarts there.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "shearjam/dynamics/StressControlledModel.hpp"
#include "shearjam/integrate/CvodeIntegrator.hpp"

namespace shearjam {
namespace {

constexpr Real kn = 150, kt = 75, de = 2e-4, rtol = 1e-6;

// Discs in a large sheared box, contacts and mu = infinity springs with the engagement ramp, no
// lubrication: out of contact gdot = sigma = 1 and every disc moves affinely.
Scene discScene(std::size_t discs) {
  Scene scene;
  scene.lx = scene.ly = 60;
  scene.radius.assign(discs, 1.0);
  scene.contact = NormalContactParameters{kn};
  scene.friction = TangentialSpringParameters{kt, std::numeric_limits<Real>::infinity(), 1e-3, de};
  return scene;
}

integrate::IntegratorSettings locating(Real eventStepRatio = 1) {
  integrate::IntegratorSettings s;
  s.rtol = rtol;
  s.modeEvents = integrate::ModeEvents::Located;
  s.eventStepRatio = eventStepRatio;
  return s;
}

// j above and to the left of i at 120 degrees, gap h0: the shear brings j onto i, first contact at
// |r(t)| = 2 with r(t) = (dx + dy t, dy) while no force acts.
struct Approach {
  Real dx, dy;
  explicit Approach(Real h0) : dx((2 + h0) * std::cos(2 * M_PI / 3)), dy((2 + h0) * std::sin(2 * M_PI / 3)) {}
  Real contactTime() const { return (-std::sqrt(4 - dy * dy) - dx) / dy; }
  Real gapRate(Real t) const { return (dx + dy * t) / 2; }  // d|r|/dt = r_x dy / |r| at |r| = 2
};

TEST(LocatedContactEvents, OnsetIsLocatedAtTheAnalyticContactTimeAndTheNextStepsDoNotFail) {
  StressControlledModel model(discScene(2));
  model.setImposedStress(1);
  const Approach a(0.05);
  std::vector<Real> y = model.makeState({{30, 30}, {30 + a.dx, 30 + a.dy}}, {0, 0}, 0);
  integrate::CvodeIntegrator cvode(model, locating(0));
  cvode.initialize(0, y.data());
  while (model.contactEvents().onsets == 0) {
    ASSERT_LT(cvode.time(), 1.0) << "no onset located";
    cvode.step(1.0);
  }
  const integrate::SolverCounters atOnset = cvode.counters();
  EXPECT_EQ(atOnset.located_events, 1);
  EXPECT_EQ(atOnset.nonlinear_failures, 0);
  // Located past the crossing by at most the event tolerance rtol d_e in the overlap: in time, that
  // over the rate at which the gap closes.
  const Real t = cvode.time();
  const Real gap = model.evaluate(cvode.state()).pairs.at(0).gap;
  EXPECT_LT(gap, 0);
  EXPECT_GE(gap, -rtol * de);
  EXPECT_NEAR(t, a.contactTime(), rtol * de / std::abs(a.gapRate(a.contactTime())));
  // The integrator restarted there; its first step, estimated by CVODE from the new right-hand
  // side (event_step_ratio 0), goes through without a Newton or error-test failure. (With the
  // default ratio 1 the free flight's long step is tried first and cut: 3 Newton failures here,
  // docs/performance.md.)
  EXPECT_EQ(atOnset.restarts, 1);
  for (int k = 0; k < 3; ++k) cvode.step(1.0);
  const integrate::SolverCounters after = cvode.counters();
  EXPECT_EQ(after.nonlinear_failures, 0);
  EXPECT_EQ(after.error_test_failures, atOnset.error_test_failures);
  EXPECT_GT(model.evaluate(cvode.state()).pairs.at(0).gap, -de) << "still on the ramp, before its end";
}

TEST(LocatedContactEvents, OpeningWithALoadedSpringIsLocatedAndTheSpringThenRelaxes) {
  StressControlledModel model(discScene(2));
  model.setImposedStress(1);
  // j above and to the right of i at 60 degrees, overlapping inside the ramp: the shear pulls them
  // apart. The spring is loaded (a contact that has rolled a while).
  const Real angle = M_PI / 3, overlap = 0.5 * de, spring = 1e-3;
  const Vec2 n{std::cos(angle), std::sin(angle)};
  std::vector<Real> y = model.makeState({{30, 30}, {30 + (2 - overlap) * n.x, 30 + (2 - overlap) * n.y}}, {0, 0}, 0);
  const Index slot = model.springSlots().slotOf().at(0);
  ASSERT_GE(slot, 0);
  const Index s = model.layout().spring(slot);
  y[s] = spring;
  integrate::CvodeIntegrator cvode(model, locating());
  cvode.initialize(0, y.data());
  while (model.contactEvents().openings == 0) {
    ASSERT_LT(cvode.time(), 1.0) << "no opening located";
    cvode.step(1.0);
  }
  const Real tOpen = cvode.time();
  const Real gap = model.evaluate(cvode.state()).pairs.at(0).gap;
  EXPECT_GE(gap, 0);
  EXPECT_LE(gap, rtol * de);
  EXPECT_EQ(cvode.counters().located_events, 1);
  // Up to the opening the contact held its spring (mu = infinity: it follows the surfaces); the
  // force k_t s min(1, d / d_e) was engaged continuously and is ~0 at the opening.
  const Real sOpen = cvode.state()[s];
  EXPECT_GT(std::abs(sOpen), 0.1 * spring);
  EXPECT_LT(std::abs(kt * sOpen * gap / de), 1e-6);
  // Out of contact it relaxes as ds/dt = -s / tau_r (tau_r = 1e-3): model.md §4's "dropped".
  const Real tau = 1e-3;
  while (cvode.time() < tOpen + 5 * tau) cvode.step(tOpen + 5 * tau);
  // To within twice the spring's absolute tolerance rtol * a (0.2 % of the 0.9e-3 it relaxed by):
  // the exponential is integrated, not put in.
  EXPECT_NEAR(cvode.state()[s], sOpen * std::exp(-5), 2 * rtol);
  EXPECT_EQ(cvode.counters().nonlinear_failures, 0);
}

TEST(LocatedContactEvents, ManyOnsetsInOneStepAreEachHandledOnceAndNoneIsLost) {
  // Eight independent pairs, far apart, whose onsets fall within 1e-6 t0 of one another (inside one
  // step of this integration); the first two at the same instant, which one restart takes together.
  constexpr int pairs = 8;
  StressControlledModel model(discScene(2 * pairs));
  model.setImposedStress(1);
  std::vector<Vec2> x;
  for (int k = 0; k < pairs; ++k) {
    const Approach a(0.05 + (k < 2 ? 0 : 1e-7 * k));
    const Vec2 xi{6.0 + 12.0 * (k % 4), 10.0 + 20.0 * (k / 4)};
    x.push_back(xi);
    x.push_back({xi.x + a.dx, xi.y + a.dy});
  }
  std::vector<Real> y = model.makeState(x, std::vector<Real>(x.size(), 0.0), 0);
  integrate::CvodeIntegrator cvode(model, locating());
  cvode.initialize(0, y.data());
  // Until every overlap is about half the ramp (the gaps close at ~0.5 a/t0 there).
  const Real tEnd = Approach(0.05).contactTime() + 1e-6 * pairs + 0.5 * de / 0.5;
  while (cvode.time() < tEnd) cvode.step(tEnd);
  EXPECT_EQ(model.contactEvents().onsets, pairs);
  EXPECT_EQ(model.contactEvents().openings, 0);
  EXPECT_EQ(model.contactEvents().rampCrossings, 0);
  const integrate::SolverCounters c = cvode.counters();
  EXPECT_GE(c.located_events, 1);
  EXPECT_LT(c.located_events, pairs) << "the simultaneous pair shares one located event";
  // Every pair touches at the end, and the model evaluates each as touching.
  const Evaluation& e = model.evaluate(cvode.state());
  int touching = 0;
  for (const PairGeometry& g : e.pairs) touching += NormalContact::inContact(g) && g.gap < 0;
  EXPECT_EQ(touching, pairs);
}

// Without located events (forward Euler, or contact_events = inside) the same approach is crossed
// inside a step: the phases follow the gaps, and the onset is counted at the step after it.
TEST(LocatedContactEvents, InsideStepsCountTheOnsetWithoutLocatingIt) {
  StressControlledModel model(discScene(2));
  model.setImposedStress(1);
  const Approach a(0.05);
  std::vector<Real> y = model.makeState({{30, 30}, {30 + a.dx, 30 + a.dy}}, {0, 0}, 0);
  integrate::IntegratorSettings inside = locating();
  inside.modeEvents = integrate::ModeEvents::Inside;
  integrate::CvodeIntegrator cvode(model, inside);
  cvode.initialize(0, y.data());
  EXPECT_FALSE(model.locksModes());
  while (cvode.time() < a.contactTime() + 0.05) cvode.step(a.contactTime() + 0.05);
  EXPECT_EQ(model.contactEvents().onsets, 1);
  EXPECT_EQ(cvode.counters().located_events, 0);
}

}  // namespace
}  // namespace shearjam
