#pragma once
// Verlet pair list with a skin, built through a cell list that is correct across the sheared
// (Lees–Edwards) boundary. A pair (i, j), i < j, is listed while its surface gap is below
// rangeFactor * abar + skin, so every pair that can interact before the next rebuild is in it.
#include "shearjam/core/ParameterDecl.hpp"
#include <vector>

#include "shearjam/geometry/LeesEdwardsBox.hpp"

namespace shearjam {

struct PairIndex {
  int i = 0, j = 0;
  friend bool operator==(const PairIndex&, const PairIndex&) = default;
  friend auto operator<=>(const PairIndex&, const PairIndex&) = default;
};

class NeighbourList {
 public:
  // rangeFactor: interaction range in units of the mean radius (the lubrication cutoff xi_c; 0 for
  // contacts only). skin: extra list distance, in units of a.
  NeighbourList(const LeesEdwardsBox& box, std::vector<Real> radii, Real rangeFactor, Real skin);

  void build(const std::vector<Vec2>& positions, Real strain);

  // Fraction of the skin that relative motion since the last build may have used up: a listed pair's
  // separation vector changed by at most this times the skin. Rebuild well before it reaches 1.
  Real skinUsed(const std::vector<Vec2>& positions, Real strain) const;

  const std::vector<PairIndex>& pairs() const { return pairs_; }
  Real skin() const { return skin_; }
  // Largest listed centre distance (over all radius pairs).
  Real maxListDistance() const { return maxListDistance_; }
  long builds() const { return builds_; }

  // Every pair within range by checking all N^2/2 pairs; the test oracle for the cell list.
  std::vector<PairIndex> bruteForce(const std::vector<Vec2>& positions, Real strain) const;

 private:
  bool listed(Vec2 xi, Vec2 xj, int i, int j, Real strain) const;
  std::vector<PairIndex> cellSearch(const std::vector<Vec2>& positions, Real strain) const;

  LeesEdwardsBox box_;
  std::vector<Real> radii_;
  Real rangeFactor_, skin_, maxListDistance_;
  std::vector<PairIndex> pairs_;
  std::vector<Vec2> referencePositions_;
  Real referenceStrain_ = 0;
  long builds_ = 0;
};

// The case-file keys this component owns (see docs/case-file.md).
std::vector<ParameterDecl> pairListParameters();

}  // namespace shearjam
