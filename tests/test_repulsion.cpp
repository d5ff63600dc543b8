// The short-range repulsion (physics/Repulsion.hpp, model.md §4): its law and derivative, Newton's
// third law, its stress, the switch, and the pair list covering its range. Its part of the Newton
// matrix through the whole model is checked by test_physics_jacobians (ModelJacobians, *Repulsion).
#include <gtest/gtest.h>

#include <cmath>

#include "TestScenes.hpp"
#include "shearjam/dynamics/StressBreakdown.hpp"
#include "shearjam/dynamics/StressScale.hpp"
#include "shearjam/physics/Repulsion.hpp"

namespace shearjam {
namespace {

const RepulsionParameters kLaw{2.0, 0.05};  // F_R = 2, lambda = 0.05: test inputs, any positive pair

// Gaps apart (none at the kink h = 0), an overlap, and radii 1/1 and 1/1.4.
struct GapCase {
  Real gap, ai, aj, angle;
};
const GapCase kGaps[] = {{0.003, 1, 1, 0.3}, {0.04, 1, 1.4, 2.0}, {0.2, 1.4, 1.4, 4.1}, {-0.01, 1, 1.4, 5.5}};

PairGeometry pairAtGap(const GapCase& c) {
  return testing::pairWithSeparation((c.ai + c.aj + c.gap) * Vec2{std::cos(c.angle), std::sin(c.angle)}, c.ai, c.aj);
}

TEST(RepulsionLaw, MagnitudeIsExponentialInTheGapAndFlatInContact) {
  const Repulsion law(kLaw);
  for (const GapCase& c : kGaps) {
    const PairGeometry g = pairAtGap(c);
    const Real expected = c.gap > 0 ? 2.0 * std::exp(-c.gap / 0.05) : 2.0;
    EXPECT_NEAR(law.magnitude(g), expected, 1e-14 * expected) << c.gap;
    // Repulsive: on i along -n, away from j.
    EXPECT_NEAR(law.forceOnI(g).x, -expected * g.n.x, 1e-14 * expected);
    EXPECT_NEAR(law.forceOnI(g).y, -expected * g.n.y, 1e-14 * expected);
  }
  // Beyond its range nothing.
  const PairGeometry far = testing::pairWithSeparation({2 + law.range() + 1e-9, 0}, 1, 1);
  EXPECT_FALSE(law.acts(far));
  EXPECT_EQ(law.magnitude(far), 0.0);
  EXPECT_EQ(law.forceJacobian(far).norm(), 0.0);
}

// Newton's third law: the pair seen from j (r_ji = -r_ij) gives j the opposite of i's force.
TEST(RepulsionLaw, PairExchangeGivesTheOppositeForce) {
  const Repulsion law(kLaw);
  for (const GapCase& c : kGaps) {
    const PairGeometry ij = pairAtGap(c);
    const PairGeometry ji = testing::pairWithSeparation(-1.0 * ij.r, c.aj, c.ai);
    EXPECT_NEAR(law.forceOnI(ji).x, -law.forceOnI(ij).x, 1e-15);
    EXPECT_NEAR(law.forceOnI(ji).y, -law.forceOnI(ij).y, 1e-15);
    // The stresslet sym(r, F) is the same from either side.
    EXPECT_NEAR(law.stresslet(ji).xy, law.stresslet(ij).xy, 1e-15);
  }
}

// d(F on i)/d(r_ij) against central differences of the force in r_ij.
TEST(RepulsionLaw, ForceJacobianMatchesFiniteDifferences) {
  const Repulsion law(kLaw);
  for (const GapCase& c : kGaps) {
    const PairGeometry g = pairAtGap(c);
    Eigen::Matrix2d fd;
    const Real step = 1e-7;
    for (int q = 0; q < 2; ++q) {
      Vec2 plus = g.r, minus = g.r;
      (q == 0 ? plus.x : plus.y) += step;
      (q == 0 ? minus.x : minus.y) -= step;
      const Vec2 Fp = law.forceOnI(testing::pairWithSeparation(plus, c.ai, c.aj));
      const Vec2 Fm = law.forceOnI(testing::pairWithSeparation(minus, c.ai, c.aj));
      fd(0, q) = (Fp.x - Fm.x) / (2 * step);
      fd(1, q) = (Fp.y - Fm.y) / (2 * step);
    }
    const Eigen::Matrix2d J = law.forceJacobian(g);
    EXPECT_LT((J - fd).norm(), 1e-6 * fd.norm()) << "gap " << c.gap << "\nJ\n" << J << "\nfd\n" << fd;
  }
}

// Two discs apart, only the drag and the repulsion: the model puts -F n on i and +F n on j, no
// torque; without lubrication sigma_P = 1 and gdot = sigma - (6 pi / A) W_xy, and the stress
// breakdown's repulsion part is that stresslet and the whole rate-independent stress.
TEST(RepulsionInTheModel, ForcesAndStressOfOnePair) {
  Scene scene;
  scene.lx = scene.ly = 20;
  scene.radius = {1, 1.4};
  scene = testing::withUserEffects(scene, {"effects.lubrication=off", "effects.contact=off", "effects.friction=off",
                                           "effects.repulsion=on", "repulsion.force=2", "repulsion.length=0.05"});
  ASSERT_TRUE(scene.optionalEffect("repulsion"));
  StressControlledModel model(scene);
  const Real h = 0.03, angle = 0.9;
  const Vec2 n{std::cos(angle), std::sin(angle)};
  const std::vector<Real> y = model.makeState({{8, 8}, Vec2{8, 8} + (2.4 + h) * n}, {0, 0}, 0);
  const Real sigma = 0.7;
  model.setImposedStress(sigma);
  const Evaluation& e = model.evaluate(y.data());
  ASSERT_EQ(e.pairs.size(), 1u);
  const Real F = 2 * std::exp(-h / 0.05);
  EXPECT_NEAR(e.directForce(0), -F * n.x, 1e-12);
  EXPECT_NEAR(e.directForce(1), -F * n.y, 1e-12);
  EXPECT_EQ(e.directForce(3), -e.directForce(0));
  EXPECT_EQ(e.directForce(4), -e.directForce(1));
  EXPECT_EQ(e.directForce(2), 0.0);
  EXPECT_EQ(e.directForce(5), 0.0);
  const Vec2 r = (2.4 + h) * n;
  const Real Wxy = -0.5 * F * (r.x * n.y + r.y * n.x);  // sym(r, F_i)_xy with F_i = -F n
  const Real toStress = stressletToStress(model.box().area());
  EXPECT_NEAR(e.shearRate, sigma - toStress * Wxy, 1e-12);
  const StressBreakdown s = computeStress(model.view(), e);
  EXPECT_NEAR(s.nonContact.xy, toStress * Wxy, 1e-14);
  EXPECT_NEAR(s.nonContact.xx, -toStress * F * r.x * n.x, 1e-14);
  EXPECT_NEAR(s.nonContact.yy, -toStress * F * r.y * n.y, 1e-14);
  EXPECT_EQ(s.contact.xy, 0.0);
  EXPECT_NEAR(s.rateIndependent.xy, s.nonContact.xy, 1e-15);
  // The stress balance holds with the repulsion in it.
  EXPECT_NEAR(s.total.xy, sigma, 1e-12);
  // Repulsion pushes the pair apart: a positive pressure.
  EXPECT_GT(s.pressure(), 0);
}

// The pair list covers the repulsion's range even where it is longer than the lubrication cutoff.
TEST(RepulsionInTheModel, PairListCoversItsRange) {
  Scene scene;
  scene.lx = scene.ly = 30;
  scene.radius = {1, 1};
  scene = testing::withUserEffects(scene, {"effects.lubrication=off", "effects.friction=off", "effects.repulsion=on",
                                           "repulsion.length=0.05"});
  scene.skin = 0.05;
  StressControlledModel model(scene);
  const Real h = 0.95 * model.terms().find<RepulsionTerm>()->law().range();
  const std::vector<Real> y = model.makeState({{10, 10}, {12 + h, 10}}, {0, 0}, 0);
  const Evaluation& e = model.evaluate(y.data());
  ASSERT_EQ(e.pairs.size(), 1u);
  EXPECT_GT(e.directForce(3), 0.0);  // j pushed along +x
}

// Off (the default), the scene has no repulsion, the model none, its section is refused, and a
// pair at a small gap feels nothing: gdot is the imposed stress exactly.
TEST(RepulsionSwitch, OffMeansNothingIsComputed) {
  const app::RunSetup user = testing::userDefaults();
  EXPECT_EQ(user.scene.optionalEffect("repulsion"), nullptr);
  EXPECT_THROW(testing::userDefaults({"repulsion.force=2"}), InputError);
  const app::RunSetup on = testing::userDefaults({"effects.repulsion=on", "repulsion.force=3", "repulsion.length=0.1"});
  const ActiveTerms terms(on.scene);
  const RepulsionTerm* term = terms.find<RepulsionTerm>();
  ASSERT_NE(term, nullptr);
  EXPECT_EQ(term->law().parameters().force, 3.0);
  EXPECT_EQ(term->law().parameters().length, 0.1);

  Scene scene;
  scene.lx = scene.ly = 20;
  scene.radius = {1, 1};
  scene = testing::withUserEffects(scene, {"effects.lubrication=off", "effects.friction=off"});
  StressControlledModel model(scene);
  EXPECT_EQ(model.terms().find<RepulsionTerm>(), nullptr);
  const std::vector<Real> y = model.makeState({{8, 8}, {10.01, 8}}, {0, 0}, 0);
  model.setImposedStress(0.4);
  const Evaluation& e = model.evaluate(y.data());
  EXPECT_EQ(e.directForce.norm(), 0.0);
  EXPECT_EQ(e.shearRate, 0.4);
  EXPECT_EQ(computeStress(model.view(), e).nonContact.xy, 0.0);
}

}  // namespace
}  // namespace shearjam
