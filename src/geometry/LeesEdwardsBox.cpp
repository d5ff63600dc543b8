#include "shearjam/geometry/LeesEdwardsBox.hpp"

#include <cmath>

#include "shearjam/core/Errors.hpp"

namespace shearjam {

LeesEdwardsBox::LeesEdwardsBox(Real lx, Real ly) : lx_(lx), ly_(ly) {
  if (!(lx > 0) || !(ly > 0)) throw InputError("box sides must be positive");
}

Real LeesEdwardsBox::shift(Real strain) const {
  Real s = std::fmod(strain * ly_, lx_);
  return s < 0 ? s + lx_ : s;
}

Separation LeesEdwardsBox::separation(Vec2 xi, Vec2 xj, Real strain) const {
  Vec2 d = xj - xi;
  // numerics.md: m = round(dy / L_y), dy -= m L_y, dx -= m gamma L_y, then dx modulo L_x.
  const Real m = std::round(d.y / ly_);
  d.y -= m * ly_;
  d.x -= m * strain * ly_;
  d.x -= lx_ * std::round(d.x / lx_);
  return {d, static_cast<int>(m)};
}

Vec2 LeesEdwardsBox::wrap(Vec2 x, Real strain) const {
  const Real m = std::floor(x.y / ly_);
  x.y -= m * ly_;
  x.x -= m * strain * ly_;
  x.x -= lx_ * std::floor(x.x / lx_);
  // Round-off can leave exactly L on the upper side.
  if (x.x >= lx_) x.x -= lx_;
  if (x.y >= ly_) x.y -= ly_;
  return x;
}

}  // namespace shearjam
