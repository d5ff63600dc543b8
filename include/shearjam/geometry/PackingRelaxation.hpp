#pragma once
// The relaxations behind RandomPacking: a harmonic repulsion between discs whose surfaces are
// closer than 2 m (m, the margin, is half the repulsion range), relaxed until every gap is at
// least m or until the forces vanish (the energy minimum: the inflated discs are jammed).
#include <random>
#include <vector>

#include "shearjam/core/Vec2.hpp"
#include "shearjam/geometry/LeesEdwardsBox.hpp"

namespace shearjam {

struct RelaxationResult {
  bool reached = false;  // every gap >= margin
  long iterations = 0;
  Real minGap = 0;       // smallest surface gap at the end
};

// FIRE on E = sum over pairs of max(0, a_i + a_j + 2 m - r)^2 / 2.
RelaxationResult relaxFire(const LeesEdwardsBox& box, const std::vector<Real>& radius, std::vector<Vec2>& position,
                           Real margin, long maxIterations);

// Overdamped steps x += dt F + sqrt(2 T dt) xi on the same energy, with the temperature T lowered
// geometrically from T0 (a Brownian-like relaxation; the noise lets the discs rearrange while the
// repulsion is resolved). `rng` gives the noise, so the result follows from the seed.
RelaxationResult relaxBrownian(const LeesEdwardsBox& box, const std::vector<Real>& radius, std::vector<Vec2>& position,
                               Real margin, long maxIterations, std::mt19937_64& rng);

}  // namespace shearjam
