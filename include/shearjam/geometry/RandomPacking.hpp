#pragma once
// Initial configurations (model.md §8): bidisperse discs placed uniformly at random (seeded), then
// overlaps relaxed by overdamped soft repulsion without shear, here minimised with FIRE (Bitzek et
// al., PRL 97, 170201 (2006)) on the harmonic overlap energy sum_pairs d^2 / 2.
#include "shearjam/core/ParameterDecl.hpp"
#include <vector>

#include "shearjam/core/Vec2.hpp"

namespace shearjam {

struct PackingSettings {
  int particles = 500;
  Real areaFraction = 0.8;
  Real sizeRatio = 1.4;       // a_large / a_small; N_small / N_large = sizeRatio^2 (equal areas)
  unsigned long seed = 1;
  Real targetOverlap = 1e-3;  // stop when the largest overlap is below this (in a)
  long maxIterations = 200000;
};

struct Packing {
  Real lx = 0, ly = 0;
  std::vector<Real> radius;
  std::vector<Vec2> position;
  Real maxOverlap = 0;
  long iterations = 0;
};

// Radii of the bidisperse mixture in a reproducible shuffled order, and the square box side.
Packing placeAtRandom(const PackingSettings& settings);
// Relax the overlaps of a packing in place.
void relaxOverlaps(Packing& packing, const PackingSettings& settings);
inline Packing makeRandomPacking(const PackingSettings& s) {
  Packing p = placeAtRandom(s);
  relaxOverlaps(p, s);
  return p;
}

// The case-file keys this component owns (see docs/case-file.md).
std::vector<ParameterDecl> packingParameters();

}  // namespace shearjam
