#pragma once
// A small in-plane vector (x: flow, y: gradient). Header-only so the pair loops inline it.
#include <cmath>

#include "shearjam/core/Types.hpp"

namespace shearjam {

struct Vec2 {
  Real x = 0, y = 0;

  constexpr Vec2& operator+=(Vec2 o) { x += o.x; y += o.y; return *this; }
  constexpr Vec2& operator-=(Vec2 o) { x -= o.x; y -= o.y; return *this; }
  constexpr Vec2& operator*=(Real s) { x *= s; y *= s; return *this; }
  friend constexpr Vec2 operator+(Vec2 a, Vec2 b) { return {a.x + b.x, a.y + b.y}; }
  friend constexpr Vec2 operator-(Vec2 a, Vec2 b) { return {a.x - b.x, a.y - b.y}; }
  friend constexpr Vec2 operator-(Vec2 a) { return {-a.x, -a.y}; }
  friend constexpr Vec2 operator*(Real s, Vec2 a) { return {s * a.x, s * a.y}; }
  friend constexpr Vec2 operator*(Vec2 a, Real s) { return {s * a.x, s * a.y}; }
  friend constexpr Vec2 operator/(Vec2 a, Real s) { return {a.x / s, a.y / s}; }
};

constexpr Real dot(Vec2 a, Vec2 b) { return a.x * b.x + a.y * b.y; }
inline Real norm(Vec2 a) { return std::hypot(a.x, a.y); }
// z_hat x a: the in-plane tangent t = (-n_y, n_x) of model.md §1.
constexpr Vec2 perp(Vec2 a) { return {-a.y, a.x}; }

}  // namespace shearjam
