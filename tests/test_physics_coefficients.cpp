// ResistanceCoefficients::forRadii against model.md §3: the unit-test values quoted there for radii
// (1, 1) and (1, 1.4), exact rational values transcribed independently from the g(l) formulas, and
// the exchange symmetry i <-> j that gives (1.4, 1) from (1, 1.4).
#include <gtest/gtest.h>

#include <array>
#include <string>

#include "TestScenes.hpp"
#include "shearjam/physics/Lubrication.hpp"
#include "shearjam/physics/ResistanceCoefficients.hpp"

namespace shearjam {
namespace {

using Quad = ResistanceCoefficients::Quad;

// One coefficient family by name, so that failures say which one is wrong.
struct Family {
  const char* name;
  Quad ResistanceCoefficients::*member;
  // Parity under n -> -n: the exchange i <-> j flips n (it points from i to j). YB multiplies t, XG
  // and YG multiply n or E.n once: odd. XA (n n), YA (t t), YC (scalar), YH (t.E.n), XM and YM
  // (n n, sym(n E.n)): even.
  int parity;
};
const std::array<Family, 9> kFamilies = {{{"XA", &ResistanceCoefficients::XA, +1},
                                          {"YA", &ResistanceCoefficients::YA, +1},
                                          {"YB", &ResistanceCoefficients::YB, -1},
                                          {"YC", &ResistanceCoefficients::YC, +1},
                                          {"XG", &ResistanceCoefficients::XG, -1},
                                          {"YG", &ResistanceCoefficients::YG, -1},
                                          {"YH", &ResistanceCoefficients::YH, +1},
                                          {"XM", &ResistanceCoefficients::XM, +1},
                                          {"YM", &ResistanceCoefficients::YM, +1}}};
const char* kSlot[4] = {"ii", "ij", "ji", "jj"};

// The exchange i <-> j (relabel the pair so that j becomes the first particle):
//   new[ii] = p old[jj], new[ij] = p old[ji], new[ji] = p old[ij], new[jj] = p old[ii],
// with p the parity of the family under n -> -n.
Quad exchanged(const Quad& q, int parity) {
  return {parity * q[3], parity * q[2], parity * q[1], parity * q[0]};
}

// Exact values are rationals evaluated in double: only round-off of a few operations separates the
// code from them, so 1e-13 relative (floor 1e-15 absolute for exact zeros, of which there are none).
constexpr Real kExact = 1e-13;
// model.md quotes the (1, 1.4) values to six decimals: rounding error <= 5e-7 absolute. A wrong
// formula changes them in the first or second digit.
constexpr Real kSixDigits = 5.0e-7 + 1e-12;

void expectQuad(const Quad& actual, const Quad& expected, Real relTol, Real absFloor,
                const std::string& what) {
  for (int k = 0; k < 4; ++k)
    EXPECT_NEAR(actual[k], expected[k], std::max(relTol * std::abs(expected[k]), absFloor))
        << what << "[" << kSlot[k] << "]";
}

TEST(ResistanceCoefficients, EqualRadiiMatchModelTable) {
  const ResistanceCoefficients c = ResistanceCoefficients::forRadii(1, 1);
  expectQuad(c.XA, {0.25, -0.25, -0.25, 0.25}, kExact, 1e-15, "XA");
  expectQuad(c.YA, {1.0 / 6, -1.0 / 6, -1.0 / 6, 1.0 / 6}, kExact, 1e-15, "YA");
  expectQuad(c.YB, {-1.0 / 6, 1.0 / 6, -1.0 / 6, 1.0 / 6}, kExact, 1e-15, "YB");
  expectQuad(c.YC, {4.0 / 15, 1.0 / 15, 1.0 / 15, 4.0 / 15}, kExact, 1e-15, "YC");
  expectQuad(c.XG, {0.25, -0.25, 0.25, -0.25}, kExact, 1e-15, "XG");
  expectQuad(c.YG, {1.0 / 12, -1.0 / 12, 1.0 / 12, -1.0 / 12}, kExact, 1e-15, "YG");
  expectQuad(c.YH, {1.0 / 30, 2.0 / 15, 2.0 / 15, 1.0 / 30}, kExact, 1e-15, "YH");
  expectQuad(c.XM, {1.0 / 6, 1.0 / 6, 1.0 / 6, 1.0 / 6}, kExact, 1e-15, "XM");
  expectQuad(c.YM, {2.0 / 15, 1.0 / 30, 1.0 / 30, 2.0 / 15}, kExact, 1e-15, "YM");
}

TEST(ResistanceCoefficients, UnequalRadiiMatchModelTable) {
  const ResistanceCoefficients c = ResistanceCoefficients::forRadii(1, 1.4);
  EXPECT_NEAR(c.XA[0], 0.283565, kSixDigits) << "XA[ii]";
  EXPECT_NEAR(c.YA[0], 0.197685, kSixDigits) << "YA[ii]";
  expectQuad(c.YB, {-0.175, 0.175, -0.299444, 0.299444}, 0, kSixDigits, "YB");
  expectQuad(c.YC, {0.311111, 0.108889, 0.108889, 0.609778}, 0, kSixDigits, "YC");
  expectQuad(c.YH, {0.019444, 0.245000, 0.190556, 0.114333}, 0, kSixDigits, "YH");
}

// All nine families at a_i = 1, a_j = 7/5 as exact rationals, computed with Python's fractions from
// the g(l) of model.md §3 (an independent transcription; with lambda = 7/5 every entry is rational).
const Quad kXA_1_14 = {245.0 / 864, -245.0 / 864, -245.0 / 864, 245.0 / 864};
const Quad kYA_1_14 = {427.0 / 2160, -427.0 / 2160, -427.0 / 2160, 427.0 / 2160};
const Quad kYB_1_14 = {-7.0 / 40, 7.0 / 40, -539.0 / 1800, 539.0 / 1800};
const Quad kYC_1_14 = {14.0 / 45, 49.0 / 450, 49.0 / 450, 686.0 / 1125};
const Quad kXG_1_14 = {245.0 / 864, -245.0 / 864, 343.0 / 864, -343.0 / 864};
const Quad kYG_1_14 = {119.0 / 1080, -119.0 / 1080, 343.0 / 2700, -343.0 / 2700};
const Quad kYH_1_14 = {7.0 / 360, 49.0 / 200, 343.0 / 1800, 343.0 / 3000};
const Quad kXM_1_14 = {245.0 / 1296, 343.0 / 1296, 343.0 / 1296, 2401.0 / 6480};
const Quad kYM_1_14 = {217.0 / 1080, 343.0 / 5400, 343.0 / 5400, 6517.0 / 27000};
const std::array<const Quad*, 9> kExact_1_14 = {&kXA_1_14, &kYA_1_14, &kYB_1_14, &kYC_1_14, &kXG_1_14,
                                                &kYG_1_14, &kYH_1_14, &kXM_1_14, &kYM_1_14};

TEST(ResistanceCoefficients, UnequalRadiiMatchExactRationals) {
  const ResistanceCoefficients c = ResistanceCoefficients::forRadii(1, 1.4);
  for (std::size_t f = 0; f < kFamilies.size(); ++f)
    expectQuad(c.*kFamilies[f].member, *kExact_1_14[f], kExact, 1e-15, kFamilies[f].name);
}

// (1.4, 1) from (1, 1.4) by the exchange mapping; checked three ways: against the mapped model.md
// table values, against the mapped exact rationals, and against the code's own (1, 1.4) output.
TEST(ResistanceCoefficients, ExchangeSymmetryGivesLargeSmall) {
  const ResistanceCoefficients ls = ResistanceCoefficients::forRadii(1.4, 1);
  const ResistanceCoefficients sl = ResistanceCoefficients::forRadii(1, 1.4);
  // Table values mapped: YB odd, YC and YH even.
  EXPECT_NEAR(ls.XA[3], 0.283565, kSixDigits) << "XA[jj] of (1.4,1) = XA[ii] of (1,1.4)";
  EXPECT_NEAR(ls.YA[3], 0.197685, kSixDigits) << "YA[jj] of (1.4,1) = YA[ii] of (1,1.4)";
  expectQuad(ls.YB, {-0.299444, 0.299444, -0.175, 0.175}, 0, kSixDigits, "YB(1.4,1)");
  expectQuad(ls.YC, {0.609778, 0.108889, 0.108889, 0.311111}, 0, kSixDigits, "YC(1.4,1)");
  expectQuad(ls.YH, {0.114333, 0.190556, 0.245000, 0.019444}, 0, kSixDigits, "YH(1.4,1)");
  for (std::size_t f = 0; f < kFamilies.size(); ++f) {
    const Family& fam = kFamilies[f];
    expectQuad(ls.*fam.member, exchanged(*kExact_1_14[f], fam.parity), kExact, 1e-15,
               std::string(fam.name) + "(1.4,1) vs exchanged exact");
    expectQuad(ls.*fam.member, exchanged(sl.*fam.member, fam.parity), kExact, 1e-15,
               std::string(fam.name) + "(1.4,1) vs exchanged code (1,1.4)");
  }
}

// The same symmetry at the level of the physics: the pair (i, j) with normal n must give the same
// matrix, forcing and stresslets as the relabelled pair (j, i) with normal -n, after permuting the
// six unknowns. This is what makes the parities above the right ones.
TEST(ResistanceCoefficients, ExchangeSymmetryOfPairLaws) {
  const Lubrication lub(LubricationParameters{});
  const Real ai = 1, aj = 1.4;
  for (Real xi : {0.0, 0.02, 0.3}) {
    const Vec2 n{0.6, -0.8};
    const Real r = ai + aj + xi * 0.5 * (ai + aj);
    const PairGeometry g = testing::pairWithSeparation(r * n, ai, aj);
    const PairGeometry h = testing::pairWithSeparation(-r * n, aj, ai);
    const ResistanceCoefficients cg = ResistanceCoefficients::forRadii(ai, aj);
    const ResistanceCoefficients ch = ResistanceCoefficients::forRadii(aj, ai);
    PairMatrix P = PairMatrix::Zero();  // swaps (i block) <-> (j block)
    P.block<3, 3>(0, 3).setIdentity();
    P.block<3, 3>(3, 0).setIdentity();
    const GapFunctions fg = lub.gapFunctions(g.reducedGap), fh = lub.gapFunctions(h.reducedGap);
    const PairMatrix Mg = lub.resistance(g, cg, fg), Mh = lub.resistance(h, ch, fh);
    // Round-off only: entries are a product of two or three factors each.
    EXPECT_LE((Mg - P * Mh * P).norm(), 1e-13 * Mg.norm()) << "xi=" << xi;
    const PairVector Fg = lub.strainForcing(g, cg, fg), Fh = lub.strainForcing(h, ch, fh);
    EXPECT_LE((Fg - P * Fh).norm(), 1e-13 * Fg.norm()) << "xi=" << xi;
    const PairStresslets Sg = lub.strainStresslet(g, cg, fg), Sh = lub.strainStresslet(h, ch, fh);
    EXPECT_NEAR(Sg.onI.xy, Sh.onJ.xy, 1e-13 * std::abs(Sg.onI.xy) + 1e-16);
    EXPECT_NEAR(Sg.onJ.xx, Sh.onI.xx, 1e-13 * std::abs(Sg.onJ.xx) + 1e-16);
    PairVector v;
    v << 0.3, -0.7, 0.2, -0.1, 0.5, 0.9;
    const PairStresslets Vg = lub.velocityStresslet(g, cg, fg, v), Vh = lub.velocityStresslet(h, ch, fh, P * v);
    EXPECT_NEAR(Vg.onI.xy, Vh.onJ.xy, 1e-13 * std::abs(Vg.onI.xy) + 1e-16);
    EXPECT_NEAR(Vg.onJ.yy, Vh.onI.yy, 1e-13 * std::abs(Vg.onJ.yy) + 1e-16);
  }
}

}  // namespace
}  // namespace shearjam
