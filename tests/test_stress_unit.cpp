// The stress unit (model.md §2, §5), checked against a calculation that shares none of the code's
// formulas: one lubricated pair of equal spheres on the extensional axis of simple shear, worked out
// in dimensional form (solvent viscosity eta0, radius a, 6 pi kept) from Jeffrey & Onishi's
// resistance functions (JFM 139, 261 (1984); Jeffrey, Phys. Fluids A 4, 16 (1992)) in their standard
// normalisations: force F = 6 pi eta0 a X^A U, force from the strain rate 4 pi eta0 a^2 X^G E,
// stresslet 4 pi eta0 a^2 X^G U (velocity part, by reciprocity) and (20/3) pi eta0 a^3 X^M E.
#include <gtest/gtest.h>

#include <cmath>

#include "shearjam/dynamics/StressControlledModel.hpp"

namespace shearjam {
namespace {

// Leading singular terms for equal spheres (lambda = 1): X^A_11 = -X^A_12 = (1/4)/xi,
// X^G_11 = X^G_21 = -X^G_12 = (3/8)/xi, X^M_11 = X^M_12 = (3/20)/xi; the model regularises 1/xi to
// L1 = 1/(xi + delta) - 1/(xi_c + delta) (model.md §3).
constexpr Real kXA = 0.25, kXG = 3.0 / 8.0, kXM = 3.0 / 20.0;

// Relative viscosity of the suspension of one free pair, in a monolayer of volume A a (the box area
// times the depth a that makes (1/A) sum S a stress, model.md §2), from the dimensional problem.
Real dimensionalRelativeViscosity(Real eta0, Real a, Real gdot, Real boxSide, Real L1) {
  // n at 45 degrees: n.E.n = gdot / 2 and E.n = (n.E.n) n, so only the squeezing (X) modes are
  // excited; no torque, no tangential motion. By symmetry V_j = -V_i = -v n (non-affine).
  const Real nEn = gdot / 2;
  // Force balance on sphere i along n: the one-body drag 6 pi eta0 a v plus the squeeze resistance
  // 6 pi eta0 a X^A_11 (v - (-v)) balance the strain forcing 4 pi eta0 a^2 (X^G_11 + X^G_21) n.E.n.
  const Real strainForce = 4 * M_PI * eta0 * a * a * (2 * kXG * L1) * nEn;
  const Real v = strainForce / (6 * M_PI * eta0 * a * (1 + 2 * kXA * L1));
  // Stresslet of each sphere: -4 pi eta0 a^2 X^G (v_i - v_j) n n + (20/3) pi eta0 a^3 (3/2) n.E.n
  // (X^M_11 + X^M_12) n n; (n n)_xy = 1/2 and both spheres carry the same.
  const Real perSphere = -4 * M_PI * eta0 * a * a * kXG * L1 * (2 * v) +
                         (20.0 / 3.0) * M_PI * eta0 * a * a * a * 1.5 * nEn * (2 * kXM * L1);
  const Real stressletXY = 2 * perSphere * 0.5;  // N m
  const Real volume = boxSide * boxSide * a;     // m^3
  const Real particleStress = stressletXY / volume;  // Pa
  return 1 + particleStress / (eta0 * gdot);
}

TEST(StressUnit, LubricatedPairViscosityFromDimensionalJeffreyFunctions) {
  const Real gap = 0.02, delta = 1e-3, cutoff = 0.5, side = 8;  // in a
  Scene scene;
  scene.lx = scene.ly = side;
  scene.radius = {1, 1};
  scene.lubrication = LubricationParameters{delta, cutoff};
  StressControlledModel model(scene);
  const Vec2 n{std::sqrt(0.5), std::sqrt(0.5)};
  const Vec2 xi{4, 4};
  std::vector<Real> y = model.makeState({xi, xi + (2 + gap) * n}, {0, 0}, 0);
  model.setImposedStress(1);
  const Evaluation& e = model.evaluate(y.data());
  ASSERT_GT(e.shearRate, 0);
  const Real modelViscosity = 1 / e.shearRate;  // sigma_xy / gdot in eta0

  // SI numbers, arbitrary: water-like solvent, micron spheres, a rate of 40 / s.
  const Real eta0 = 1.3e-3, a = 1.5e-6, gdot = 40;
  const Real L1 = 1 / (gap + delta) - 1 / (cutoff + delta);
  const Real expected = dimensionalRelativeViscosity(eta0, a, gdot, side * a, L1);
  // The pair adds ~0.14 to the solvent's 1; leaving the 6 pi out would add 6 pi times less.
  ASSERT_GT(expected - 1, 0.1);
  EXPECT_NEAR(modelViscosity, expected, 1e-12 * expected);
  // The same number through the stress breakdown of the model: sigma_P is the viscosity.
  EXPECT_NEAR(e.unitRateStressXY, expected, 1e-12 * expected);
}

}  // namespace
}  // namespace shearjam
