#pragma once
// Rectangular periodic cell with Lees–Edwards images (model.md §1, numerics.md "State").
// Positions handed to it are unwrapped (they are the ODE state); periodicity is applied only here.
#include "shearjam/core/Vec2.hpp"

namespace shearjam {

// Minimum-image separation of j from i and the y-image index m used to get it: the image of j that
// is closest to i is x_j - m (gamma L_y, L_y) - k (L_x, 0) for integers m, k.
struct Separation {
  Vec2 r;         // r_ij = x_j(image) - x_i
  int image = 0;  // m: the image of j lies m boxes *below* its unwrapped position (its velocity is
                  // then U_j - m gdot L_y x_hat)
};

class LeesEdwardsBox {
 public:
  LeesEdwardsBox(Real lx, Real ly);

  Real lx() const { return lx_; }
  Real ly() const { return ly_; }
  Real area() const { return lx_ * ly_; }

  // Shift of the image above the box, gamma L_y, reduced to [0, L_x).
  Real shift(Real strain) const;

  Separation separation(Vec2 xi, Vec2 xj, Real strain) const;

  // The pair kinematics of the sheared images (model.md §1), the one place that knows L_y's part in
  // them. The image m of j (Separation::image) sits at x_j - m (gamma L_y, L_y), so at fixed
  // centres r_ij changes by -m L_y x_hat per unit strain, and its velocity is U_j - m gdot L_y x_hat.
  // (negated as a real: an image number of a corrupt or fuzzed start may be INT_MIN)
  Vec2 separationByStrain(int image) const { return {-static_cast<Real>(image) * ly_, 0}; }
  // dr_ij/dt for the centres' velocities u_i, u_j (of the unwrapped centres) and the strain rate.
  Vec2 separationRate(Vec2 ui, Vec2 uj, int image, Real strainRate) const {
    return {uj.x - ui.x + separationByStrain(image).x * strainRate, uj.y - ui.y};
  }

  // Position of the primary-cell copy (x in [0, L_x), y in [0, L_y)), for cell lists and output.
  Vec2 wrap(Vec2 x, Real strain) const;

 private:
  Real lx_, ly_;
};

}  // namespace shearjam
