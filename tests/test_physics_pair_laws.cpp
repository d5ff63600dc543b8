// Newton's third law and the angular-momentum balance of every pair law (lubrication matrix, strain
// forcing, normal contact, tangential spring), for equal and unequal radii; and the friction-sign
// test of model.md §4 (spinning discs, gears).
//
// What must hold for the torques. A pair law is an internal interaction of the two particles, so
// its forces cancel, F_i + F_j = 0. Its torques do not cancel: they balance the couple of the
// forces. All the laws here put the lever arm at the contact point (the tangential spring by
// model.md §4's choice T_i = a_i k_t s, T_j = a_j k_t s; lubrication because its singular terms are
// those of touching spheres: the O(1) net torque on the pair is not part of them), so
//   T_i + T_j + (a_i + a_j) n x F_j = 0                                          (*)
// exactly (n x F = t . F in 2D). Measured with the centre line r_ij instead, the balance is off by
// h (t . F_j), h the surface gap: T_i + T_j + r_ij x F_j = h t . F_j. (*) is equivalent to the rigid
// rotation of the pair about the contact point, (U_i, w_i, U_j, w_j) = (0, 1, (a_i + a_j) t, 1),
// being in the null space of the symmetric pair matrix.
#include <gtest/gtest.h>

#include <ostream>
#include <random>

#include "TestScenes.hpp"
#include "shearjam/dynamics/StressControlledModel.hpp"

