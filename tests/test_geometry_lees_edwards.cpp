// Lees–Edwards images (model.md §1, numerics.md "State"): moving a particle by a whole image changes
// nothing but its affine velocity; the cell list finds exactly the brute-force pairs at any strain
// (negative, and with gamma L_y > L_x) and for unwrapped positions; a common translation of all
// particles changes nothing.
#include <gtest/gtest.h>

#include <map>
#include <ostream>
#include <random>

#include "TestScenes.hpp"
#include "shearjam/dynamics/StressBreakdown.hpp"
#include "shearjam/dynamics/StressControlledModel.hpp"
#include "shearjam/geometry/NeighbourList.hpp"

namespace shearjam {
namespace {

TEST(LeesEdwardsBox, SeparationIsImageInvariant) {
  const LeesEdwardsBox box(17, 11);
  std::mt19937 rng(2);
  std::uniform_real_distribution<Real> u(-30, 30);
  for (Real strain : {0.0, 0.3, -0.45, 1.9, -3.7}) {
    EXPECT_GE(box.shift(strain), 0);
    EXPECT_LT(box.shift(strain), 17);
    for (int trial = 0; trial < 50; ++trial) {
      const Vec2 xi{u(rng), u(rng)}, xj{u(rng), u(rng)};
      const Separation s = box.separation(xi, xj, strain);
      EXPECT_LE(std::abs(s.r.x), 8.5 + 1e-12);
      EXPECT_LE(std::abs(s.r.y), 5.5 + 1e-12);
      for (int m : {-2, 1, 3})
        for (int k : {-1, 2}) {
          // The image of j m boxes up: (x + m gamma L_y + k L_x, y + m L_y).
          const Vec2 image = xj + Vec2{m * strain * 11 + k * 17, m * 11.0};
          const Separation t = box.separation(xi, image, strain);
          // Round-off of coordinates up to ~100: 1e-12 absolute.
          EXPECT_NEAR(t.r.x, s.r.x, 1e-12);
          EXPECT_NEAR(t.r.y, s.r.y, 1e-12);
          EXPECT_EQ(t.image, s.image + m);
        }
      // wrap() gives the primary-cell copy, which is an image: same separations.
      const Vec2 w = box.wrap(xj, strain);
      EXPECT_GE(w.x, 0);
      EXPECT_LT(w.x, 17);
      EXPECT_GE(w.y, 0);
      EXPECT_LT(w.y, 11);
      const Separation sw = box.separation(xi, w, strain);
      EXPECT_NEAR(sw.r.x, s.r.x, 1e-12);
      EXPECT_NEAR(sw.r.y, s.r.y, 1e-12);
    }
  }
}

// The pair kinematics against finite differences of the separation itself: dr_ij/dgamma at fixed
// centres, and dr_ij/dt for centre velocities and a strain rate, for pairs across the sheared
// boundary (m != 0) and inside it. The separation is linear in the centres and the strain within one
// image, so a central difference is exact up to the round-off of the coordinates (~1e-9 here).
TEST(LeesEdwardsBox, SeparationRateIsTheDerivativeOfTheSeparation) {
  const LeesEdwardsBox box(17, 11);
  std::mt19937 rng(4);
  std::uniform_real_distribution<Real> u(-30, 30), v(-2, 2);
  const Real h = 1e-5;
  int across = 0;
  for (int trial = 0; trial < 200; ++trial) {
    const Vec2 xi{u(rng), u(rng)}, xj{u(rng), u(rng)}, ui{v(rng), v(rng)}, uj{v(rng), v(rng)};
    const Real strain = 0.1 * u(rng), gdot = v(rng);
    const Separation s = box.separation(xi, xj, strain);
    const Separation byStrainPlus = box.separation(xi, xj, strain + h), byStrainMinus = box.separation(xi, xj, strain - h);
    const Separation plus = box.separation(xi + h * ui, xj + h * uj, strain + h * gdot);
    const Separation minus = box.separation(xi - h * ui, xj - h * uj, strain - h * gdot);
    // Skip a pair whose minimum image changes inside the difference (a jump, not a rate).
    if (byStrainPlus.image != s.image || byStrainMinus.image != s.image || plus.image != s.image ||
        minus.image != s.image || std::abs(byStrainPlus.r.x - byStrainMinus.r.x) > 8 ||
        std::abs(plus.r.x - minus.r.x) > 8)
      continue;
    across += s.image != 0;
    const Vec2 byStrain = box.separationByStrain(s.image), rate = box.separationRate(ui, uj, s.image, gdot);
    EXPECT_NEAR(byStrain.x, (byStrainPlus.r.x - byStrainMinus.r.x) / (2 * h), 1e-8);
    EXPECT_NEAR(byStrain.y, (byStrainPlus.r.y - byStrainMinus.r.y) / (2 * h), 1e-8);
    EXPECT_NEAR(rate.x, (plus.r.x - minus.r.x) / (2 * h), 1e-8);
    EXPECT_NEAR(rate.y, (plus.r.y - minus.r.y) / (2 * h), 1e-8);
  }
  EXPECT_GT(across, 50) << "too few pairs across the sheared boundary";
}

// --- (b) Cell list against brute force.
struct CellCase {
  int n;
  Real phi, aspect;  // aspect = L_x / L_y
  Real range;        // lubrication cutoff (0: contacts only)
};
void PrintTo(const CellCase& c, std::ostream* os) {
  *os << "N=" << c.n << " phi=" << c.phi << " Lx/Ly=" << c.aspect << " range=" << c.range;
}

class CellList : public ::testing::TestWithParam<CellCase> {};

TEST_P(CellList, MatchesBruteForceAtManyStrains) {
  const CellCase c = GetParam();
  const Scene scene = testing::bidisperseScene(c.n, c.phi, 4);
  const Real area = scene.lx * scene.ly;
  const Real ly = std::sqrt(area / c.aspect), lx = area / ly;
  const LeesEdwardsBox box(lx, ly);
  NeighbourList list(box, scene.radius, c.range, 0.5);
  // Enough cells for the cell search proper (it falls back to brute force below 3 per side).
  ASSERT_GE(static_cast<int>(lx / list.maxListDistance()), 3);
  ASSERT_GE(static_cast<int>(ly / list.maxListDistance()), 3);
  std::mt19937 rng(c.n);
  std::uniform_real_distribution<Real> ux(0, lx), uy(0, ly);
  std::uniform_int_distribution<int> image(-3, 3);
  const Real wx = lx / static_cast<int>(lx / list.maxListDistance());
  // Strains: zero, small, negative, gamma L_y > L_x (several turns), and shifts that put the image
  // row exactly on, or just off, a cell boundary (where a floor() can be off by one).
  const std::vector<Real> strains = {0,
                                     0.1,
                                     0.5,
                                     -0.3,
                                     -2.7,
                                     1.3 * lx / ly,
                                     7.77,
                                     -11.2,
                                     wx / ly,
                                     2 * wx / ly,
                                     (2 * wx - 1e-12) / ly,
                                     -wx / ly,
                                     (lx - 1e-13) / ly,
                                     (lx + 1e-13) / ly,
                                     -(lx - 1e-13) / ly};
  for (Real strain : strains) {
    std::vector<Vec2> x(c.n);
    for (auto& p : x) p = {ux(rng), uy(rng)};
    // Particles on the boundaries, where the wrap and the cell index are most fragile.
    x[0] = {0, 0};
    x[1] = {lx * (1 - 1e-16), ly * (1 - 1e-16)};
    x[2] = {lx * 0.5, 0};
    x[3] = {0, ly * 0.5};
    // The state is unwrapped: move every particle by random whole images.
    for (auto& p : x) {
      const int m = image(rng), k = image(rng);
      p += Vec2{m * strain * ly + k * lx, m * ly};
    }
    list.build(x, strain);
    const std::vector<PairIndex> brute = list.bruteForce(x, strain);
    ASSERT_GT(brute.size(), static_cast<std::size_t>(c.n / 2));
    int across = 0;
    for (const PairIndex& p : brute) across += box.separation(x[p.i], x[p.j], strain).image != 0;
    EXPECT_GT(across, 0) << "no pair across the sheared boundary: the case tests nothing there";
    EXPECT_EQ(list.pairs(), brute) << "strain " << strain << " shift " << box.shift(strain);
  }
}

INSTANTIATE_TEST_SUITE_P(Boxes, CellList,
                         ::testing::Values(CellCase{200, 0.8, 1, 0.5}, CellCase{300, 0.85, 1, 0.5},
                                           CellCase{400, 0.5, 1, 0.5}, CellCase{300, 0.8, 2, 0.5},
                                           CellCase{400, 0.8, 0.5, 0.5}, CellCase{250, 0.8, 1, 0.0},
                                           CellCase{220, 0.3, 1, 0.5}));

// --- (a), (c): whole-image moves and common translations through the model.

struct Snapshot {
  std::vector<PairIndex> pairs;
  Evaluation e;
  StressBreakdown stress;
};

// Evaluate the scene at positions x and strain, with spring values given per pair.
Snapshot evaluateAt(const Scene& scene, const std::vector<Vec2>& x, Real strain, Real imposed,
                    const std::map<PairIndex, Real>& springs) {
  StressControlledModel model(scene);
  std::vector<Real> y = model.makeState(x, std::vector<Real>(x.size(), 0.0), strain);
  const auto& pairs = model.pairList().pairs();
  const auto& slotOf = model.springSlots().slotOf();
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    const auto it = springs.find(pairs[k]);
    if (it != springs.end() && slotOf[k] >= 0) y[model.layout().spring(slotOf[k])] = it->second;
  }
  model.setImposedStress(imposed);
  Snapshot s;
  s.pairs = pairs;
  s.e = model.evaluate(y.data());
  s.stress = computeStress(model.view(), s.e);
  return s;
}

// Positions differ by up to ~3 box lengths (~60): separations carry ~1e-14 of round-off, which the
// lubrication gap functions (dL1/dxi up to 1/delta^2 = 1e6) and the solve (condition number of R
// ~1e3..1e4) amplify to at most ~1e-9 of the largest entry. A wrong image shift is an O(1) change.
constexpr Real kImageTolerance = 1e-9;

void expectSameVector(const Eigen::VectorXd& a, const Eigen::VectorXd& b, const std::string& what) {
  ASSERT_EQ(a.size(), b.size()) << what;
  const Real scale = std::max(b.cwiseAbs().maxCoeff(), 1e-300);
  EXPECT_LE((a - b).cwiseAbs().maxCoeff(), kImageTolerance * scale) << what;
}
void expectSameScalar(Real a, Real b, Real scale, const std::string& what) {
  EXPECT_NEAR(a, b, kImageTolerance * std::max(std::abs(b), scale)) << what;
}
void expectSameStress(const SymTensor2& a, const SymTensor2& b, const std::string& what) {
  const Real scale = std::max({std::abs(b.xx), std::abs(b.xy), std::abs(b.yy)});
  expectSameScalar(a.xx, b.xx, scale, what + ".xx");
  expectSameScalar(a.xy, b.xy, scale, what + ".xy");
  expectSameScalar(a.yy, b.yy, scale, what + ".yy");
}

struct ImageCase {
  Real strain;
  unsigned seed;
};
void PrintTo(const ImageCase& c, std::ostream* os) { *os << "strain=" << c.strain << " seed=" << c.seed; }

class ModelImages : public ::testing::TestWithParam<ImageCase> {
 protected:
  void SetUp() override {
    const ImageCase c = GetParam();
    scene = testing::withAllEffects(testing::bidisperseScene(70, 0.8, c.seed));
    x = testing::partiallyRelaxed(scene, testing::randomPositions(scene, c.seed), 0.03, 300, c.strain);
    // Spring values on every pair that touches (by pair identity, so both models get the same).
    StressControlledModel probe(scene);
    probe.makeState(x, std::vector<Real>(x.size(), 0.0), c.strain);
    std::mt19937 rng(c.seed);
    std::uniform_real_distribution<Real> u(-4e-3, 4e-3);
    for (const PairIndex& p : probe.pairList().pairs()) springs[p] = u(rng);
    reference = evaluateAt(scene, x, c.strain, 1.0, springs);
    int contacts = 0, across = 0;
    for (const PairGeometry& g : reference.e.pairs) {
      contacts += g.gap < 0;
      across += g.gap < 0.5 && g.image != 0;
    }
    ASSERT_GT(contacts, 20);
    ASSERT_GT(across, 0);
  }

