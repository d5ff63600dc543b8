#pragma once
// Shared fixtures for the physics tests: scenes with given effects and random dense configurations.
#include <cmath>
#include <optional>
#include <random>

#include "shearjam/dynamics/StressControlledModel.hpp"
#include "UserDefaults.hpp"

namespace shearjam::testing {

// Bidisperse radii 1 and 1.4 in the equal-area ratio N_small/N_large = 1.96, in a square box of
// area fraction phi.
inline Scene bidisperseScene(int n, Real phi, unsigned seed = 1) {
  Scene scene;
  const int large = static_cast<int>(std::lround(n / 2.96));
  scene.radius.assign(n, 1.0);
  for (int k = 0; k < large; ++k) scene.radius[k] = 1.4;
  std::shuffle(scene.radius.begin(), scene.radius.end(), std::mt19937(seed));
  Real area = 0;
  for (Real a : scene.radius) area += M_PI * a * a;
  scene.lx = scene.ly = std::sqrt(area / phi);
  return scene;
}

// Uniformly random centres (overlaps allowed) and angles.
inline std::vector<Vec2> randomPositions(const Scene& scene, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<Real> ux(0, scene.lx), uy(0, scene.ly);
  std::vector<Vec2> x(scene.radius.size());
  for (auto& p : x) p = {ux(rng), uy(rng)};
  return x;
}

// Lubrication, contacts and springs with friction coefficient mu, every other value a user's default.
inline Scene withAllEffects(Scene s, Real mu = std::numeric_limits<Real>::infinity()) {
  return withUserEffects(std::move(s), {frictionOverride(mu)});
}

}  // namespace shearjam::testing

// --- Appended for the physics, geometry and stress tests (test_physics_*, test_geometry_*,
// test_stress_*): a cheap partial relaxation and a bare pair geometry.
#include <algorithm>
#include <limits>
#include <vector>

namespace shearjam::testing {

// Steepest descent on the harmonic overlap energy at the given strain (O(N^2) per sweep: for the
// small test systems only), until the largest overlap is below maxOverlap or the sweeps run out.
// Leaves a dense configuration with many small overlaps: contacts and near-contact lubrication, but
// no huge forces.
inline std::vector<Vec2> partiallyRelaxed(const Scene& scene, std::vector<Vec2> x, Real maxOverlap,
                                          int maxSweeps = 2000, Real strain = 0) {
  const LeesEdwardsBox box(scene.lx, scene.ly);
  const std::size_t n = x.size();
  std::vector<Vec2> step(n);
  for (int sweep = 0; sweep < maxSweeps; ++sweep) {
    std::fill(step.begin(), step.end(), Vec2{});
    Real worst = 0;
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = i + 1; j < n; ++j) {
        const Vec2 r = box.separation(x[i], x[j], strain).r;
        const Real d = scene.radius[i] + scene.radius[j] - norm(r);
        if (d <= 0) continue;
        worst = std::max(worst, d);
        const Vec2 u = r / std::max(norm(r), Real(1e-12));
        step[i] -= 0.25 * d * u;
        step[j] += 0.25 * d * u;
      }
    if (worst < maxOverlap) break;
    for (std::size_t i = 0; i < n; ++i) x[i] += step[i];
  }
  return x;
}

// Geometry of a pair (i = 0, j = 1, image 0) with separation r_ij = r, built like makePairGeometry.
inline PairGeometry pairWithSeparation(Vec2 r, Real ai, Real aj) {
  PairGeometry g;
  g.i = 0;
  g.j = 1;
  g.r = r;
  g.distance = norm(r);
  g.n = r / g.distance;
  g.t = perp(g.n);
  g.ai = ai;
  g.aj = aj;
  g.gap = g.distance - ai - aj;
  g.reducedGap = g.gap / (0.5 * (ai + aj));
  return g;
}

}  // namespace shearjam::testing

// --- Shared with the benchmarks (bench/): the model of a FIRE-relaxed random packing with every
// effect at its case-file default (lubrication, contacts, mu = infinity springs), evaluated at
// imposed stress 1.
#include <memory>

#include "shearjam/geometry/RandomPacking.hpp"

namespace shearjam::testing {

struct PackedModel {
  std::unique_ptr<StressControlledModel> model;
  std::vector<Real> y;
  std::vector<Vec2> positions;
};

// A relaxed random packing with every effect at the user's defaults; `skin` overrides the pair
// list's (for the benchmarks of what the skin costs).
inline PackedModel packedModel(int n, Real phi, unsigned seed, std::optional<Real> skin = std::nullopt) {
  PackingSettings ps;
  ps.particles = n;
  ps.areaFraction = phi;
  ps.seed = seed;
  const Packing p = makeRandomPacking(ps);
  Scene scene;
  scene.lx = p.lx;
  scene.ly = p.ly;
  scene.radius = p.radius;
  scene = withAllEffects(std::move(scene));
  if (skin) scene.skin = *skin;
  PackedModel m;
  m.model = std::make_unique<StressControlledModel>(scene);
  m.positions = p.position;
  m.y = m.model->makeState(p.position, std::vector<Real>(n, 0.0), 0.0);
  m.model->setImposedStress(1);
  m.model->evaluate(m.y.data());
  return m;
}

}  // namespace shearjam::testing
