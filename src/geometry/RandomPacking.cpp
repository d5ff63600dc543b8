#include "shearjam/geometry/RandomPacking.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include "shearjam/core/Errors.hpp"
#include "shearjam/geometry/NeighbourList.hpp"
#include "shearjam/geometry/PackingRelaxation.hpp"

namespace shearjam {
namespace {

// A uniform double in [0, 1) from the top 53 bits, independent of the standard library's
// distribution implementation, so the same seed gives the same file everywhere.
Real uniform01(std::mt19937_64& rng) { return static_cast<Real>(rng() >> 11) * 0x1.0p-53; }

// Near jamming the discs inflated by g / 2 may jam although the real ones do not: the gap is then
// halved, down to g / 64, before the packing counts as jammed.
constexpr int kGapHalvings = 6;

}  // namespace

Packing placeAtRandom(const PackingSettings& s) {
  if (s.particles < 2) throw InputError("a packing needs at least 2 particles");
  if (!(s.areaFraction > 0 && s.areaFraction < 1)) throw InputError("area fraction must be in (0, 1)");
  std::mt19937_64 rng(s.seed);
  Packing p;
  const int large = static_cast<int>(std::lround(s.particles / (1 + s.sizeRatio * s.sizeRatio)));
  p.radius.assign(s.particles, 1.0);
  std::fill(p.radius.begin(), p.radius.begin() + large, s.sizeRatio);
  for (int i = s.particles - 1; i > 0; --i)  // Fisher–Yates with our own uniform numbers
    std::swap(p.radius[i], p.radius[static_cast<int>(uniform01(rng) * (i + 1))]);
  Real area = 0;
  for (Real a : p.radius) area += M_PI * a * a;
  p.lx = p.ly = std::sqrt(area / s.areaFraction);
  p.position.resize(s.particles);
  for (auto& x : p.position) x = {uniform01(rng) * p.lx, uniform01(rng) * p.ly};
  return p;
}

void relaxPacking(Packing& p, const PackingSettings& s) {
  if (!(s.minGap > 0)) throw InputError("the minimum gap of a packing must be positive");
  const LeesEdwardsBox box(p.lx, p.ly);
  // The noise of the Brownian-like relaxation has its own stream, so that the placement of a seed
  // is the same for both relaxations.
  std::mt19937_64 noise(s.seed ^ 0x9e3779b97f4a7c15ULL);
  const auto relax = [&](Real margin) {
    return s.relaxation == PackingRelaxation::Fire
               ? relaxFire(box, p.radius, p.position, margin, s.maxIterations)
               : relaxBrownian(box, p.radius, p.position, margin, s.maxIterations, noise);
  };
  p.iterations = 0;
  p.contactFree = false;
  p.gapReached = 0;
  Real margin = s.minGap;
  for (int k = 0; k <= kGapHalvings; ++k, margin /= 2) {
    const RelaxationResult r = relax(margin);
    p.iterations += r.iterations;
    if (r.reached) {
      p.contactFree = true;
      p.gapReached = margin;
      break;
    }
  }
  if (!p.contactFree) {
    // Above isotropic jamming: the minimum of the overlap energy of the real discs (FIRE, which is
    // the cheaper of the two relaxations; model.md §8).
    const RelaxationResult r = relaxFire(box, p.radius, p.position, 0, s.maxIterations);
    p.iterations += r.iterations;
  }
  for (auto& x : p.position) x = box.wrap(x, 0);
  p.minGap = smallestGap(p);
  p.contactFree = p.minGap > 0;
  p.maxOverlap = std::max(Real(0), -p.minGap);
}

Real smallestGap(const Packing& p) {
  const LeesEdwardsBox box(p.lx, p.ly);
  NeighbourList list(box, p.radius, 0, 1.0);
  list.build(p.position, 0);
  Real gap = std::numeric_limits<Real>::infinity();
  for (const PairIndex& q : list.pairs())
    gap = std::min(gap, norm(box.separation(p.position[q.i], p.position[q.j], 0).r) - p.radius[q.i] - p.radius[q.j]);
  return gap;
}

std::string packingStateName(const Packing& p) { return p.contactFree ? "contact_free" : "minimum_overlap"; }

std::vector<ParameterDecl> packingParameters() {
  const ParameterDecl relaxation = choiceParameter(
      "system", "relaxation", "fire", {"fire", "brownian"},
      "how the random placement is relaxed: FIRE or Brownian-like steps (model.md §8; fire is cheaper)");
  return {integerParameter("system", "particles", "128", 2, 1e7, "number of discs (N_small/N_large = size_ratio^2)"),
          realParameter("system", "area_fraction", "", "0.77", 0, 0.95, "phi = sum pi a_i^2 / (L_x L_y)", true),
          realParameter("system", "size_ratio", "a", "1.4", 1, 10, "radius of the large discs (small = 1)"),
          integerParameter("system", "seed", "1", 0, 4294967295.0, "seed of the random initial configuration"),
          realParameter("system", "min_gap", "a", "0.01", 0, 0.5,
                        "below jamming every surface gap of the initial configuration is at least this (halved "
                        "up to 6 times near jamming; model.md §8)",
                        true),
          relaxation};
}

}  // namespace shearjam
