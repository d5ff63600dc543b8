#include "shearjam/physics/Lubrication.hpp"

#include <algorithm>
#include <cmath>

#include "shearjam/core/Errors.hpp"

namespace shearjam {
namespace {

// sym(n V^T) - (n.V) n n
SymTensor2 projectedP(Vec2 n, Vec2 v) { return sym(n, v) - dot(n, v) * outer(n); }

}  // namespace

Lubrication::Lubrication(LubricationParameters p)
    : p_(p), shiftedCutoff_(p.cutoff + p.regularisation), inverseShiftedCutoff_(1 / shiftedCutoff_) {
  if (!(p_.regularisation > 0) || !(p_.cutoff > 0))
    throw InputError("lubrication: regularisation and cutoff must be positive");
}

GapFunctions Lubrication::gapFunctions(Real reducedGap) const {
  if (reducedGap >= p_.cutoff) return {};
  const Real xp = std::max(reducedGap, Real(0)) + p_.regularisation;
  return {1 / xp - inverseShiftedCutoff_, std::log(shiftedCutoff_ / xp)};
}

PairMatrix Lubrication::resistance(const PairGeometry& g, const ResistanceCoefficients& c, const GapFunctions& f) const {
  const Vec2 n = g.n, t = g.t;
  PairMatrix m;
  for (int a = 0; a < 2; ++a)
    for (int b = 0; b < 2; ++b) {
      const int ab = 2 * a + b, ba = 2 * b + a;
      const Real xa = c.XA[ab] * f.L1, ya = c.YA[ab] * f.Llog;
      auto blk = m.block<3, 3>(3 * a, 3 * b);
      blk(0, 0) = xa * n.x * n.x + ya * t.x * t.x;
      blk(0, 1) = xa * n.x * n.y + ya * t.x * t.y;
      blk(1, 0) = blk(0, 1);
      blk(1, 1) = xa * n.y * n.y + ya * t.y * t.y;
      // torque on a from U_b: -YB_ab t^T; force on a from omega_b: -YB_ba t.
      blk(2, 0) = -c.YB[ab] * f.Llog * t.x;
      blk(2, 1) = -c.YB[ab] * f.Llog * t.y;
      blk(0, 2) = -c.YB[ba] * f.Llog * t.x;
      blk(1, 2) = -c.YB[ba] * f.Llog * t.y;
      blk(2, 2) = c.YC[ab] * f.Llog;
    }
  return m;
}

PairVector Lubrication::strainForcing(const PairGeometry& g, const ResistanceCoefficients& c,
                                      const GapFunctions& f) const {
  const SymTensor2 E = unitShearRate();
  const Vec2 n = g.n, t = g.t, En = E.apply(n);
  const Real nEn = dot(n, En), tEn = dot(t, En);
  PairVector out;
  // particle i uses (ii, ji), particle j uses (ij, jj).
  const int first[2] = {0, 1}, second[2] = {2, 3};
  for (int a = 0; a < 2; ++a) {
    const Real xg = (c.XG[first[a]] + c.XG[second[a]]) * f.L1;
    const Real yg = (c.YG[first[a]] + c.YG[second[a]]) * f.Llog;
    const Vec2 F = (xg - 2 * yg) * nEn * n + 2 * yg * En;
    out(3 * a) = F.x;
    out(3 * a + 1) = F.y;
    out(3 * a + 2) = 2 * (c.YH[first[a]] + c.YH[second[a]]) * f.Llog * tEn;
  }
  return out;
}

PairStresslets Lubrication::velocityStresslet(const PairGeometry& g, const ResistanceCoefficients& c,
                                              const GapFunctions& f, const PairVector& v) const {
  const Vec2 n = g.n, t = g.t;
  const Vec2 Vi{v(0), v(1)}, Vj{v(3), v(4)};
  const Real wi = v(2), wj = v(5);
  const SymTensor2 nn = outer(n), nt = sym(n, t);
  SymTensor2 S[2];
  for (int a = 0; a < 2; ++a) {
    const int k0 = 2 * a, k1 = 2 * a + 1;  // (ii, ij) for i, (ji, jj) for j
    S[a] = -(c.XG[k0] * dot(n, Vi) + c.XG[k1] * dot(n, Vj)) * f.L1 * nn;
    S[a] -= 2 * f.Llog * (c.YG[k0] * projectedP(n, Vi) + c.YG[k1] * projectedP(n, Vj));
    // Rotational part with YH, the partner of the torque-strain coupling (Jeffrey 1992; model.md §3).
    S[a] -= 2 * f.Llog * (c.YH[k0] * wi + c.YH[k1] * wj) * nt;
  }
  return {S[0], S[1]};
}

PairStresslets Lubrication::strainStresslet(const PairGeometry& g, const ResistanceCoefficients& c,
                                            const GapFunctions& f) const {
  const SymTensor2 E = unitShearRate();
  const Vec2 n = g.n, En = E.apply(n);
  const Real nEn = dot(n, En);
  SymTensor2 S[2];
  for (int a = 0; a < 2; ++a) {
    const int k0 = 2 * a, k1 = 2 * a + 1;
    S[a] = 1.5 * nEn * (c.XM[k0] + c.XM[k1]) * f.L1 * outer(n);
    S[a] += 2 * (c.YM[k0] + c.YM[k1]) * f.Llog * (sym(n, En) - nEn * outer(n));
  }
  return {S[0], S[1]};
}

std::vector<ParameterDecl> lubricationParameters() {
  return {realParameter("lubrication", "regularisation", "", "1e-3", 0, 1, "delta in 1/(xi + delta)", true),
          realParameter("lubrication", "cutoff", "", "0.5", 0, 10,
                        "reduced gap xi_c beyond which pairs do not interact", true)};
}

}  // namespace shearjam
