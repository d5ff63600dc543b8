// Stick/slip switches of finite friction at contact onset (model.md §4): the cone has zero radius
// when a contact forms, so the slip function mu F_n - k_t |s| only touches zero there; the onset is
// located by the gap instead, and the contact starts sliding when the surfaces move tangentially
// faster than the cone opens. Then the Coulomb bound |k_t s| <= mu F_n holds along a whole
// collision.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <ostream>
#include <vector>

#include "TestScenes.hpp"
#include "shearjam/dynamics/StressControlledModel.hpp"
#include "shearjam/protocol/ShearProtocol.hpp"

namespace shearjam {
namespace {

// Not a user's k_n and k_t: mu k_n / k_t = 1 makes the onset angles below come out analytically.
constexpr Real kn = 100, kt = 50, mu = 0.5;  // mu k_n / k_t = 1
// The relative tolerance the protocol passes when it applies the roots (a run's default).
const Real kRtol = integrate::IntegratorSettings{}.rtol;

// Two discs in a large sheared box, contacts and finite friction, no lubrication: out of contact
// gdot = sigma = 1, the discs move affinely and spin at -gdot/2.
Scene twoDiscScene(Real ai, Real aj) {
  Scene scene;
  scene.lx = scene.ly = 40;
  scene.radius = {ai, aj};
  scene.contact = NormalContactParameters{kn};
  scene.friction = TangentialSpringParameters{kt, mu, 1e-3};
  return scene;
}

struct OnsetCase {
  Real angle;  // of n = r_ij / r, j above i
  bool slides;
};
void PrintTo(const OnsetCase& c, std::ostream* os) { *os << "angle=" << c.angle << (c.slides ? " slides" : " sticks"); }

class ContactOnset : public ::testing::TestWithParam<OnsetCase> {};

// With unit radii and gdot = 1, at contact v_t = 1 - 2 n_y^2 and the cone rate is
// (mu k_n / k_t) dd/dt = -2 n_x n_y: at 100 and 160 degrees |v_t| exceeds it, at 135 degrees not.
TEST_P(ContactOnset, GapRootDecidesTheMode) {
  const OnsetCase c = GetParam();
  StressControlledModel model(twoDiscScene(1, 1));
  model.setImposedStress(1);
  const Vec2 n{std::cos(c.angle), std::sin(c.angle)}, xi{20, 20};
  auto stateAtGap = [&](Real h) { return model.makeState({xi, xi + (2 + h) * n}, {0, 0}, 0); };
  std::vector<Real> before = stateAtGap(1e-7), after = stateAtGap(-1e-9);
  const Index slot = model.springSlots().slotOf().at(0);
  ASSERT_GE(slot, 0);
  const Index slip = RootIndex::firstSpring + 2 * slot, onset = slip + 1;
  std::vector<Real> gBefore(model.numRoots()), gAfter(model.numRoots());
  model.roots(0, before.data(), nullptr, gBefore.data());
  model.roots(0, after.data(), nullptr, gAfter.data());
  // The onset function falls through zero (the direction CVODE watches); the slip function of the
  // spring s = 0 does not.
  EXPECT_EQ(model.rootDirections()[onset], -1);
  EXPECT_GT(gBefore[onset], 0);
  EXPECT_LT(gAfter[onset], 0);
  EXPECT_LT(gBefore[slip], 0);
  EXPECT_GE(gAfter[slip], 0);

  std::vector<int> found(model.numRoots(), 0);
  found[onset] = -1;
  const Evaluation& e0 = model.evaluate(after.data());
  const Real vt = model.terms().springs()->law().slidingVelocity(e0.pairs[0]).apply(
      (PairVector() << e0.rates.segment<3>(0), e0.rates.segment<3>(3)).finished(), e0.shearRate);
  EXPECT_NEAR(vt, 1 - 2 * n.y * n.y, 1e-6);
  const bool restart = model.applySpringRoots(found, after, kRtol);
  EXPECT_EQ(restart, c.slides);
  const Real s = after[model.layout().spring(slot)];
  if (c.slides) {
    ASSERT_EQ(model.springMode(slot), SpringMode::Slide);
    EXPECT_EQ(model.slipSwitches(), 1);
    // On the (zero) cone, with the direction of v_t.
    EXPECT_EQ(std::abs(s), std::numeric_limits<Real>::min());
    EXPECT_EQ(s > 0, vt > 0);
    // The spring then grows along the cone: ds/dt = sgn(v_t) mu/k_t dF_n/dt.
    const Evaluation& e = model.evaluate(after.data());
    EXPECT_GT(e.coneRate[0], 0);
    EXPECT_DOUBLE_EQ(e.rates(model.layout().spring(slot)), (vt > 0 ? 1 : -1) * e.coneRate[0]);
  } else {
    EXPECT_EQ(model.springMode(slot), SpringMode::Stick);
    EXPECT_EQ(model.slipSwitches(), 0);
    EXPECT_EQ(s, 0.0);
  }
}

INSTANTIATE_TEST_SUITE_P(Angles, ContactOnset,
                         ::testing::Values(OnsetCase{100 * M_PI / 180, true}, OnsetCase{160 * M_PI / 180, true},
                                           OnsetCase{135 * M_PI / 180, false}));

// A sliding contact that opens sticks again, as an opening and not as a new contact: no slip
// switch, its spring kept (it relaxes out of contact), and the onset root armed for the re-touch.
// (The mode used to be switched inside the integrator's step, before the step's roots were
// applied, so the opening was taken for an onset: a counted slip switch and s = +-DBL_MIN.)
TEST(ContactOpening, SlidingContactThatOpensSticksWithoutASlipSwitch) {
  StressControlledModel model(twoDiscScene(1, 1));
  model.setImposedStress(1);
  const Real angle = 100 * M_PI / 180;  // forms sliding (ContactOnset above)
  const Vec2 n{std::cos(angle), std::sin(angle)}, xi{20, 20};
  std::vector<Real> y = model.makeState({xi, xi + (2 - 1e-9) * n}, {0, 0}, 0);
  const Index slot = model.springSlots().slotOf().at(0);
  const Index onset = RootIndex::firstSpring + 2 * slot + 1;
  std::vector<int> found(model.numRoots(), 0);
  found[onset] = -1;
  ASSERT_TRUE(model.applySpringRoots(found, y, kRtol));
  ASSERT_EQ(model.springMode(slot), SpringMode::Slide);
  ASSERT_EQ(model.slipSwitches(), 1);
  // It slides along the cone for a while, then the discs separate: the stick function of the
  // sliding slot falls to -1 there, which is the root CVODE reports.
  const Real spring = 2e-4;
  y[model.layout().spring(slot)] = spring;
  const StateLayout& L = model.layout();
  y[L.x(1)] = xi.x + 2.01 * n.x;
  y[L.y(1)] = xi.y + 2.01 * n.y;
  ASSERT_GT(model.evaluate(y.data()).pairs[0].gap, 0);
  const integrate::StepRequest request = model.afterStep(0, y.data());
  EXPECT_FALSE(request.restart) << "the mode changes only when the protocol applies the roots";
  EXPECT_EQ(model.springMode(slot), SpringMode::Slide);
  EXPECT_TRUE(model.applySpringRoots(found, y, kRtol)) << "a restart: the slot's root functions change";
  EXPECT_EQ(model.springMode(slot), SpringMode::Stick);
  EXPECT_EQ(model.slipSwitches(), 1) << "an opening is not a slip switch";
  EXPECT_EQ(y[L.spring(slot)], spring) << "the spring is kept; it relaxes out of contact";
  // The onset root is armed again: on re-touch the gap falls through zero.
  std::vector<Real> g(model.numRoots());
  model.roots(0, y.data(), nullptr, g.data());
  EXPECT_DOUBLE_EQ(g[onset], model.evaluate(y.data()).pairs[0].gap);
}

// A spring left over from an earlier contact (it relaxes out of contact, but not at once) is
// dropped when the contact forms: the cone has no room for it.
TEST(ContactOnsetSpring, LeftoverSpringIsDropped) {
  StressControlledModel model(twoDiscScene(1, 1));
  model.setImposedStress(1);
  const Real angle = 135 * M_PI / 180;
  const Vec2 n{std::cos(angle), std::sin(angle)}, xi{20, 20};
  std::vector<Real> y = model.makeState({xi, xi + (2 - 1e-9) * n}, {0, 0}, 0);
  const Index slot = model.springSlots().slotOf().at(0);
  y[model.layout().spring(slot)] = 1e-3;
  std::vector<int> found(model.numRoots(), 0);
  found[RootIndex::firstSpring + 2 * slot + 1] = -1;
  EXPECT_TRUE(model.applySpringRoots(found, y, kRtol));
  EXPECT_EQ(y[model.layout().spring(slot)], 0.0);
  EXPECT_EQ(model.springMode(slot), SpringMode::Stick);
}

// A spring left over from an earlier contact that is within the spring tolerance (rtol times
// scale_spring) is kept at onset, whichever integrator runs the protocol: the tolerance comes from
// the integrator settings, not from the BDF route's error weights (explicit Euler computes none).
// A drop sets the spring to exactly zero, which nothing else does.
class LeftoverSpringAtOnset : public ::testing::TestWithParam<integrate::Method> {};

class SpringAtEverySample : public ProtocolObserver {
 public:
  SpringAtEverySample(const StressControlledModel& m, Index slot) : model_(m), slot_(slot) {}
  void onSample(const Sample& s) override {
    const Evaluation& e = *s.evaluation;
    springs.push_back(e.state[model_.layout().spring(slot_)]);
    touching = touching || NormalContact::inContact(e.pairs.at(0));
  }
  const StressControlledModel& model_;
  Index slot_;
  std::vector<Real> springs;
  bool touching = false;
};

// The run of the test below with a leftover spring of `leftoverInTolerances` spring tolerances:
// every sample's spring.
std::vector<Real> springsOfRun(integrate::Method method, Real leftoverInTolerances) {
  Scene scene = twoDiscScene(1, 1);
  scene.friction->relaxationTime = 1;  // slow, so that the leftover is still there at onset
  StressControlledModel model(scene);
  const Real angle = 135 * M_PI / 180;  // the contact forms sticking (ContactOnset above)
  const Vec2 n{std::cos(angle), std::sin(angle)}, xi{20, 20};
  std::vector<Real> y0 = model.makeState({xi, xi + (2 + 1e-3) * n}, {0, 0}, 0);
  const Index slot = model.springSlots().slotOf().at(0);
  EXPECT_GE(slot, 0);
  if (slot < 0) return {};
  integrate::IntegratorSettings settings;
  settings.method = method;
  y0[model.layout().spring(slot)] = leftoverInTolerances * settings.rtol * model.toleranceScales().spring;
  StagePlan plan;
  plan.stresses = {1};
  plan.maxStageStrain = 0.01;
  plan.sampleSteps = 1;
  ShearProtocol protocol(model, settings, plan);
  SpringAtEverySample observed(model, slot);
  protocol.addObserver(observed);
  const ProtocolResult r = protocol.run(y0);
  EXPECT_EQ(r.stages.at(0).end, StageEnd::StrainLimit);
  EXPECT_TRUE(observed.touching) << "the discs never touched";
  EXPECT_EQ(model.slipSwitches(), 0) << "the contact was to form sticking";
  return observed.springs;
}

TEST_P(LeftoverSpringAtOnset, ASpringWithinTheToleranceIsKept) {
  const std::vector<Real> springs = springsOfRun(GetParam(), 1e-2);
  for (std::size_t k = 0; k < springs.size(); ++k)
    ASSERT_NE(springs[k], 0.0) << "the leftover spring was dropped (sample " << k << ")";
}

TEST_P(LeftoverSpringAtOnset, ASpringBeyondTheToleranceIsDropped) {
  const std::vector<Real> springs = springsOfRun(GetParam(), 10);
  ASSERT_FALSE(springs.empty());
  EXPECT_NE(springs.front(), 0.0);
  EXPECT_NE(std::find(springs.begin(), springs.end(), 0.0), springs.end()) << "the onset kept the spring";
}

INSTANTIATE_TEST_SUITE_P(Integrators, LeftoverSpringAtOnset,
                         ::testing::Values(integrate::Method::Bdf, integrate::Method::ExplicitEuler),
                         [](const auto& info) { return info.param == integrate::Method::Bdf ? "Bdf" : "ExplicitEuler"; });

// CVODE cannot go on from a root function that is exactly zero (CV_ILL_INPUT "root found at and
// very near t"), and a gap can be exactly zero: then the model asks for a restart.
TEST(ContactOnsetSpring, ExactlyZeroGapRestarts) {
  StressControlledModel model(twoDiscScene(2.5, 2.5));
  model.setImposedStress(1);
  std::vector<Real> y = model.makeState({{20, 20}, {17, 24}}, {0, 0}, 0);  // r = (-3, 4), |r| = 5
  const Evaluation& e = model.evaluate(y.data());
  ASSERT_EQ(e.pairs[0].gap, 0.0);
  const Index slot = model.springSlots().slotOf().at(0);
  std::vector<int> found(model.numRoots(), 0);
  found[RootIndex::firstSpring + 2 * slot + 1] = -1;
  // n = (-0.6, 0.8): v_t = -3.2 + 2.5 = -0.7, cone rate 2.4: it sticks, and restarts all the same.
  EXPECT_TRUE(model.applySpringRoots(found, y, kRtol));
  EXPECT_EQ(model.springMode(slot), SpringMode::Stick);
}

// Observes every step: the worst excess of |k_t s| over mu F_n among contacts, and whether a contact
// was seen at all.
class CoulombBound : public ProtocolObserver {
 public:
  explicit CoulombBound(const StressControlledModel& m) : model_(m) {}
  void onSample(const Sample& s) override {
    const Evaluation& e = *s.evaluation;
    const auto& slotOf = model_.springSlots().slotOf();
    for (std::size_t k = 0; k < e.pairs.size(); ++k) {
      if (slotOf[k] < 0 || !NormalContact::inContact(e.pairs[k])) continue;
      ++contactSamples;
      const Real spring = kt * std::abs(e.state[model_.layout().spring(slotOf[k])]);
      worstExcess = std::max(worstExcess, spring - mu * model_.terms().find<NormalContactTerm>()->law().normalForce(e.pairs[k]));
      maxNormalForce = std::max(maxNormalForce, model_.terms().find<NormalContactTerm>()->law().normalForce(e.pairs[k]));
    }
  }
  const StressControlledModel& model_;
  Real worstExcess = -1, maxNormalForce = 0;
  long contactSamples = 0;
};

// A whole oblique collision under shear, integrated: the contact forms sliding (at 100 degrees),
// slides along the cone and separates. Before the onset root existed the spring stuck from onset
// on and grew with v_t far outside the cone.
TEST(ContactOnsetSpring, CollisionKeepsCoulombBound) {
  StressControlledModel model(twoDiscScene(1, 1));
  const Real angle = 100 * M_PI / 180;
  const Vec2 n{std::cos(angle), std::sin(angle)}, xi{20, 20};
  const std::vector<Real> y0 = model.makeState({xi, xi + 2.01 * n}, {0, 0}, 0);
  StagePlan plan;
  plan.stresses = {1};
  plan.maxStageStrain = 0.5;
  plan.sampleSteps = 1;
  integrate::IntegratorSettings settings;
  ShearProtocol protocol(model, settings, plan);
  CoulombBound bound(model);
  protocol.addObserver(bound);
  const ProtocolResult r = protocol.run(y0);
  ASSERT_EQ(r.stages.size(), 1u);
  EXPECT_EQ(r.stages[0].end, StageEnd::StrainLimit);
  EXPECT_GT(model.slipSwitches(), 0);
  ASSERT_GT(bound.contactSamples, 10);
  EXPECT_GT(bound.maxNormalForce, 1e-3);
  // Within ten spring tolerances of the cone: k_t rtol scale_spring = 5e-5 at this test's rtol (1e-6)
  // and scale (1 a); sliding springs drift off the cone by their integration error.
  EXPECT_LT(bound.worstExcess, 1e-3 * mu) << "a sticking spring outside the Coulomb cone; largest normal force " << bound.maxNormalForce;
}

// The switch functions are formed in the pass after the solve where the root functions ask, and in
// a loop of their own where the state's evaluation was memoised for a right-hand side: the root
// functions must be the same to the bit, for sticking, sliding, unlisted and free slots alike.
TEST(SwitchFunctions, TheSameFormedInThePassOrAfterARightHandSide) {
  const Scene scene = testing::withAllEffects(testing::bidisperseScene(40, 0.80, 3), mu);
  StressControlledModel model(scene);
  const std::vector<Real> y0 = model.makeState(
      testing::partiallyRelaxed(scene, testing::randomPositions(scene, 3), 0.01), std::vector<Real>(40, 0.0), 0);
  StagePlan plan;
  plan.stresses = {1};
  plan.maxStageStrain = 0.1;
  integrate::IntegratorSettings settings;
  ShearProtocol protocol(model, settings, plan);
  const ProtocolResult r = protocol.run(y0);
  ASSERT_EQ(r.stages.size(), 1u);
  const std::vector<Real> y = protocol.position().state;
  int sliding = 0;
  for (Index slot = 0; slot < model.layout().springCapacity; ++slot)
    sliding += model.springSlots().owner(slot).i >= 0 && model.springMode(slot) == SpringMode::Slide;
  ASSERT_GT(sliding, 0) << "no sliding spring: the comparison would miss the sliding branch";

  std::vector<Real> ydot(y.size()), afterRhs(model.numRoots()), inThePass(model.numRoots());
  model.rhs(0, y.data(), ydot.data());  // memoised without the switch functions
  model.roots(0, y.data(), nullptr, afterRhs.data());
  std::vector<Real> other = y;
  other[model.layout().strain()] += 1e-9;
  model.rhs(0, other.data(), ydot.data());  // y's evaluation is gone: roots evaluate afresh
  model.roots(0, y.data(), nullptr, inThePass.data());
  EXPECT_EQ(afterRhs, inThePass);
}

}  // namespace
}  // namespace shearjam
