#pragma once
// Shared fixtures for the physics tests: scenes with given effects and random dense configurations.
#include <cmath>
#include <random>

#include "shearjam/dynamics/StressControlledModel.hpp"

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

inline Scene withAllEffects(Scene s, Real mu = std::numeric_limits<Real>::infinity()) {
  s.lubrication = LubricationParameters{};
  s.contact = NormalContactParameters{100};
  s.friction = TangentialSpringParameters{50, mu, 1e-3};
  return s;
}

}  // namespace shearjam::testing
