#include "shearjam/physics/ResistanceCoefficients.hpp"

namespace shearjam {
namespace {

// The lambda-dependent factors g(l) of model.md §3.
struct ShapeFactors {
  Real g1XA, g2YA, g2YB, g2YC, g4YC, g1XG, g2YG, g2YH, g5YH, g1XM, g4XM, g2YM, g5YM;
};

ShapeFactors shapeFactors(Real l) {
  const Real p1 = 1 + l, p2 = p1 * p1, p3 = p2 * p1, p4 = p3 * p1;
  return {2 * l * l / p3,
          (4.0 / 15) * l * (2 + l + 2 * l * l) / p3,
          -(1.0 / 5) * l * (4 + l) / p2,
          (2.0 / 5) * l / p1,
          (4.0 / 5) * l * l / p4,
          3 * l * l / p3,
          (1.0 / 10) * l * (4 - l + 7 * l * l) / p3,
          (1.0 / 10) * l * (2 - l) / p2,
          (1.0 / 20) * l * l * (1 + 7 * l) / p2,
          (6.0 / 5) * l * l / p3,
          (6.0 / 5) * l * l * l / p3,
          (6.0 / 25) * l * (1 - l + 4 * l * l) / p3,
          (3.0 / 50) * l * l * (7 - 10 * l + 7 * l * l) / p3};
}

}  // namespace

ResistanceCoefficients ResistanceCoefficients::forRadii(Real ai, Real aj) {
  const ShapeFactors g = shapeFactors(aj / ai);  // lambda
  const ShapeFactors h = shapeFactors(ai / aj);  // 1 / lambda
  const Real ai2 = ai * ai, aj2 = aj * aj, ai3 = ai2 * ai, aj3 = aj2 * aj;
  const Real sum3 = (ai + aj) * (ai + aj) * (ai + aj);
  ResistanceCoefficients c;
  c.XA = {ai * g.g1XA, -ai * g.g1XA, -ai * g.g1XA, aj * h.g1XA};
  c.YA = {ai * g.g2YA, -ai * g.g2YA, -ai * g.g2YA, aj * h.g2YA};
  auto likeYB = [&](Real gi, Real hj) -> Quad {
    return {(2.0 / 3) * ai2 * gi, -(2.0 / 3) * ai2 * gi, (2.0 / 3) * aj2 * hj, -(2.0 / 3) * aj2 * hj};
  };
  c.YB = likeYB(g.g2YB, h.g2YB);
  c.XG = likeYB(g.g1XG, h.g1XG);
  c.YG = likeYB(g.g2YG, h.g2YG);
  c.YC = {(4.0 / 3) * ai3 * g.g2YC, sum3 / 6 * g.g4YC, sum3 / 6 * g.g4YC, (4.0 / 3) * aj3 * h.g2YC};
  c.YH = {(4.0 / 3) * ai3 * g.g2YH, (4.0 / 3) * ai3 * g.g5YH, (4.0 / 3) * aj3 * h.g5YH, (4.0 / 3) * aj3 * h.g2YH};
  c.XM = {(10.0 / 9) * ai3 * g.g1XM, (10.0 / 9) * ai3 * g.g4XM, (10.0 / 9) * ai3 * g.g4XM,
          (10.0 / 9) * aj3 * h.g1XM};
  c.YM = {(10.0 / 9) * ai3 * g.g2YM, (10.0 / 9) * ai3 * g.g5YM, (10.0 / 9) * ai3 * g.g5YM,
          (10.0 / 9) * aj3 * h.g2YM};
  return c;
}

}  // namespace shearjam
