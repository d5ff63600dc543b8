#pragma once
// Pair resistance prefactors of model.md §3 (Jeffrey & Onishi, JFM 139, 261 (1984); Jeffrey, Phys.
// Fluids A 4, 16 (1992); the leading singular terms as used by Mari et al., J. Rheol. 58, 1693
// (2014)). Each array is [ii, ij, ji, jj]; "X" entries multiply the 1/xi gap function, "Y" entries
// the log(1/xi) one.
#include <array>

#include "shearjam/core/Types.hpp"

namespace shearjam {

struct ResistanceCoefficients {
  using Quad = std::array<Real, 4>;
  Quad XA, YA, YB, YC, XG, YG, YH, XM, YM;

  // For radii a_i, a_j (lambda = a_j / a_i).
  static ResistanceCoefficients forRadii(Real ai, Real aj);
};

}  // namespace shearjam
