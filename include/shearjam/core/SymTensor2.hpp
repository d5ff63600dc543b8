#pragma once
// Symmetric 2x2 tensor (stresses, stresslets). sym(a, b) = (a b^T + b a^T)/2.
#include "shearjam/core/Vec2.hpp"

namespace shearjam {

struct SymTensor2 {
  Real xx = 0, xy = 0, yy = 0;

  constexpr SymTensor2& operator+=(const SymTensor2& o) { xx += o.xx; xy += o.xy; yy += o.yy; return *this; }
  constexpr SymTensor2& operator-=(const SymTensor2& o) { xx -= o.xx; xy -= o.xy; yy -= o.yy; return *this; }
  constexpr SymTensor2& operator*=(Real s) { xx *= s; xy *= s; yy *= s; return *this; }
  friend constexpr SymTensor2 operator+(SymTensor2 a, const SymTensor2& b) { return a += b; }
  friend constexpr SymTensor2 operator-(SymTensor2 a, const SymTensor2& b) { return a -= b; }
  friend constexpr SymTensor2 operator*(Real s, SymTensor2 a) { return a *= s; }
  constexpr Real trace() const { return xx + yy; }
  constexpr Vec2 apply(Vec2 v) const { return {xx * v.x + xy * v.y, xy * v.x + yy * v.y}; }
};

constexpr SymTensor2 sym(Vec2 a, Vec2 b) { return {a.x * b.x, 0.5 * (a.x * b.y + a.y * b.x), a.y * b.y}; }
constexpr SymTensor2 outer(Vec2 n) { return sym(n, n); }
// E_hat = (x y^T + y x^T)/2, the unit-rate simple-shear strain rate (model.md §1).
constexpr SymTensor2 unitShearRate() { return {0, 0.5, 0}; }

}  // namespace shearjam
