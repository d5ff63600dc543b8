// Stress and stress control (model.md §5): the recomputed sigma_xy equals the imposed stress after
// the stress-control solve; without interacting pairs gdot is the imposed stress; with lubrication
// only the viscosity is at least the solvent's; the stresslet/forcing symmetry identity of model.md §3;
// and the sign conventions of the contact stress.
#include <gtest/gtest.h>

#include <ostream>
#include <random>

#include "TestScenes.hpp"
#include "shearjam/dynamics/StressBreakdown.hpp"
#include "shearjam/dynamics/StressControlledModel.hpp"

namespace shearjam {
namespace {

struct DenseCase {
  int n;
  Real phi;
  unsigned seed;
  bool relaxed;
};
void PrintTo(const DenseCase& c, std::ostream* os) {
  *os << "N=" << c.n << " phi=" << c.phi << " seed=" << c.seed << (c.relaxed ? " relaxed" : " random");
}

// A dense configuration with every effect on and spring values on the listed pairs.
struct Dense {
  std::unique_ptr<StressControlledModel> model;
  std::vector<Real> y;
};

Dense makeDense(const DenseCase& c, bool contacts, bool friction) {
  Scene scene = testing::withAllEffects(testing::bidisperseScene(c.n, c.phi, c.seed));
  if (!friction) scene.friction.reset();
  if (!contacts) {
    scene.friction.reset();
    scene.contact.reset();
  }
  std::vector<Vec2> x = testing::randomPositions(scene, 40 + c.seed);
  if (c.relaxed) x = testing::partiallyRelaxed(scene, x, 0.03, 500, 0.2);
  Dense d;
  d.model = std::make_unique<StressControlledModel>(scene);
  d.y = d.model->makeState(x, std::vector<Real>(x.size(), 0.0), 0.2);
  if (friction) {
    std::mt19937 rng(c.seed);
    std::uniform_real_distribution<Real> u(-5e-3, 5e-3);
    for (Index s : d.model->springSlots().slotOf())
      if (s >= 0) d.y[d.model->layout().spring(s)] = u(rng);
  }
  return d;
}

class DenseStress : public ::testing::TestWithParam<DenseCase> {};

TEST_P(DenseStress, RecomputedShearStressEqualsImposed) {
  Dense d = makeDense(GetParam(), true, true);
  for (Real imposed : {1.0, -1.0, 0.25, 0.0}) {
    d.model->setImposedStress(imposed);
    const Evaluation& e = d.model->evaluate(d.y.data());
    const StressBreakdown s = computeStress(d.model->view(), e);
    // sigma_xy = sigma_I + gdot sigma_P is a cancellation between terms of size |sigma_I|: round-off
    // is relative to the largest of them, and to the dot-product form the model used for gdot (the
    // explicit stresslets in computeStress must agree with it; with YM instead of YH in the
    // rotational stresslet they differ by ~1e-3).
    const Real scale = std::max(
        {std::abs(imposed), std::abs(s.rateIndependent.xy), std::abs(e.shearRate * s.unitRate.xy), Real(1)});
    EXPECT_NEAR(s.total.xy, imposed, 1e-12 * scale)
        << "sigma_I " << s.rateIndependent.xy << " gdot " << e.shearRate << " sigma_P " << s.unitRate.xy;
    EXPECT_NEAR(s.rateIndependent.xy, e.rateIndependentStressXY, 1e-12 * scale);
    EXPECT_NEAR(s.unitRate.xy, e.unitRateStressXY, 1e-12 * std::abs(e.unitRateStressXY));
    EXPECT_NEAR(s.contact.xy, e.directStressXY, 1e-12 * scale);
    // sigma_P >= 1: the solvent's viscosity plus the dissipation of the unit-rate flow.
    EXPECT_GE(s.unitRate.xy, 1.0);
    // The per-particle stresses add up to the bulk stress minus the solvent.
    SymTensor2 sum;
    for (const SymTensor2& S : s.perParticle) sum += S;
    const SymTensor2 particles = s.total - s.solvent;
    EXPECT_NEAR(sum.xy, particles.xy, 1e-12 * scale);
    EXPECT_NEAR(sum.xx, particles.xx, 1e-12 * std::max(scale, std::abs(particles.xx)));
    EXPECT_NEAR(sum.yy, particles.yy, 1e-12 * std::max(scale, std::abs(particles.yy)));
  }
}

// Lubrication only: sigma_I = 0, gdot = sigma_t / sigma_P, viscosity sigma_xy / gdot = sigma_P >= 1.
TEST_P(DenseStress, LubricationOnlyViscosityAtLeastSolvent) {
  Dense d = makeDense(GetParam(), false, false);
  d.model->setImposedStress(1.0);
  const Evaluation& e = d.model->evaluate(d.y.data());
  const StressBreakdown s = computeStress(d.model->view(), e);
  EXPECT_EQ(e.rateIndependentStressXY, 0.0);
  ASSERT_GT(e.shearRate, 0);
  const Real viscosity = s.total.xy / e.shearRate;
  EXPECT_GE(viscosity, 1.0);
  EXPECT_NEAR(viscosity, s.unitRate.xy, 1e-12 * viscosity);
  EXPECT_NEAR(s.total.xy, 1.0, 1e-12 * viscosity);
  // The particles make it more viscous than the solvent by a margin in a dense suspension.
  EXPECT_GT(viscosity, 1.5);
  // The unit-rate non-affine flow dissipates: V_h . (R_FE:E) = V_h . R V_h >= 0.
  EXPECT_GE(e.velocityUnitRate.dot(e.strainForcing), 0);
}

// model.md §3: E_hat : S_velocity(V) = -V . (R_FE : E_hat), pair by pair and summed over the
// particles, for random V (velocities and spins), with the rotational stresslet on YH.
TEST_P(DenseStress, StressletIsMinusTransposeOfStrainForcing) {
  Dense d = makeDense(GetParam(), false, false);
  const Evaluation& e = d.model->evaluate(d.y.data());
  const Lubrication& lub = *d.model->terms().lubrication();
  std::mt19937 rng(GetParam().seed);
  std::uniform_real_distribution<Real> u(-1, 1);
  for (int trial = 0; trial < 3; ++trial) {
    Eigen::VectorXd V(e.velocity.size());
    for (Index k = 0; k < V.size(); ++k) V(k) = u(rng);
    Real lhs = 0, magnitude = 0;
    int pairs = 0;
    for (std::size_t k = 0; k < e.pairs.size(); ++k) {
      const PairGeometry& g = e.pairs[k];
      if (!lub.interacts(g)) continue;
      ++pairs;
      const ResistanceCoefficients& c = d.model->view().coefficients[k];
      PairVector v;
      v << V.segment<3>(3 * g.i), V.segment<3>(3 * g.j);
      const GapFunctions gf = lub.gapFunctions(g.reducedGap);
      const PairStresslets S = lub.velocityStresslet(g, c, gf, v);
      const PairVector f = lub.strainForcing(g, c, gf);
      // E_hat : S = S_xy for E_hat = (x y^T + y x^T) / 2.
      const Real pairLhs = S.onI.xy + S.onJ.xy, pairRhs = -v.dot(f);
      const Real pairScale = v.cwiseAbs().maxCoeff() * f.cwiseAbs().sum() + 1e-300;
      // A handful of products per side: round-off ~1e-15 of the terms' size.
      EXPECT_NEAR(pairLhs, pairRhs, 1e-13 * pairScale)
          << "pair " << g.i << "-" << g.j << " xi " << g.reducedGap;
      lhs += pairLhs;
      magnitude += pairScale;
    }
    ASSERT_GT(pairs, GetParam().n / 2);
    EXPECT_NEAR(lhs, -V.dot(e.strainForcing), 1e-13 * magnitude);
  }
}

INSTANTIATE_TEST_SUITE_P(Configurations, DenseStress,
                         ::testing::Values(DenseCase{80, 0.80, 1, true}, DenseCase{80, 0.85, 2, true},
                                           DenseCase{100, 0.80, 3, false}, DenseCase{60, 0.85, 4, false}));

// No pair within the lubrication cutoff and no contact: gdot is the imposed stress exactly (solvent
// viscosity 1). Some pairs are listed (within cutoff + skin) but do not interact.
TEST(DiluteStress, ShearRateIsImposedStressExactly) {
  Scene scene;
  scene.lx = scene.ly = 30;
  scene.radius = {1, 1.4, 1, 1.4, 1};
  scene = testing::withAllEffects(scene);
  StressControlledModel model(scene);
  // Gaps (in abar): 0.7, 0.6, 0.55 (listed: below xi_c + skin / abar), the rest far apart.
  const std::vector<Vec2> x = {
      {5, 5}, {5 + 2.4 + 0.7 * 1.2, 5}, {20, 20}, {20, 20 + 2.4 + 0.6 * 1.2}, {5, 25}};
  std::vector<Real> y = model.makeState(x, std::vector<Real>(5, 0.0), 0.45);
  y[model.layout().spring(0)] = 0.0;
  ASSERT_GE(model.pairList().pairs().size(), 2u);
  for (Real imposed : {1.0, -1.0, 0.3}) {
    model.setImposedStress(imposed);
    const Evaluation& e = model.evaluate(y.data());
    for (const PairGeometry& g : e.pairs) EXPECT_GE(g.reducedGap, 0.5);
    EXPECT_EQ(e.shearRate, imposed);
    EXPECT_EQ(e.unitRateStressXY, 1.0);
    const StressBreakdown s = computeStress(model.view(), e);
    EXPECT_EQ(s.total.xy, imposed);
    EXPECT_EQ(s.total.xx, 0.0);
    EXPECT_EQ(s.total.yy, 0.0);
    EXPECT_EQ(e.velocity.norm(), 0.0);  // no non-affine motion at all
  }
}

// --- Sign conventions of the contact stress (model.md §5): W = sym(r_ij, F_i), F_i the force on i.

struct SignCase {
  Real ai, aj, angle;
};
void PrintTo(const SignCase& c, std::ostream* os) {
  *os << "a=(" << c.ai << "," << c.aj << ") angle=" << c.angle;
}

// Two particles overlapping by d along direction angle, contacts only (and friction with spring value
// s when asked), zero imposed stress.
struct TwoDiscs {
  std::unique_ptr<StressControlledModel> model;
  Evaluation e;
  StressBreakdown stress;
};

TwoDiscs twoDiscs(const SignCase& c, Real d, Real s = 0, bool friction = false) {
  Scene scene;
  scene.lx = scene.ly = 20;
  scene.radius = {c.ai, c.aj};
  // k_n = 100 and k_t = 50 without ramp: the expected stresses below are written with them.
  scene.contact = NormalContactParameters{100};
  if (friction) scene.friction = TangentialSpringParameters{50, std::numeric_limits<Real>::infinity(), 1e-3, 0};
  TwoDiscs t;
  t.model = std::make_unique<StressControlledModel>(scene);
  const Vec2 n{std::cos(c.angle), std::sin(c.angle)};
  const Real r = c.ai + c.aj - d;
  std::vector<Real> y = t.model->makeState({{10, 10}, Vec2{10, 10} + r * n}, {0, 0}, 0);
  if (friction) y[t.model->layout().spring(t.model->springSlots().slotOf()[0])] = s;
  t.model->setImposedStress(0);
  t.e = t.model->evaluate(y.data());
  t.stress = computeStress(t.model->view(), t.e);
  return t;
}

class ContactStressSigns : public ::testing::TestWithParam<SignCase> {};

TEST_P(ContactStressSigns, CompressedContactStress) {
  const SignCase c = GetParam();
  const Real d = 0.02, kn = 100, r = c.ai + c.aj - d, area = 400;
  const TwoDiscs t = twoDiscs(c, d);
  const StressBreakdown& s = t.stress;
  const Vec2 n{std::cos(c.angle), std::sin(c.angle)};
  // W = sym(r n, -k_n d n) = -k_n d r n n (in F0 a): a repulsive contact is compressive. In sigma0
  // = F0 / (6 pi a^2) the stress of one contact in the area A is 6 pi W / A (model.md §2, §5).
  const Real w = 6 * M_PI * kn * d * r / area;
  EXPECT_NEAR(s.contact.xx, -w * n.x * n.x, 1e-12 * w);
  EXPECT_NEAR(s.contact.yy, -w * n.y * n.y, 1e-12 * w);
  EXPECT_NEAR(s.contact.xy, -w * n.x * n.y, 1e-12 * w);
  EXPECT_LT(s.contact.trace(), 0);
  EXPECT_GT(-0.5 * s.contact.trace(), 0) << "contact pressure must be positive";
  if (std::abs(n.x) > 1e-3) {
    EXPECT_LT(s.contact.xx, 0);
  }
  if (std::abs(n.y) > 1e-3) {
    EXPECT_LT(s.contact.yy, 0);
  }
  // Along the compression axis of positive shear, (1, -1)/sqrt2 (or its opposite), sigma_xy > 0;
  // along the extension axis (1, 1)/sqrt2 it is negative.
  if (n.x * n.y < -0.1) {
    EXPECT_GT(s.contact.xy, 0);
  }
  if (n.x * n.y > 0.1) {
    EXPECT_LT(s.contact.xy, 0);
  }
  EXPECT_NEAR(t.e.directStressXY, s.contact.xy, 1e-12 * w);
  // Split between the particles as a_i / (a_i + a_j) and a_j / (a_i + a_j) (no lubrication here).
  EXPECT_NEAR(s.perParticle[0].xy, c.ai / (c.ai + c.aj) * s.contact.xy, 1e-12 * w);
  EXPECT_NEAR(s.perParticle[1].xy, c.aj / (c.ai + c.aj) * s.contact.xy, 1e-12 * w);
  // Non-contacting: nothing.
  const StressBreakdown apart = twoDiscs(c, -0.01).stress;
  EXPECT_EQ(apart.contact.xx, 0.0);
  EXPECT_EQ(apart.contact.xy, 0.0);
}

// A frictional contact loaded by positive shear bears positive shear stress. For n = y_hat (j above
// i), positive shear moves j along +x relative to i: v_t = t.(U_j - U_i) < 0 (t = -x_hat), so a
// sticking spring has s < 0 and pulls i along +x: W_xy = r k_t |s| / 2 > 0.
TEST(FrictionalContactStress, ShearLoadedSpringBearsPositiveShearStress) {
  for (const SignCase& c :
       {SignCase{1, 1, M_PI / 2}, SignCase{1, 1.4, M_PI / 2}, SignCase{1.4, 1, M_PI / 2}}) {
    const Real s = -0.004, d = 0.01;
    const TwoDiscs with = twoDiscs(c, d, s, true), without = twoDiscs(c, d, 0, true);
    PairVector rates;
    rates << 0, 0, 0, 0.3, 0, 0;  // j moving along +x relative to i
    EXPECT_LT(with.model->terms().springs()->law().slidingVelocity(with.e.pairs[0]).apply(rates, 0), 0)
        << "the spring grows negative";
    const Real r = c.ai + c.aj - d;
    // 6 pi k_t |s| r / 2 over the area, ~5e-3: round-off 1e-15.
    EXPECT_NEAR(with.stress.contact.xy - without.stress.contact.xy, 6 * M_PI * r * 50 * std::abs(s) / 2 / 400, 1e-14);
    EXPECT_GT(with.stress.contact.xy, 0);
  }
}

INSTANTIATE_TEST_SUITE_P(Directions, ContactStressSigns,
                         ::testing::Values(SignCase{1, 1, 0}, SignCase{1, 1.4, M_PI / 2},
                                           SignCase{1, 1, -M_PI / 4}, SignCase{1.4, 1, 3 * M_PI / 4},
                                           SignCase{1, 1.4, M_PI / 4}, SignCase{1, 1, M_PI / 2},
                                           SignCase{1.4, 1.4, 1.0}));

}  // namespace
}  // namespace shearjam
