// The resistance matrix R (model.md §3): symmetric positive definite on dense random configurations,
// assembled from the pair blocks it should contain, exactly the drag diagonal without lubrication;
// and the motion of an isolated pair under equal and opposite forces (squeeze and sliding) against
// the analytic solution of the pair problem.
#include <gtest/gtest.h>

#include <ostream>

// GCC 12 reports a false -Wmaybe-uninitialized inside Eigen's dense self-adjoint eigensolver
// (its tridiagonalisation); silence it for Eigen's own headers only.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include <Eigen/Dense>
#include <Eigen/Eigenvalues>
#pragma GCC diagnostic pop
#include <cmath>

#include "TestScenes.hpp"
#include "shearjam/dynamics/StressControlledModel.hpp"
#include "shearjam/physics/Lubrication.hpp"

namespace shearjam {
namespace {

Scene lubricationOnly(Scene s) {
  s.lubrication = LubricationParameters{};
  return s;
}

struct DenseCase {
  int n;
  Real phi;
  unsigned seed;
  bool relaxed;  // partially relaxed (many small overlaps) or raw random (large overlaps)
};
void PrintTo(const DenseCase& c, std::ostream* os) {
  *os << "N=" << c.n << " phi=" << c.phi << " seed=" << c.seed << (c.relaxed ? " relaxed" : " random");
}

class DenseResistance : public ::testing::TestWithParam<DenseCase> {};

TEST_P(DenseResistance, SymmetricPositiveDefiniteAndAssembledFromPairBlocks) {
  const DenseCase p = GetParam();
  Scene scene = lubricationOnly(testing::bidisperseScene(p.n, p.phi, p.seed));
  std::vector<Vec2> x = testing::randomPositions(scene, 100 + p.seed);
  if (p.relaxed) x = testing::partiallyRelaxed(scene, x, 0.05);
  StressControlledModel model(scene);
  std::vector<Real> y = model.makeState(x, std::vector<Real>(x.size(), 0.0), 0.3);
  const Evaluation& e = model.evaluate(y.data());
  const Eigen::MatrixXd R = Eigen::MatrixXd(model.resistance().matrix());
  ASSERT_EQ(R.rows(), 3 * p.n);

  // Some pairs must interact, and some be at or past contact (xi_+ = 0), or the test is vacuous.
  int interacting = 0, touching = 0;
  for (const PairGeometry& g : e.pairs) {
    interacting += model.terms().lubrication()->interacts(g);
    touching += g.gap < 0;
  }
  EXPECT_GT(interacting, p.n / 2);
  EXPECT_GT(touching, 0);

  // Symmetric: the (a, b) and (b, a) entries come from the same product, so round-off only.
  const Real scale = R.cwiseAbs().maxCoeff();
  EXPECT_LE((R - R.transpose()).cwiseAbs().maxCoeff(), 1e-14 * scale);

  // The drag plus the sum of the pair blocks, scattered by hand: catches wrong slots in the sparse
  // assembly (a transposed off-diagonal block, a pair added twice or to the wrong particle).
  Eigen::MatrixXd expected = Eigen::MatrixXd::Zero(3 * p.n, 3 * p.n);
  for (int i = 0; i < p.n; ++i) {
    const Real a = scene.radius[i];
    expected(3 * i, 3 * i) = expected(3 * i + 1, 3 * i + 1) = a;
    expected(3 * i + 2, 3 * i + 2) = 4.0 / 3.0 * a * a * a;
  }
  for (std::size_t k = 0; k < e.pairs.size(); ++k) {
    const PairGeometry& g = e.pairs[k];
    if (!model.terms().lubrication()->interacts(g)) continue;
    const Lubrication& lub = *model.terms().lubrication();
    const PairMatrix m = lub.resistance(g, model.view().coefficients[k], lub.gapFunctions(g.reducedGap));
    const int idx[2] = {g.i, g.j};
    for (int a = 0; a < 2; ++a)
      for (int b = 0; b < 2; ++b) expected.block<3, 3>(3 * idx[a], 3 * idx[b]) += m.block<3, 3>(3 * a, 3 * b);
  }
  // Same sums in possibly another order: round-off of ~10 additions of entries up to `scale`.
  EXPECT_LE((R - expected).cwiseAbs().maxCoeff(), 1e-13 * scale);

  // Positive definite. Each pair block is positive semi-definite (its null space: the two rigid
  // translations and the rigid rotation of the pair about the contact point; see
  // test_physics_pair_laws), so R >= R_drag and the smallest eigenvalue is at least the smallest drag
  // entry, min(a, 4a^3/3) = 1 for a = 1. Eigenvalue round-off is ~1e-16 of the largest one (~1e3).
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(R);
  ASSERT_EQ(es.info(), Eigen::Success);
  const Real lmin = es.eigenvalues().minCoeff(), lmax = es.eigenvalues().maxCoeff();
  EXPECT_GT(lmin, 0);
  EXPECT_GE(lmin, 1 - 1e-12 * lmax) << "lambda_min " << lmin << " lambda_max " << lmax;
  RecordProperty("lambda_min", std::to_string(lmin));
}

INSTANTIATE_TEST_SUITE_P(Configurations, DenseResistance,
                         ::testing::Values(DenseCase{60, 0.80, 1, false}, DenseCase{60, 0.85, 2, false},
                                           DenseCase{80, 0.80, 3, true}, DenseCase{80, 0.85, 4, true},
                                           DenseCase{100, 0.80, 5, false}, DenseCase{100, 0.85, 6, true},
                                           DenseCase{100, 0.85, 7, false}));

TEST(DragOnly, WithoutLubricationRIsExactlyTheDragDiagonal) {
  Scene scene = testing::withUserEffects(testing::bidisperseScene(60, 0.85, 3),
                                         {"effects.lubrication=off", "effects.friction=off"});
  const std::vector<Vec2> x = testing::randomPositions(scene, 7);
  StressControlledModel model(scene);
  std::vector<Real> y = model.makeState(x, std::vector<Real>(x.size(), 0.0), 0.1);
  model.evaluate(y.data());
  const Eigen::MatrixXd R = Eigen::MatrixXd(model.resistance().matrix());
  ASSERT_EQ(R.rows(), 180);
  for (int r = 0; r < R.rows(); ++r)
    for (int c = 0; c < R.cols(); ++c) {
      const Real a = scene.radius[r / 3];
      const Real expected = r != c ? 0.0 : (r % 3 == 2 ? 4.0 / 3.0 * a * a * a : a);
      ASSERT_EQ(R(r, c), expected) << "R(" << r << "," << c << ")";
    }
}

// Why R stays positive definite at any finite trial state, however deep the overlaps: the gap
// functions are clamped at contact (xi -> max(xi, 0)) and shifted to vanish at the cutoff, so they
// are non-negative, and each pair's lubrication block is then positive semi-definite for every pair
// of radii, with exactly the rigid motions of the pair (common translation along n and t, and the
// rolling-free rotation that leaves the surfaces at rest) as null modes. R = drag (positive) + these
// blocks. A Cholesky failure of R therefore means non-finite entries (coincident centres, whose
// normal is undefined, or a non-finite trial state), which the model reports as recoverable.
TEST(PairLubrication, BlockIsPositiveSemiDefiniteAtEveryGapForEveryPairOfRadii) {
  const LubricationParameters parameters{1e-3, 0.5};
  const Lubrication lubrication(parameters);
  for (const auto& [ai, aj] : std::vector<std::pair<Real, Real>>{{1, 1}, {1, 1.4}, {1.4, 1}, {1.4, 1.4}}) {
    const ResistanceCoefficients c = ResistanceCoefficients::forRadii(ai, aj);
    for (const Real gap : {-1.9, -0.5, -1e-3, 0.0, 1e-6, 1e-3, 0.05, 0.5}) {
      SCOPED_TRACE(::testing::Message() << "ai=" << ai << " aj=" << aj << " gap=" << gap);
      PairGeometry g;
      const Real angle = 0.7;
      g.n = {std::cos(angle), std::sin(angle)};
      g.t = {-g.n.y, g.n.x};
      g.ai = ai;
      g.aj = aj;
      g.distance = ai + aj + gap;
      g.r = {g.n.x * g.distance, g.n.y * g.distance};
      g.gap = gap;
      g.reducedGap = 2 * gap / (ai + aj);
      const Eigen::Matrix<Real, 6, 6> m = lubrication.resistance(g, c, lubrication.gapFunctions(g.reducedGap));
      ASSERT_TRUE(m.allFinite());
      EXPECT_LE((m - m.transpose()).norm(), 1e-12 * m.norm());
      const Eigen::SelfAdjointEigenSolver<Eigen::Matrix<Real, 6, 6>> eig(m);
      const auto& values = eig.eigenvalues();
      EXPECT_GE(values(0), -1e-12 * values(5));
      // Within the cutoff three positive modes (squeeze; two of relative sliding and rotation: the
      // rolling-free rotation of the pair is a null mode with the translations), beyond it none.
      const int positive = static_cast<int>((values.array() > 1e-9 * std::max(values(5), Real(1))).count());
      EXPECT_EQ(positive, g.reducedGap < parameters.cutoff ? 3 : 0);
    }
  }
}

// --- An isolated pair: squeeze and sliding.

// model.md §3 prefactors, transcribed here independently of ResistanceCoefficients.cpp.
struct HandPair {
  Real ai, aj, XA, YA, YB[4], YC[4], XGi;  // XGi = XG_ii + XG_ji
  HandPair(Real ai_, Real aj_) : ai(ai_), aj(aj_) {
    const Real l = aj / ai, L = 1 / l;
    auto g1XA = [](Real q) { return 2 * q * q / std::pow(1 + q, 3); };
    auto g2YA = [](Real q) { return 4.0 / 15 * q * (2 + q + 2 * q * q) / std::pow(1 + q, 3); };
    auto g2YB = [](Real q) { return -1.0 / 5 * q * (4 + q) / std::pow(1 + q, 2); };
    auto g2YC = [](Real q) { return 2.0 / 5 * q / (1 + q); };
    auto g4YC = [](Real q) { return 4.0 / 5 * q * q / std::pow(1 + q, 4); };
    XA = ai * g1XA(l);
    YA = ai * g2YA(l);
    YB[0] = 2.0 / 3 * ai * ai * g2YB(l);
    YB[1] = -YB[0];
    YB[2] = 2.0 / 3 * aj * aj * g2YB(L);
    YB[3] = -YB[2];
    YC[0] = 4.0 / 3 * ai * ai * ai * g2YC(l);
    YC[1] = YC[2] = std::pow(ai + aj, 3) / 6 * g4YC(l);
    YC[3] = 4.0 / 3 * aj * aj * aj * g2YC(L);
    auto g1XG = [](Real q) { return 3 * q * q / std::pow(1 + q, 3); };
    XGi = 2.0 / 3 * ai * ai * g1XG(l) + 2.0 / 3 * aj * aj * g1XG(L);
  }
  // Drag plus the pair blocks for normal n (model.md §3 "In-plane 3x3 blocks"), L1 and Llog given.
  Eigen::Matrix<Real, 6, 6> matrix(Vec2 n, Real L1, Real Llog) const {
    const Eigen::Vector2d nn(n.x, n.y), t(-n.y, n.x);
    const Real XAq[4] = {XA, -XA, -XA, XA}, YAq[4] = {YA, -YA, -YA, YA};
    Eigen::Matrix<Real, 6, 6> m = Eigen::Matrix<Real, 6, 6>::Zero();
    for (int a = 0; a < 2; ++a)
      for (int b = 0; b < 2; ++b) {
        const int ab = 2 * a + b, ba = 2 * b + a;
        m.block<2, 2>(3 * a, 3 * b) = XAq[ab] * L1 * nn * nn.transpose() + YAq[ab] * Llog * t * t.transpose();
        m.block<1, 2>(3 * a + 2, 3 * b) = -YB[ab] * Llog * t.transpose();
        m.block<2, 1>(3 * a, 3 * b + 2) = -YB[ba] * Llog * t;
        m(3 * a + 2, 3 * b + 2) = YC[ab] * Llog;
      }
    const Real a[2] = {ai, aj};
    for (int k = 0; k < 2; ++k) {
      m(3 * k, 3 * k) += a[k];
      m(3 * k + 1, 3 * k + 1) += a[k];
      m(3 * k + 2, 3 * k + 2) += 4.0 / 3 * a[k] * a[k] * a[k];
    }
    return m;
  }
};

struct IsolatedPair {
  Real ai, aj, xi;
};
void PrintTo(const IsolatedPair& p, std::ostream* os) {
  *os << "a=(" << p.ai << "," << p.aj << ") xi=" << p.xi;
}

class PairMotion : public ::testing::TestWithParam<IsolatedPair> {
 protected:
  void SetUp() override {
    const IsolatedPair p = GetParam();
    Scene scene;
    scene.lx = scene.ly = 40;
    scene.radius = {p.ai, p.aj};
    scene.lubrication = LubricationParameters{};
    model = std::make_unique<StressControlledModel>(scene);
    const Real r = p.ai + p.aj + p.xi * 0.5 * (p.ai + p.aj);
    // Along x: n = x_hat, t = y_hat, n.E.n = 0.
    y = model->makeState({{15, 20}, {15 + r, 20}}, {0, 0}, 0);
    const Evaluation& e = model->evaluate(y.data());
    R = Eigen::MatrixXd(model->resistance().matrix());
    ASSERT_EQ(e.pairs.size(), 1u);
    // The gap as placed, up to the round-off of r = x_2 - x_1 at |x| ~ 20 (a few 1e-15). The gap
    // functions below are then evaluated at the model's own reduced gap: near contact dL1/dxi ~
    // 1/delta^2 = 1e6 would turn that round-off into a 1e-12 relative difference.
    const Real xi = e.pairs[0].reducedGap;
    EXPECT_NEAR(xi, p.xi, 1e-13);
    const Real delta = 1e-3, xic = 0.5, xp = std::max(xi, 0.0) + delta;
    L1 = 1 / xp - 1 / (xic + delta);
    Llog = std::log((xic + delta) / xp);
    // No contact forces and zero imposed stress: sigma_I = 0, so gdot = 0 exactly and nothing moves.
    EXPECT_EQ(e.shearRate, 0.0);
    EXPECT_EQ(e.velocity.norm(), 0.0);
  }
  std::unique_ptr<StressControlledModel> model;
  std::vector<Real> y;
  Eigen::MatrixXd R;
  Real L1 = 0, Llog = 0;
};

// Squeeze: F_1 = +f n, F_2 = -f n (pushing together). Along n only the XA terms act and the normal
// components decouple from t and omega (YB couples to t only). With c = XA L1 (XA_ii = XA_jj = -XA_ij,
// as the g1XA identity a_j g1XA(1/l) = a_i g1XA(l) gives):
//   [a_i + c, -c; -c, a_j + c] (u_1, u_2) = (f, -f)
//   => u_1 = f a_j / D, u_2 = -f a_i / D, D = a_i a_j + c (a_i + a_j),
//   u_2 - u_1 = -f (a_i + a_j) / D = -f / (c + a_i a_j / (a_i + a_j)):
// the pair's drag a_i a_j / (a_i + a_j) in series with the lubrication resistance c.
TEST_P(PairMotion, SqueezeApproachSpeed) {
  const IsolatedPair p = GetParam();
  const HandPair h(p.ai, p.aj);
  const Real f = 0.7;
  Eigen::VectorXd F(6);
  F << f, 0, 0, -f, 0, 0;
  const Eigen::VectorXd U = R.ldlt().solve(F);
  const Real c = h.XA * L1;
  const Real expected = -f * (p.ai + p.aj) / (p.ai * p.aj + c * (p.ai + p.aj));
  // A 6x6 solve with condition number <= ~1e3: 1e-12 relative is round-off with a wide margin;
  // a wrong XA or L1 changes the speed by O(1).
  EXPECT_NEAR(U(3) - U(0), expected, 1e-12 * std::abs(expected));
  EXPECT_NEAR(U(0), f * p.aj / (p.ai * p.aj + c * (p.ai + p.aj)), 1e-12 * std::abs(expected));
  // No tangential motion and no spin.
  for (int k : {1, 2, 4, 5}) EXPECT_NEAR(U(k), 0, 1e-13 * std::abs(expected)) << k;
}

// Sliding: F_1 = +f t, F_2 = -f t, no torques. The model's 6x6 R must equal the hand-assembled
// drag + pair blocks, and the solves agree. For a_i = a_j = 1 the 4x4 (v_1, w_1, v_2, w_2) system has
// the symmetric solution v_2 = -v_1, w_1 = w_2 = w with (YA = 1/6, YB_ii = YB_ji = -1/6,
// YC_ii + YC_ij = 1/3, L = Llog):
//   (1 + L/3) v_1 + (L/3) w = f   and   (L/3) v_1 + (4/3 + L/3) w = 0
//   => w = -L v_1 / (4 + L),  v_1 = 3 f (4 + L) / (12 + 7 L),  w = -3 f L / (12 + 7 L);
// the surface slip v_t = -2 v_1 - 2 w = -24 f / (12 + 7 L) falls as the gap closes (rolling).
TEST_P(PairMotion, SlidingWithCoupledRotation) {
  const IsolatedPair p = GetParam();
  const HandPair h(p.ai, p.aj);
  const Eigen::Matrix<Real, 6, 6> Rh = h.matrix({1, 0}, L1, Llog);
  EXPECT_LE((R - Rh).cwiseAbs().maxCoeff(), 1e-13 * Rh.cwiseAbs().maxCoeff()) << "R\n"
                                                                              << R << "\nhand\n"
                                                                              << Rh;
  const Real f = 0.7;
  Eigen::VectorXd F(6);
  F << 0, f, 0, 0, -f, 0;
  const Eigen::VectorXd U = R.ldlt().solve(F), Uh = Rh.ldlt().solve(F);
  EXPECT_LE((U - Uh).norm(), 1e-12 * Uh.norm());
  EXPECT_NEAR(U(0), 0, 1e-13 * Uh.norm());
  EXPECT_NEAR(U(3), 0, 1e-13 * Uh.norm());
  if (p.ai == 1 && p.aj == 1) {
    const Real L = Llog;
    EXPECT_NEAR(U(1), 3 * f * (4 + L) / (12 + 7 * L), 1e-12 * f);
    EXPECT_NEAR(U(4), -U(1), 1e-12 * f);
    EXPECT_NEAR(U(2), -3 * f * L / (12 + 7 * L), 1e-12 * f);
    EXPECT_NEAR(U(5), U(2), 1e-12 * f);
  }
  // A torque-free pair pushed apart tangentially rolls on the other: both spin against the sense of
  // the relative motion's lever arm, i.e. omega < 0 for F_1 = +f y_hat at the left.
  EXPECT_LT(U(2), 0);
  EXPECT_LT(U(5), 0);
}

// The strain forcing in the model's own solve, for an isolated pair in shear (lubrication only,
// imposed stress 1, so gdot = 1 / sigma_P > 0). Along n only XA and XG act: F_i . n = XG_i (n.E.n) L1
// gdot with XG_i = XG_ii + XG_ji (the YG terms cancel along n), F_j = -F_i, so as for the squeeze
//   n.(V_j - V_i) = -F (a_i + a_j) / (a_i a_j + c (a_i + a_j)),  c = XA L1,
// and the total relative normal velocity is the affine gdot r n_x n_y plus that. For a pair with a
// gap lubrication must hinder the affine motion, never reverse or amplify it: on the extension axis
// the pair separates more slowly than affinely, on the compression axis it approaches more slowly.
TEST_P(PairMotion, StrainForcingHindersAffineNormalMotion) {
  const IsolatedPair p = GetParam();
  const HandPair h(p.ai, p.aj);
  for (Real angle : {M_PI / 4, -M_PI / 4, 0.3, 2.0}) {
    Scene scene;
    scene.lx = scene.ly = 40;
    scene.radius = {p.ai, p.aj};
    scene.lubrication = LubricationParameters{};
    StressControlledModel m(scene);
    const Vec2 n{std::cos(angle), std::sin(angle)};
    const Real r = p.ai + p.aj + p.xi * 0.5 * (p.ai + p.aj);
    std::vector<Real> state = m.makeState({{15, 20}, Vec2{15, 20} + r * n}, {0, 0}, 0);
    m.setImposedStress(1);
    const Evaluation& e = m.evaluate(state.data());
    ASSERT_EQ(e.pairs.size(), 1u);
    const Real gdot = e.shearRate;
    ASSERT_GT(gdot, 0);
    const PairGeometry& g = e.pairs[0];
    const Real xp = std::max(g.reducedGap, 0.0) + 1e-3, L1g = 1 / xp - 1 / (0.5 + 1e-3);
    const Real c = h.XA * L1g, F = h.XGi * n.x * n.y * L1g * gdot;
    const Real affine = gdot * g.distance * n.x * n.y;
    const Real expected = affine - F * (p.ai + p.aj) / (p.ai * p.aj + c * (p.ai + p.aj));
    const Real actual = n.x * (e.rates(3) - e.rates(0)) + n.y * (e.rates(4) - e.rates(1));
    // Round-off of the solve and of the affine part (x-rates ~ gdot y ~ 20 gdot).
    EXPECT_NEAR(actual, expected, 1e-12 * 20 * gdot) << "angle " << angle;
    if (g.gap < 0) {
      // Overlapping (xi_+ = 0): XG_i = XA (a_i + a_j) exactly, i.e. the forcing is R_FU applied to the
      // affine relative velocity at the contact distance a_i + a_j, while the true affine velocity is
      // proportional to r < a_i + a_j. The forcing then over-compensates and the relative normal
      // velocity is ~ gdot h n_x n_y (h < 0): reversed, but small. model.md prescribes this (not a
      // code bug); only its smallness is asserted here.
      EXPECT_LT(std::abs(actual), std::abs(affine));
      EXPECT_LT(std::abs(actual), gdot * (std::abs(g.gap) * std::abs(n.x * n.y) + 4 / L1g));
    } else if (affine > 0) {
      EXPECT_GT(actual, 0);
      EXPECT_LT(actual, affine);
    } else {
      EXPECT_LT(actual, 0);
      EXPECT_GT(actual, affine);
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Gaps, PairMotion,
                         ::testing::Values(IsolatedPair{1, 1, 0.001}, IsolatedPair{1, 1, 0.05},
                                           IsolatedPair{1, 1, 0.3}, IsolatedPair{1, 1, -0.01},
                                           IsolatedPair{1, 1.4, 0.001}, IsolatedPair{1, 1.4, 0.05},
                                           IsolatedPair{1.4, 1, 0.05}, IsolatedPair{1.4, 1, 0.3},
                                           IsolatedPair{1.4, 1.4, 0.01}));

}  // namespace
}  // namespace shearjam
