#pragma once
// Geometry of one listed pair at the current configuration (model.md §1): separation from i to j by
// the Lees–Edwards minimum image, normal n, tangent t = z x n, surface gap and reduced gap.
#include <cstdint>
#include <optional>
#include <vector>

#include "shearjam/geometry/LeesEdwardsBox.hpp"
#include "shearjam/geometry/NeighbourList.hpp"

namespace shearjam {

// Which side of a contact's kinks a pair is on: apart (Open), overlapping inside the tangential
// spring's engagement ramp (Engaging), or beyond it (Engaged). Every law of a touching pair is
// smooth inside one phase; only the crossings between phases are kinks (numerics.md, "Located
// contact events").
enum class ContactPhase : std::uint8_t { Open, Engaging, Engaged };

struct PairGeometry {
  int i = 0, j = 0;
  int image = 0;       // m of Separation: j's image velocity is U_j - m gdot L_y x_hat
  Vec2 byStrain;       // d r_ij / d gamma at fixed centres, -m L_y x_hat (LeesEdwardsBox::separationByStrain)
  Vec2 r;              // r_ij
  Real distance = 0;   // |r_ij|
  Vec2 n, t;           // r_ij / |r_ij| and z_hat x n
  Real ai = 0, aj = 0;
  Real gap = 0;         // h = r - a_i - a_j (negative: overlap)
  Real reducedGap = 0;  // xi = h / abar
  // Set while the integrator locates contact events: the phase the laws use in place of the one
  // the gap gives, held between events so that no step sees a kink (each law continues its
  // formula smoothly a little past the phase's edge until the event is located). Unset: the gap's.
  std::optional<ContactPhase> lockedPhase;
};

inline PairGeometry makePairGeometry(const LeesEdwardsBox& box, const std::vector<Vec2>& x,
                                     const std::vector<Real>& radius, PairIndex p, Real strain) {
  PairGeometry g;
  g.i = p.i;
  g.j = p.j;
  const Separation s = box.separation(x[p.i], x[p.j], strain);
  g.image = s.image;
  g.byStrain = box.separationByStrain(s.image);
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
