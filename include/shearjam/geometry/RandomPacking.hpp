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
#include <string_view>
#include <vector>

#include "shearjam/core/Vec2.hpp"

namespace shearjam {

// How the repulsion is relaxed (docs/model.md §8 compares their cost): FIRE (Bitzek et al., PRL
// 97, 170201 (2006)) or overdamped Brownian-like steps whose noise is switched off gradually.
enum class PackingRelaxation { Fire, Brownian };

// The case-file keys this component owns (see docs/case-file.md); the defaults below come from them.
std::vector<ParameterDecl> packingParameters();

// The relaxation named by a case file's [system] relaxation.
inline PackingRelaxation relaxationNamed(const std::string& name) {
  return name == "brownian" ? PackingRelaxation::Brownian : PackingRelaxation::Fire;
}

inline double packingDefault(std::string_view key) { return declaredDefault(packingParameters(), "system", key); }

struct PackingSettings {
  int particles = static_cast<int>(packingDefault("particles"));
  Real areaFraction = packingDefault("area_fraction");
  Real sizeRatio = packingDefault("size_ratio");  // a_large / a_small; N_small / N_large = sizeRatio^2 (equal areas)
  unsigned long seed = static_cast<unsigned long>(packingDefault("seed"));
  Real minGap = packingDefault("min_gap");  // g: every surface gap at least this (in a) below jamming
  PackingRelaxation relaxation = relaxationNamed(declaredDefaultText(packingParameters(), "system", "relaxation"));
  long maxIterations = 200000;  // per relaxation attempt (not a case-file key)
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


}  // namespace shearjam
