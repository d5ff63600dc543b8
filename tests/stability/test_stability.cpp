// The stability suite (ctest -L stability): hard cases of the model must finish without an
// integrator failure (a failure throws), and each reports its largest overlap during the run and
// the force-balance residual of its last state, both bounded. The residual is
// |R V - (F_c + gdot R_FE:E_hat)| / |F_c + gdot R_FE:E_hat| at the final state: the overdamped
// force balance (model.md §3) that every evaluation solves.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "../UserCaseRun.hpp"

namespace shearjam {
namespace {

// The largest overlap over every sample of the run.
class OverlapWatch : public ProtocolObserver {
 public:
  void onSample(const Sample& s) override {
    if (first < 0) first = s.maxOverlap;
    largest = std::max(largest, s.maxOverlap);
  }
  Real first = -1;  // the initial state's
  Real largest = 0;
};

struct Outcome {
  ProtocolResult result;
  Real initialOverlap = 0;
  Real largestOverlap = 0;
  Real residual = 0;
  long slipSwitches = 0;
};

Outcome runHardCase(const std::vector<std::string>& overrides) {
  testing::UserCaseRun user(overrides);
  OverlapWatch watch;
  Outcome out;
  out.result = user.run({&watch});
  out.slipSwitches = user.model->slipSwitches();
  out.initialOverlap = watch.first;
  out.largestOverlap = watch.largest;
  const Evaluation& e = user.model->evaluate(out.result.finalState.data());
  const Eigen::VectorXd forcing = e.directForce + e.shearRate * e.strainForcing;
  const Eigen::VectorXd balance = user.model->resistance().matrix() * e.velocity - forcing;
  out.residual = balance.norm() / std::max(forcing.norm(), 1e-300);
  std::printf("largest overlap %.4g a, force-balance residual %.3g, %ld steps, %ld slip switches\n",
              out.largestOverlap, out.residual, out.result.counters.steps, out.slipSwitches);
  return out;
}

void expectBounded(const Outcome& o, Real overlapBound) {
  EXPECT_LT(o.largestOverlap, overlapBound);
  // A direct solve: round-off times R's condition number (~1e4).
  EXPECT_LT(o.residual, 1e-8);
}

TEST(Stability, NearIsotropicJammingMuInfinity) {
  const Outcome o = runHardCase({"system.area_fraction=0.86"});
  ASSERT_EQ(o.result.stages.size(), 3u);
  for (const StageResult& s : o.result.stages) EXPECT_TRUE(s.jammed());
  // Above isotropic jamming the initial state is the relaxed minimum-overlap packing, already
  // compressed (measured: 0.028 a at the start, 0.053 a during the run). Overlaps of 5 % of a from
  // the start: the crystal below.
  EXPECT_GT(o.initialOverlap, 0.02);
  expectBounded(o, 0.08);
}

// A triangular crystal of equal discs in which every disc overlaps its six neighbours by 5 % of a:
// every particle touching, every contact loaded from the start, a stiff elastic solid. It must hold
// each stress without an integrator failure and jam in every stage.
TEST(Stability, CrystalWithEveryParticleTouchingAtFivePercentOverlap) {
  const int columns = 8, rows = 8;  // rows even: the lattice is periodic in y
  const Real spacing = 2 * (1 - 0.025), rowHeight = spacing * std::sqrt(3.0) / 2;
  const std::filesystem::path file = std::filesystem::path(::testing::TempDir()) / "crystal.conf";
  {
    std::ofstream out(file);
    out.precision(17);
    out << "# shearjam configuration v1\nbox " << columns * spacing << " " << rows * rowHeight
        << "\nstrain 0\nparticles " << columns * rows << "\n# id radius x y angle\n";
    for (int j = 0; j < rows; ++j)
      for (int i = 0; i < columns; ++i)
        out << j * columns + i << " 1 " << (i + 0.5 * (j % 2) + 0.25) * spacing << " " << (j + 0.5) * rowHeight
            << " 0\n";
  }
  const Outcome o = runHardCase({"system.configuration=" + file.string(), "protocol.max_strain=0.5"});
  ASSERT_EQ(o.result.stages.size(), 3u);
  for (const StageResult& s : o.result.stages) EXPECT_TRUE(s.jammed());
  EXPECT_NEAR(o.initialOverlap, 0.05, 1e-9);  // 2 a - spacing
  expectBounded(o, 0.06);
}

TEST(Stability, HundredAndThousandTimesStifferContacts) {
  // Above isotropic jamming the contacts are loaded from the start (0.027 a overlaps), so the stiff
  // springs act from the first step; a contact-free start under shear barely forms contacts in a
  // short stage. Three stages: reversal included.
  for (const char* stiffness : {"contact.normal_stiffness=15000", "contact.normal_stiffness=150000"}) {
    SCOPED_TRACE(stiffness);
    const Outcome o = runHardCase({"system.area_fraction=0.86", stiffness, "protocol.max_strain=0.5"});
    ASSERT_EQ(o.result.stages.size(), 3u);
    for (const StageResult& s : o.result.stages) {
      EXPECT_TRUE(s.jammed());
      EXPECT_GT(s.Z, 4);  // a loaded network held it (measured 4.22)
    }
    expectBounded(o, 0.03);
  }
}

TEST(Stability, SmallLubricationRegularisation) {
  const Outcome o = runHardCase({"system.area_fraction=0.82", "lubrication.regularisation=1e-4", "protocol.stage=1"});
  EXPECT_TRUE(o.result.stages[0].jammed());
  expectBounded(o, 0.03);
}

TEST(Stability, ReversalFromAJammedState) {
  const Outcome o = runHardCase({"system.area_fraction=0.82"});
  ASSERT_EQ(o.result.stages.size(), 3u);
  EXPECT_TRUE(o.result.stages[0].jammed());
  EXPECT_TRUE(o.result.stages[1].jammed());
  expectBounded(o, 0.03);
}

// A jammed start whose reversed stage comes to rest on a kink of the mu = inf laws (N = 250,
// phi = 0.84, k_n = 500, from the contact stiffness study). At CVODE's Newton coefficient 0.1 the
// stage stood still for its whole 1e7 t0 (1060 steps of 1.1e4 t0, order 1): Newton cycled between
// the two sides of the kink with corrections below the test (0.08 of the tolerance in x of one
// particle) while every sampled state's shear rate (-5.9e-8, above the 1e-8 threshold) would have
// moved the strain by 6e-4 per step; it moved by 4e-10. Where the state solves its steps the
// stage jams within a few hundred t0.
TEST(Stability, AReversedStageOnAKinkJamsInsteadOfStandingStill) {
  // This start once stood still at rest for up to 1e7 t0 (the time limit) while the shear rate
  // evaluated at its accepted states read +-6e-8, above the 1e-8 threshold. The jam test now reads
  // the computed trajectory's own rate, so it jams at CVODE's own Newton coefficient (0.1) as well
  // as at a tight one.
  const std::vector<std::string> start = {"system.particles=250", "system.area_fraction=0.84", "system.seed=7",
                                          "contact.normal_stiffness=500", "friction.engagement_overlap=6e-5"};
  for (const char* coefficient : {"integrator.newton_convergence=0.1", "integrator.newton_convergence=0.01"}) {
    SCOPED_TRACE(coefficient);
    std::vector<std::string> set = start;
    set.push_back(coefficient);
    const Outcome o = runHardCase(set);
    ASSERT_EQ(o.result.stages.size(), 3u);
    for (const StageResult& s : o.result.stages) {
      EXPECT_NE(s.end, StageEnd::TimeLimit);
      // measured 117, 42 and 118 t0 at 0.1 (before: 1.7e5, the time limit, 5.8e5)
      EXPECT_LT(s.duration, 1e4);
    }
    EXPECT_TRUE(o.result.stages[1].jammed());
    expectBounded(o, 0.03);
  }
}

TEST(Stability, ManyStickSlipSwitchesMuPointOne) {
  const Outcome o = runHardCase({"system.area_fraction=0.82", "effects.friction=0.1", "protocol.stage=1",
                                 "protocol.max_strain=0.05"});
  EXPECT_GT(o.slipSwitches, 0);
  expectBounded(o, 0.03);
}

TEST(Stability, ManyStickSlipSwitchesMuHalf) {
  // From the compressed packing: loaded contacts from the start, sliding under each stress change.
  const Outcome o = runHardCase({"system.area_fraction=0.86", "effects.friction=0.5", "protocol.max_strain=0.5"});
  ASSERT_EQ(o.result.stages.size(), 3u);
  EXPECT_GT(o.slipSwitches, 0);
  EXPECT_GT(o.result.counters.restarts, 2);  // more than the stress changes: the switches restarted it
  expectBounded(o, 0.03);
}

TEST(Stability, FrictionlessContacts) {
  const Outcome o = runHardCase({"system.area_fraction=0.84", "effects.friction=off", "protocol.stage=1",
                                 "protocol.max_strain=0.05"});
  expectBounded(o, 0.03);
}

TEST(Stability, TwoAndThreeParticles) {
  for (const char* n : {"system.particles=2", "system.particles=3"}) {
    SCOPED_TRACE(n);
    const Outcome o = runHardCase({n, "system.area_fraction=0.1", "protocol.max_strain=0.5"});
    ASSERT_EQ(o.result.stages.size(), 3u);
    expectBounded(o, 0.03);
  }
}

TEST(Stability, TightTolerance) {
  // rtol 1e-10 on loaded contacts (the compressed packing at phi = 0.86): the flowing start at 0.80
  // had none within a short stage.
  const Outcome o = runHardCase({"system.area_fraction=0.86", "integrator.rtol=1e-10", "protocol.stage=1"});
  EXPECT_TRUE(o.result.stages[0].jammed());
  EXPECT_GT(o.largestOverlap, 0.02);
  expectBounded(o, 0.03);
}

}  // namespace
}  // namespace shearjam
