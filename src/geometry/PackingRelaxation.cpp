#include "shearjam/geometry/PackingRelaxation.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "shearjam/geometry/NeighbourList.hpp"

namespace shearjam {
namespace {

// A uniform double in [0, 1) from the top 53 bits (the same on every standard library).
Real uniform01(std::mt19937_64& rng) { return static_cast<Real>(rng() >> 11) * 0x1.0p-53; }

// A standard normal number by Box-Muller on our own uniforms, for the same reason.
Real normal(std::mt19937_64& rng) {
  const Real u = 1 - uniform01(rng), v = uniform01(rng);
  return std::sqrt(-2 * std::log(u)) * std::cos(2 * M_PI * v);
}

// The overlap forces and the smallest gap over the listed pairs (the list reaches far beyond 2 m).
struct Forces {
  std::vector<Vec2> force;
  Real minGap = std::numeric_limits<Real>::infinity();
  Real forceSquared = 0;
};

// The harmonic overlap force of the discs inflated by the margin m each (unit stiffness): what FIRE
// relaxes to zero. Not the physical repulsion of physics/Repulsion.hpp.
class InflatedDiscOverlap {
 public:
  InflatedDiscOverlap(const LeesEdwardsBox& box, const std::vector<Real>& radius, Real margin)
      : box_(box), radius_(radius), margin_(margin), list_(box, radius, 0, 0.4 + 2 * margin) {}

  Forces forcesAt(const std::vector<Vec2>& x) {
    if (!built_ || list_.skinUsed(x, 0) > 0.5) {
      list_.build(x, 0);
      built_ = true;
    }
    Forces f;
    f.force.assign(x.size(), Vec2{});
    for (const PairIndex& q : list_.pairs()) {
      const Vec2 r = box_.separation(x[q.i], x[q.j], 0).r;
      const Real dist = norm(r), gap = dist - radius_[q.i] - radius_[q.j];
      f.minGap = std::min(f.minGap, gap);
      const Real overlap = 2 * margin_ - gap;  // of the discs inflated by m each
      if (overlap <= 0) continue;
      const Vec2 push = overlap * (r / dist);  // unit stiffness; pushes j away from i
      f.force[q.j] += push;
      f.force[q.i] -= push;
    }
    for (const Vec2& v : f.force) f.forceSquared += dot(v, v);
    return f;
  }

 private:
  const LeesEdwardsBox& box_;
  const std::vector<Real>& radius_;
  Real margin_;
  NeighbourList list_;
  bool built_ = false;
};

// The energy minimum of the inflated discs: forces below 1e-12 per particle (root mean square).
bool forcesVanish(const Forces& f) { return f.forceSquared < 1e-24 * static_cast<Real>(f.force.size()); }

}  // namespace

RelaxationResult relaxFire(const LeesEdwardsBox& box, const std::vector<Real>& radius, std::vector<Vec2>& x,
                           Real margin, long maxIterations) {
  InflatedDiscOverlap overlap(box, radius, margin);
  // FIRE with unit masses and the published parameters (Bitzek et al. 2006, Table/Sec. 2).
  const Real dtMax = 0.5, fInc = 1.1, fDec = 0.5, alphaStart = 0.1, fAlpha = 0.99;
  const int nMin = 5;
  Real dt = 0.05, alpha = alphaStart;
  int sinceNegative = 0;
  std::vector<Vec2> v(x.size());
  Forces f = overlap.forcesAt(x);
  RelaxationResult out;
  for (; out.iterations < maxIterations && f.minGap < margin && !forcesVanish(f); ++out.iterations) {
    Real power = 0, vv = 0;
    for (std::size_t i = 0; i < v.size(); ++i) {
      power += dot(f.force[i], v[i]);
      vv += dot(v[i], v[i]);
    }
    if (power > 0) {
      const Real scale = alpha * std::sqrt(vv / f.forceSquared);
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
      x[i] += dt * v[i];
    }
    f = overlap.forcesAt(x);
  }
  out.reached = f.minGap >= margin;
  out.minGap = f.minGap;
  return out;
}

RelaxationResult relaxBrownian(const LeesEdwardsBox& box, const std::vector<Real>& radius, std::vector<Vec2>& x,
                               Real margin, long maxIterations, std::mt19937_64& rng) {
  InflatedDiscOverlap overlap(box, radius, margin);
  // dt below 2 / (largest stiffness eigenvalue ~ 2 z with z ~ 6 neighbours) keeps Euler stable; the
  // thermal step sqrt(2 T0 dt) = 0.004 a starts below the margin and shrinks by 0.1 % a step.
  const Real dt = 0.1, T0 = 1e-4, cooling = 0.999;
  Real T = T0;
  Forces f = overlap.forcesAt(x);
  RelaxationResult out;
  for (; out.iterations < maxIterations && f.minGap < margin && !forcesVanish(f); ++out.iterations) {
    const Real kick = std::sqrt(2 * T * dt);
    for (std::size_t i = 0; i < x.size(); ++i) x[i] += dt * f.force[i] + kick * Vec2{normal(rng), normal(rng)};
    T *= cooling;
    f = overlap.forcesAt(x);
  }
  out.reached = f.minGap >= margin;
  out.minGap = f.minGap;
  return out;
}

}  // namespace shearjam
