#pragma once
// Initial configurations (model.md §8). Bidisperse discs are placed uniformly at random (seeded),
// then relaxed by a short-range soft repulsion without shear or hydrodynamics, as the paper relaxes
// random placements into states without contacts (Seto et al. 2019, Sec. 3, "we used Brownian
// simulations to relax randomly placed particle configurations"):
//  - below isotropic jamming, until every surface gap is at least a minimum gap g (a contact-free
//    state: Z = 0 at t = 0);
//  - where that cannot be reached (above jamming), the relaxed minimum-overlap state: the minimum
//    of the harmonic overlap energy sum_pairs d^2 / 2, where the forces vanish.
#include "shearjam/core/ParameterDecl.hpp"
#include <string>
#include <vector>

#include "shearjam/core/Vec2.hpp"

namespace shearjam {

// How the repulsion is relaxed (docs/model.md §8 compares their cost): FIRE (Bitzek et al., PRL
// 97, 170201 (2006)) or overdamped Brownian-like steps whose noise is switched off gradually.
enum class PackingRelaxation { Fire, Brownian };

struct PackingSettings {
  int particles = 500;
  Real areaFraction = 0.8;
  Real sizeRatio = 1.4;    // a_large / a_small; N_small / N_large = sizeRatio^2 (equal areas)
  unsigned long seed = 1;
  Real minGap = 0.01;      // g: every surface gap at least this (in a) below jamming
  PackingRelaxation relaxation = PackingRelaxation::Fire;
  long maxIterations = 200000;  // per relaxation attempt
};

struct Packing {
  Real lx = 0, ly = 0;
  std::vector<Real> radius;
  std::vector<Vec2> position;
  bool contactFree = false;  // every gap positive (below jamming); otherwise the minimum-overlap state
  Real gapReached = 0;       // the gap every pair was relaxed to: g, or g / 2^k near jamming; 0 above
  Real minGap = 0;           // the smallest surface gap (negative: the largest overlap)
  Real maxOverlap = 0;       // max(0, -minGap)
  long iterations = 0;       // relaxation steps in all (one force evaluation each)
};

// Radii of the bidisperse mixture in a reproducible shuffled order, and the square box side.
Packing placeAtRandom(const PackingSettings& settings);
// Relax a packing in place as described above.
void relaxPacking(Packing& packing, const PackingSettings& settings);
inline Packing makeRandomPacking(const PackingSettings& s) {
  Packing p = placeAtRandom(s);
  relaxPacking(p, s);
  return p;
}

// The smallest surface gap of a configuration over every pair (minimum image; negative: overlap).
Real smallestGap(const Packing& packing);

// "contact_free" or "minimum_overlap", as run.json records it.
std::string packingStateName(const Packing& packing);

// The case-file keys this component owns (see docs/case-file.md).
std::vector<ParameterDecl> packingParameters();

}  // namespace shearjam
