// The stability suite (ctest -L stability): hard cases of the model must finish without an
// integrator failure (a failure throws), and each reports its largest overlap during the run and
// the force-balance residual of its last state, both bounded. The residual is
// |R V - (F_c + gdot R_FE:E_hat)| / |F_c + gdot R_FE:E_hat| at the final state: the overdamped
// force balance (model.md §3) that every evaluation solves.
#include <gtest/gtest.h>

#include <cstdio>

#include "../UserCaseRun.hpp"

namespace shearjam {
namespace {

// The largest overlap over every sample of the run.
class OverlapWatch : public ProtocolObserver {
 public:
  void onSample(const Sample& s) override { largest = std::max(largest, s.maxOverlap); }
  Real largest = 0;
};

struct Outcome {
  ProtocolResult result;
  Real largestOverlap = 0;
  Real residual = 0;
};

Outcome runHardCase(const std::vector<std::string>& overrides) {
  testing::UserCaseRun user(overrides);
  OverlapWatch watch;
  Outcome out;
  out.result = user.run({&watch});
  out.largestOverlap = watch.largest;
  const Evaluation& e = user.model->evaluate(out.result.finalState.data());
  const Eigen::VectorXd forcing = e.contactForce + e.shearRate * e.strainForcing;
  const Eigen::VectorXd balance = user.model->resistance().matrix() * e.velocity - forcing;
  out.residual = balance.norm() / std::max(forcing.norm(), 1e-300);
  std::printf("largest overlap %.4g a, force-balance residual %.3g, %ld steps\n", out.largestOverlap,
              out.residual, out.result.counters.steps);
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
  // Above isotropic jamming the initial state is the relaxed minimum-overlap packing, compressed
  // by 0.05 a already (measured 0.0528 a over the run, the generator's own overlap).
  expectBounded(o, 0.08);
}

TEST(Stability, HundredTimesStifferContacts) {
  // From the contact-free start the stiff contacts form under shear; a short stage keeps it quick.
  const Outcome o = runHardCase({"system.area_fraction=0.82", "contact.normal_stiffness=15000", "protocol.stage=1",
                                 "protocol.max_strain=0.01"});
  expectBounded(o, 2e-3);
}

TEST(Stability, ThousandTimesStifferContacts) {
  // From the contact-free start the stiff contacts form under shear; a short stage keeps it quick.
  const Outcome o = runHardCase({"system.area_fraction=0.82", "contact.normal_stiffness=150000", "protocol.stage=1",
                                 "protocol.max_strain=0.01"});
  expectBounded(o, 2e-3);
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

TEST(Stability, ManyStickSlipSwitchesMuPointOne) {
  const Outcome o = runHardCase({"system.area_fraction=0.82", "effects.friction=0.1", "protocol.stage=1",
                                 "protocol.max_strain=0.05"});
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
  const Outcome o = runHardCase({"system.area_fraction=0.80", "integrator.rtol=1e-10", "protocol.stage=1",
                                 "protocol.max_strain=0.002"});
  EXPECT_EQ(o.result.stages[0].end, StageEnd::StrainLimit);
  expectBounded(o, 0.03);
}

}  // namespace
}  // namespace shearjam
