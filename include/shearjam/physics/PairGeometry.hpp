#pragma once
// Geometry of one listed pair at the current configuration (model.md §1): separation from i to j by
// the Lees–Edwards minimum image, normal n, tangent t = z x n, surface gap and reduced gap.
#include <vector>

#include "shearjam/geometry/LeesEdwardsBox.hpp"
#include "shearjam/geometry/NeighbourList.hpp"

namespace shearjam {

struct PairGeometry {
  int i = 0, j = 0;
  int image = 0;       // m of Separation: j's image velocity is U_j - m gdot L_y x_hat
  Vec2 r;              // r_ij
  Real distance = 0;   // |r_ij|
  Vec2 n, t;           // r_ij / |r_ij| and z_hat x n
  Real ai = 0, aj = 0;
  Real gap = 0;         // h = r - a_i - a_j (negative: overlap)
  Real reducedGap = 0;  // xi = h / abar
};

inline PairGeometry makePairGeometry(const LeesEdwardsBox& box, const std::vector<Vec2>& x,
                                     const std::vector<Real>& radius, PairIndex p, Real strain) {
  PairGeometry g;
  g.i = p.i;
  g.j = p.j;
  const Separation s = box.separation(x[p.i], x[p.j], strain);
  g.image = s.image;
  g.r = s.r;
  g.distance = norm(s.r);
  g.n = s.r / g.distance;
  g.t = perp(g.n);
  g.ai = radius[p.i];
  g.aj = radius[p.j];
  g.gap = g.distance - g.ai - g.aj;
  g.reducedGap = g.gap / (0.5 * (g.ai + g.aj));
  return g;
}

}  // namespace shearjam