namespace shearjam {
namespace {

struct Radii {
  Real ai, aj;
};
void PrintTo(const Radii& a, std::ostream* os) { *os << "a=(" << a.ai << "," << a.aj << ")"; }
const Radii kRadii[] = {{1, 1}, {1, 1.4}, {1.4, 1}, {1.4, 1.4}};
const Real kReducedGaps[] = {-0.05, 0.0, 0.004, 0.1, 0.45};

Vec2 forceOn(const PairVector& v, int a) { return {v(3 * a), v(3 * a + 1)}; }
Real cross(Vec2 a, Vec2 b) { return a.x * b.y - a.y * b.x; }

// The balances, with a tolerance relative to the size of the terms (they are sums of a few products,
// so 1e-13 relative is round-off; a sign slip in any coefficient breaks them at O(1)).
void expectBalanced(const PairGeometry& g, const PairVector& f, const std::string& what) {
  const Vec2 Fi = forceOn(f, 0), Fj = forceOn(f, 1);
  const Real scale = f.cwiseAbs().maxCoeff() * std::max<Real>(1, g.ai + g.aj) + 1e-300;
  EXPECT_NEAR(Fi.x + Fj.x, 0, 1e-13 * scale) << what << " force x";
  EXPECT_NEAR(Fi.y + Fj.y, 0, 1e-13 * scale) << what << " force y";
  const Real contactArm = f(2) + f(5) + (g.ai + g.aj) * cross(g.n, Fj);
  EXPECT_NEAR(contactArm, 0, 1e-13 * scale) << what << " torque about the contact point";
  const Real centreLine = f(2) + f(5) + cross(g.r, Fj);
  EXPECT_NEAR(centreLine, g.gap * dot(g.t, Fj), 1e-13 * scale) << what << " torque with lever arm r_ij";
}

TEST(PairLaws, LubricationMatrixObeysThirdLawAndTorqueBalance) {
  const Lubrication lub(LubricationParameters{});
  std::mt19937 rng(11);
  std::uniform_real_distribution<Real> u(-1, 1), angle(0, 2 * M_PI);
  for (const Radii& a : kRadii)
    for (Real xi : kReducedGaps) {
      const Real th = angle(rng);
      const Vec2 n{std::cos(th), std::sin(th)};
      const PairGeometry g =
          testing::pairWithSeparation((a.ai + a.aj + xi * 0.5 * (a.ai + a.aj)) * n, a.ai, a.aj);
      const ResistanceCoefficients c = ResistanceCoefficients::forRadii(a.ai, a.aj);
      const PairMatrix M = lub.resistance(g, c, lub.gapFunctions(g.reducedGap));
      const std::string what =
          "a=(" + std::to_string(a.ai) + "," + std::to_string(a.aj) + ") xi=" + std::to_string(xi);
      EXPECT_LE((M - M.transpose()).cwiseAbs().maxCoeff(), 1e-14 * M.cwiseAbs().maxCoeff()) << what;
      for (int trial = 0; trial < 5; ++trial) {
        PairVector v;
        for (int k = 0; k < 6; ++k) v(k) = u(rng);
        expectBalanced(g, M * v, what + " R v");
      }
      // The rigid motions of the pair (two translations, rotation about the contact point) exert
      // nothing: the null space that (*) and the force balance imply for a symmetric matrix.
      PairVector rigid;
      rigid << 1, 0, 0, 1, 0, 0;
      EXPECT_LE((M * rigid).norm(), 1e-13 * M.norm()) << what << " x translation";
      rigid << 0, 1, 0, 0, 1, 0;
      EXPECT_LE((M * rigid).norm(), 1e-13 * M.norm()) << what << " y translation";
      rigid << 0, 0, 1, (a.ai + a.aj) * g.t.x, (a.ai + a.aj) * g.t.y, 1;
      EXPECT_LE((M * rigid).norm(), 1e-13 * M.norm() * (a.ai + a.aj)) << what << " rotation about contact";
    }
}

TEST(PairLaws, StrainForcingObeysThirdLawAndTorqueBalance) {
  const Lubrication lub(LubricationParameters{});
  for (const Radii& a : kRadii)
    for (Real xi : kReducedGaps)
      for (Real th : {0.3, 1.2, 2.0, 2.9, 4.4, 5.7}) {
        const Vec2 n{std::cos(th), std::sin(th)};
        const PairGeometry g =
            testing::pairWithSeparation((a.ai + a.aj + xi * 0.5 * (a.ai + a.aj)) * n, a.ai, a.aj);
        const PairVector f =
            lub.strainForcing(g, ResistanceCoefficients::forRadii(a.ai, a.aj), lub.gapFunctions(g.reducedGap));
        ASSERT_GT(f.norm(), 0);
        expectBalanced(g, f,
                       "R_FE:E a=(" + std::to_string(a.ai) + "," + std::to_string(a.aj) +
                           ") xi=" + std::to_string(xi) + " theta=" + std::to_string(th));
      }
}

TEST(PairLaws, NormalContactForcesAreOppositeAndRepulsive) {
  for (const Radii& a : kRadii)
    for (Real th : {0.0, 0.7, 2.2, 3.9, 5.1}) {
      const NormalContact contact(NormalContactParameters{100});  // k_n = 100: the expectations use it
      const Real d = 0.013;
      const Vec2 n{std::cos(th), std::sin(th)};
      const PairGeometry g = testing::pairWithSeparation((a.ai + a.aj - d) * n, a.ai, a.aj);
      const Vec2 Fi = contact.forceOnI(g);
      // Repulsive: on i along -n (away from j), magnitude k_n d.
      EXPECT_NEAR(Fi.x, -100 * d * n.x, 1e-12);
      EXPECT_NEAR(Fi.y, -100 * d * n.y, 1e-12);
      EXPECT_NEAR(contact.normalForce(g), 100 * d, 1e-12);
      // Out of contact: nothing.
      const PairGeometry apart = testing::pairWithSeparation((a.ai + a.aj + 1e-9) * n, a.ai, a.aj);
      EXPECT_EQ(contact.forceOnI(apart).x, 0.0);
      EXPECT_EQ(contact.forceOnI(apart).y, 0.0);
    }
}

// Through the model: the assembled contact vector puts -F on j and no torque, also for a pair that
// touches only across the sheared boundary (image != 0).
TEST(PairLaws, ModelContactForceVectorIsAntisymmetric) {
  for (const Radii& a : kRadii)
    for (bool acrossBoundary : {false, true}) {
      Scene scene;
      scene.lx = scene.ly = 20;
      scene.radius = {a.ai, a.aj};
      scene.contact = NormalContactParameters{100};  // k_n = 100: the expectations use it
      StressControlledModel model(scene);
      const Real strain = 0.37, d = 0.02;
      const Vec2 n{std::cos(1.1), std::sin(1.1)};
      Vec2 xi{6, acrossBoundary ? 0.3 : 8.0};
      Vec2 xj = xi + (a.ai + a.aj - d) * n;
      if (acrossBoundary) xj += Vec2{-strain * scene.ly, -scene.ly};  // j one box down: its image touches i
      std::vector<Real> y = model.makeState({xi, xj}, {0, 0}, strain);
      const Evaluation& e = model.evaluate(y.data());
      ASSERT_EQ(e.pairs.size(), 1u);
      EXPECT_EQ(e.pairs[0].image != 0, acrossBoundary);
      const Eigen::VectorXd& F = e.directForce;
      EXPECT_NEAR(F(0), -100 * d * n.x, 1e-10);
      EXPECT_NEAR(F(1), -100 * d * n.y, 1e-10);
      EXPECT_EQ(F(3), -F(0));
      EXPECT_EQ(F(4), -F(1));
      EXPECT_EQ(F(2), 0.0);
      EXPECT_EQ(F(5), 0.0);
    }
}

TEST(PairLaws, TangentialSpringForcesOppositeTorquesSameSign) {
  // Without and with the engagement ramp (F_t = k_t s min(1, d / d_e), d_e = 0.05, here d = 0.01:
  // the factor e = 0.2 scales forces and torques alike).
  for (Real de : {0.0, 0.05}) {
    // k_t = 50: the expectations use it; d_e is varied on purpose.
    const TangentialSpring spring(
        TangentialSpringParameters{50, std::numeric_limits<Real>::infinity(), 1e-3, de});
    const Real e = de > 0 ? 0.01 / de : 1;
    for (const Radii& a : kRadii)
      for (Real s : {-0.03, 0.017})
        for (Real th : {0.4, 2.5, 4.0}) {
          const Vec2 n{std::cos(th), std::sin(th)};
          const PairGeometry g = testing::pairWithSeparation((a.ai + a.aj - 0.01) * n, a.ai, a.aj);
          const PairVector f = spring.force(g, s);
          const Real kts = 50 * s * e;
          // model.md §4: on i +k_t s t, on j -k_t s t; torques a_i k_t s and a_j k_t s.
          EXPECT_NEAR(f(0), kts * g.t.x, 1e-13);
          EXPECT_NEAR(f(1), kts * g.t.y, 1e-13);
          EXPECT_NEAR(f(3), -kts * g.t.x, 1e-13);
          EXPECT_NEAR(f(4), -kts * g.t.y, 1e-13);
          EXPECT_NEAR(f(2), a.ai * kts, 1e-13);
          EXPECT_NEAR(f(5), a.aj * kts, 1e-13);
          expectBalanced(g, f, "spring d_e=" + std::to_string(de));
        }
  }
}

// --- Friction signs (model.md §4).
class FrictionSigns : public ::testing::TestWithParam<Radii> {
 protected:
  // Signs only: any k_t; no engagement ramp, so that the force is k_t s exactly.
  TangentialSpring spring{TangentialSpringParameters{50, std::numeric_limits<Real>::infinity(), 1e-3, 0}};
};

// Two touching discs spinning in the same sense slide against each other at the contact:
// v_t = -(a_i + a_j) omega. A sticking spring that grew from that motion (s = v_t dt) exerts torques
// that oppose both spins.
TEST_P(FrictionSigns, SameSenseSpinSlidesAndIsBraked) {
  const Radii a = GetParam();
  for (Real th : {0.0, 1.0, 2.6, 4.2})
    for (Real omega : {0.8, -1.3}) {
      const Vec2 n{std::cos(th), std::sin(th)};
      const PairGeometry g = testing::pairWithSeparation((a.ai + a.aj - 0.005) * n, a.ai, a.aj);
      PairVector rates;
      rates << 0, 0, omega, 0, 0, omega;
      const Real vt = spring.slidingVelocity(g).apply(rates, 0);
      EXPECT_NEAR(vt, -(a.ai + a.aj) * omega, 1e-14);
      const Real s = vt * 1e-3;  // the spring after sticking for a short time
      const PairVector f = spring.force(g, s);
      EXPECT_LT(f(2) * omega, 0) << "torque on i must oppose its spin";
      EXPECT_LT(f(5) * omega, 0) << "torque on j must oppose its spin";
      // Power of the spring forces on the motion is negative (dissipation into the spring).
      EXPECT_LT(f.dot(rates), 0);
    }
}

// Rolling like gears: a_i w_i = -a_j w_j gives no slip, the spring does not grow, nothing acts.
TEST_P(FrictionSigns, GearRollingFeelsNothing) {
  const Radii a = GetParam();
  for (Real th : {0.3, 2.0, 5.0}) {
    const Vec2 n{std::cos(th), std::sin(th)};
    const PairGeometry g = testing::pairWithSeparation((a.ai + a.aj - 0.005) * n, a.ai, a.aj);
    PairVector rates;
    rates << 0, 0, 0.9, 0, 0, -0.9 * a.ai / a.aj;
    const Real vt = spring.slidingVelocity(g).apply(rates, 0);
    EXPECT_NEAR(vt, 0, 1e-15);
    // Translation of j relative to i along t, and the matching rolling, also give no slip: j rolls
    // along i's surface as on a rack when a_i w_i + a_j w_j = t.(U_j - U_i).
    PairVector rolling;
    rolling << 0, 0, 0.2, 0.5 * g.t.x, 0.5 * g.t.y, (0.5 - 0.2 * a.ai) / a.aj;
    EXPECT_NEAR(spring.slidingVelocity(g).apply(rolling, 0), 0, 1e-15);
  }
}

// The sign conventions of v_t, of the force and of the image velocity fit together: for any rates
// (including the shear rate for a pair across the sheared boundary, where j's image moves with
// U_j - m gdot L_y x_hat), the power of the spring forces is -k_t s v_t: the work done on the
// particles is taken from the spring energy k_t s^2 / 2, whose rate is k_t s v_t when sticking.
TEST_P(FrictionSigns, SpringPowerIsMinusSpringEnergyRate) {
  const Radii a = GetParam();
  std::mt19937 rng(5);
  std::uniform_real_distribution<Real> u(-1, 1);
  const Real ly = 20;
  const LeesEdwardsBox box(20, ly);
  for (int image : {0, 1, -1}) {
    PairGeometry g = testing::pairWithSeparation((a.ai + a.aj - 0.01) * Vec2{0.6, 0.8}, a.ai, a.aj);
    g.image = image;
    g.byStrain = box.separationByStrain(image);
    for (int trial = 0; trial < 4; ++trial) {
      PairVector rates;
      for (int k = 0; k < 6; ++k) rates(k) = u(rng);
      const Real gdot = u(rng), s = 0.02 * u(rng);
      const Real vt = spring.slidingVelocity(g).apply(rates, gdot);
      const PairVector f = spring.force(g, s);
      PairVector imageRates = rates;
      imageRates(3) -= image * gdot * ly;  // velocity of the image of j that touches i
      EXPECT_NEAR(f.dot(imageRates), -50 * s * vt, 1e-13) << "image " << image;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Radii, FrictionSigns,
                         ::testing::Values(Radii{1, 1}, Radii{1, 1.4}, Radii{1.4, 1}, Radii{1.4, 1.4}));

}  // namespace
}  // namespace shearjam