  void expectSameState(const Snapshot& s, const std::string& what) {
    EXPECT_EQ(s.pairs, reference.pairs) << what;
    expectSameVector(s.e.directForce, reference.e.directForce, what + " contact force");
    expectSameVector(s.e.strainForcing, reference.e.strainForcing, what + " strain forcing");
    expectSameVector(s.e.velocity, reference.e.velocity, what + " non-affine velocity");
    expectSameScalar(s.e.shearRate, reference.e.shearRate, 1, what + " shear rate");
    expectSameStress(s.stress.total, reference.stress.total, what + " stress");
    expectSameStress(s.stress.contact, reference.stress.contact, what + " contact stress");
  }

  Scene scene;
  std::vector<Vec2> x;
  std::map<PairIndex, Real> springs;
  Snapshot reference;
};

// (a) Particles moved across the sheared boundary by whole images, y -> y + m L_y,
// x -> x + m gamma L_y (+ k L_x): the same forces, non-affine velocities, shear rate and stresses;
// the state rate of x differs by the image velocity m gdot L_y.
TEST_P(ModelImages, WholeImageMovesChangeOnlyTheAffineVelocity) {
  const Real strain = GetParam().strain;
  std::vector<Vec2> moved = x;
  std::vector<int> m(x.size(), 0);
  for (std::size_t i = 0; i < x.size(); i += 4) {
    m[i] = (i % 8 == 0) ? 1 : -1;
    const int k = (i % 12 == 0) ? -1 : 0;
    moved[i] += Vec2{m[i] * strain * scene.ly + k * scene.lx, m[i] * scene.ly};
  }
  const Snapshot s = evaluateAt(scene, moved, strain, 1.0, springs);
  expectSameState(s, "moved across the boundary");
  const Real gdot = reference.e.shearRate;
  // The image velocity m gdot L_y is checked to 1e-9 of itself, so any shear rate far above
  // round-off tests it; a jammed scene's (below 1e-8) would not.
  ASSERT_GT(std::abs(gdot), 1e-5) << "the image velocity needs a nonzero shear rate to be tested";
  for (std::size_t i = 0; i < x.size(); ++i) {
    // Rates ~1 (plus gdot y ~ gdot L_y); the same round-off bound relative to gdot L_y.
    const Real tol = kImageTolerance * std::abs(gdot) * 3 * scene.ly;
    EXPECT_NEAR(s.e.rates(3 * i), reference.e.rates(3 * i) + m[i] * gdot * scene.ly, tol) << i;
    EXPECT_NEAR(s.e.rates(3 * i + 1), reference.e.rates(3 * i + 1), tol) << i;
    EXPECT_NEAR(s.e.rates(3 * i + 2), reference.e.rates(3 * i + 2), tol) << i;
  }
  // The spring rates (relative surface velocities) include the image velocity: unchanged.
  const Index np = 3 * static_cast<Index>(x.size());
  Real springScale = 0;
  for (Index k = np; k < reference.e.rates.size() - 1; ++k)
    springScale = std::max(springScale, std::abs(reference.e.rates(k)));
  for (std::size_t k = 0; k < reference.pairs.size(); ++k) {
    if (reference.e.pairs[k].gap >= 0) continue;
    EXPECT_NEAR(s.e.slidingVelocity.empty() ? 0 : s.e.slidingVelocity[k],
                reference.e.slidingVelocity.empty() ? 0 : reference.e.slidingVelocity[k],
                kImageTolerance * std::max<Real>(springScale, 1))
        << "v_t of pair " << reference.pairs[k].i << "-" << reference.pairs[k].j;
  }
}

// (c) A common translation of every particle by any vector changes nothing but the affine velocity
// gdot c_y of every particle.
TEST_P(ModelImages, CommonTranslationChangesNothing) {
  for (Vec2 c : {Vec2{3.3, -7.1}, Vec2{-0.37, 0.91}, Vec2{41.0, 29.5}}) {
    std::vector<Vec2> shifted = x;
    for (auto& p : shifted) p += c;
    const Snapshot s = evaluateAt(scene, shifted, GetParam().strain, 1.0, springs);
    expectSameState(s, "translated");
    const Real gdot = reference.e.shearRate;
    for (std::size_t i = 0; i < x.size(); ++i)
      EXPECT_NEAR(s.e.rates(3 * i), reference.e.rates(3 * i) + gdot * c.y,
                  kImageTolerance * std::abs(gdot) * (scene.ly + std::abs(c.y)) * 3)
          << i;
  }
}

INSTANTIATE_TEST_SUITE_P(Strains, ModelImages,
                         ::testing::Values(ImageCase{0.37, 1}, ImageCase{1.7, 2}, ImageCase{-0.61, 3},
                                           ImageCase{-2.3, 4}, ImageCase{0.0, 5}));

}  // namespace
}  // namespace shearjam
