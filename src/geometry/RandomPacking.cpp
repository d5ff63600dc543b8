#include "shearjam/geometry/RandomPacking.hpp"

#include <algorithm>
#include <cmath>
#include <random>

#include "shearjam/core/Errors.hpp"
#include "shearjam/geometry/NeighbourList.hpp"

namespace shearjam {
namespace {

// A uniform double in [0, 1) from the top 53 bits, independent of the standard library's
// distribution implementation, so the same seed gives the same file everywhere.
Real uniform01(std::mt19937_64& rng) { return static_cast<Real>(rng() >> 11) * 0x1.0p-53; }

struct OverlapForces {
  std::vector<Vec2> force;
  Real maxOverlap = 0;
};

OverlapForces overlapForces(const Packing& p, const LeesEdwardsBox& box, const NeighbourList& list) {
  OverlapForces out;
  out.force.assign(p.position.size(), Vec2{});
  for (const PairIndex& q : list.pairs()) {
    const Vec2 r = box.separation(p.position[q.i], p.position[q.j], 0).r;
    const Real dist = norm(r), overlap = p.radius[q.i] + p.radius[q.j] - dist;
    if (overlap <= 0) continue;
    out.maxOverlap = std::max(out.maxOverlap, overlap);
    const Vec2 f = overlap * (r / dist);  // unit stiffness; pushes j away from i
    out.force[q.j] += f;
    out.force[q.i] -= f;
  }
  return out;
}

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

void relaxOverlaps(Packing& p, const PackingSettings& s) {
  const LeesEdwardsBox box(p.lx, p.ly);
  NeighbourList list(box, p.radius, 0, 0.4);
  list.build(p.position, 0);
  // FIRE with unit masses and the published parameters.
  const Real dtMax = 0.5, fInc = 1.1, fDec = 0.5, alphaStart = 0.1, fAlpha = 0.99;
  const int nMin = 5;
  Real dt = 0.05, alpha = alphaStart;
  int sinceNegative = 0;
  std::vector<Vec2> v(p.position.size());
  OverlapForces f = overlapForces(p, box, list);
  long it = 0;
  for (; it < s.maxIterations && f.maxOverlap > s.targetOverlap; ++it) {
    Real power = 0, vv = 0, ff = 0;
    for (std::size_t i = 0; i < v.size(); ++i) {
      power += dot(f.force[i], v[i]);
      vv += dot(v[i], v[i]);
      ff += dot(f.force[i], f.force[i]);
    }
    // A packing above jamming keeps finite overlaps: stop when the forces have vanished.
    if (ff < 1e-24 * static_cast<Real>(v.size())) break;
    if (power > 0) {
      const Real scale = alpha * std::sqrt(vv / ff);
      for (std::size_t i = 0; i < v.size(); ++i) v[i] = (1 - alpha) * v[i] + scale * f.force[i];
      if (++sinceNegative > nMin) {
        dt = std::min(dt * fInc, dtMax);
        alpha *= fAlpha;
      }
    } else {
      sinceNegative = 0;
      dt *= fDec;
      alpha = alphaStart;
      std::fill(v.begin(), v.end(), Vec2{});
    }
    for (std::size_t i = 0; i < v.size(); ++i) {
      v[i] += dt * f.force[i];
      p.position[i] += dt * v[i];
    }
    if (list.skinUsed(p.position, 0) > 0.5) list.build(p.position, 0);
    f = overlapForces(p, box, list);
  }
  for (auto& x : p.position) x = box.wrap(x, 0);
  p.maxOverlap = f.maxOverlap;
  p.iterations = it;
}

std::vector<ParameterDecl> packingParameters() {
  return {integerParameter("system", "particles", "500", 2, 1e7, "number of discs (N_small/N_large = size_ratio^2)"),
          realParameter("system", "area_fraction", "", "0.77", 0, 0.95, "phi = sum pi a_i^2 / (L_x L_y)", true),
          realParameter("system", "size_ratio", "a", "1.4", 1, 10, "radius of the large discs (small = 1)"),
          integerParameter("system", "seed", "1", 0, 4294967295.0, "seed of the random initial configuration")};
}

}  // namespace shearjam
