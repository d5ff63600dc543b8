// End-to-end runs of the stress programme on small systems (N = 64): jamming at high phi, flow at
// low phi, the fragility of shear-jammed states under reversal, reproducibility, and the hard
// cases (near isotropic jamming, stiff contacts, small regularisation, sliding friction).
#include <gtest/gtest.h>

#include "UserCaseRun.hpp"

namespace shearjam {
namespace {

struct RunOutcome {
  ProtocolResult result;
  long slipSwitches = 0;
  // Finite friction: the largest k_t |s| - mu F_n over the contacts of every sample.
  Real worstCoulombExcess = -1;
};

class CoulombWatch : public ProtocolObserver {
 public:
  explicit CoulombWatch(const StressControlledModel& m) : model_(m) {}
  void onSample(const Sample& s) override {
    if (!model_.terms().springs() || !model_.terms().springs()->law().finiteFriction()) return;
    const Evaluation& e = *s.evaluation;
    const auto& slotOf = model_.springSlots().slotOf();
    const Real mu = model_.terms().springs()->law().parameters().friction, kt = model_.terms().springs()->law().parameters().stiffness;
    for (std::size_t k = 0; k < e.pairs.size(); ++k) {
      if (slotOf[k] < 0 || !NormalContact::inContact(e.pairs[k])) continue;
      const Real spring = kt * std::abs(e.state[model_.layout().spring(slotOf[k])]);
      worst = std::max(worst, spring - mu * model_.terms().find<NormalContactTerm>()->law().normalForce(e.pairs[k]));
    }
  }
  const StressControlledModel& model_;
  Real worst = -1;
};

RunOutcome runCase(std::vector<std::string> overrides) {
  testing::UserCaseRun user(std::move(overrides));
  CoulombWatch watch(*user.model);
  RunOutcome run;
  run.result = user.run({&watch});
  run.slipSwitches = user.model->slipSwitches();
  run.worstCoulombExcess = watch.worst;
  return run;
}

TEST(EndToEnd, DenseSuspensionJamsAtOnce) {
  const RunOutcome r = runCase({"system.area_fraction=0.86", "protocol.stage=1"});
  ASSERT_EQ(r.result.stages.size(), 1u);
  EXPECT_TRUE(r.result.stages[0].jammed());
  EXPECT_LT(std::abs(r.result.stages[0].strain), 0.05);
}

TEST(EndToEnd, DiluteSuspensionFlows) {
  const RunOutcome r = runCase({"system.area_fraction=0.70", "protocol.stage=1", "protocol.max_strain=1"});
  EXPECT_FALSE(r.result.stages[0].jammed());
  EXPECT_EQ(r.result.stages[0].end, StageEnd::StrainLimit);
  EXPECT_NEAR(r.result.stages[0].strain, 1.0, 1e-6);  // located by the strain-limit root
}

TEST(EndToEnd, ReversalShowsFragility) {
  const RunOutcome r = runCase({"system.area_fraction=0.82"});
  ASSERT_EQ(r.result.stages.size(), 3u);
  const StageResult &first = r.result.stages[0], &second = r.result.stages[1];
  EXPECT_TRUE(first.jammed());
  EXPECT_GT(first.strain, 0);
  EXPECT_TRUE(second.jammed());
  EXPECT_LT(second.strain, 0);  // it flowed back before jamming again: fragile
  // The paper's fragility claim (Fig. 2d, 3b): the reversal breaks the network below isostaticity
  // (Z = 3 for mu = inf) before it rebuilds, not merely below the first jammed state's Z.
  EXPECT_LT(second.Zmin, 3.0);
  EXPECT_TRUE(r.result.stages[2].jammed());  // sigma = 0: the motion stops
  EXPECT_EQ(r.result.counters.restarts, 2);  // one restart per stress change
}

TEST(EndToEnd, SameSeedGivesIdenticalResults) {
  const RunOutcome a = runCase({"system.area_fraction=0.82", "protocol.stage=1"});
  const RunOutcome b = runCase({"system.area_fraction=0.82", "protocol.stage=1"});
  EXPECT_EQ(a.result.stages[0].strain, b.result.stages[0].strain);
  EXPECT_EQ(a.result.stages[0].time, b.result.stages[0].time);
  EXPECT_EQ(a.result.stages[0].Z, b.result.stages[0].Z);
  EXPECT_EQ(a.result.counters, b.result.counters);
  EXPECT_EQ(a.result.finalState, b.result.finalState);
}

// The other hard cases are in the stability suite (tests/stability, ctest -L stability).

// Finite friction through a whole stage (seed 1 of the default case). It used to stall at strain
// 0.054: a contact that had formed sliding, without a slip switch, grazed h = 0 with its spring
// 37 times outside the Coulomb cone, so the tangential force jumped by ~7 at every touch. Now the
// stage runs to its jammed state (strain 0.169, about 3700 steps).
TEST(EndToEnd, SlidingFriction) {
  // A step budget, so that a stall fails in seconds (a failure throws).
  const RunOutcome r = runCase({"system.area_fraction=0.82", "effects.friction=0.5", "protocol.stage=1",
                                "protocol.max_steps=6000"});
  ASSERT_EQ(r.result.stages.size(), 1u);
  const StageResult& s = r.result.stages[0];
  EXPECT_EQ(s.end, StageEnd::Jammed);
  EXPECT_GT(r.slipSwitches, 0);  // contacts did slide
  EXPECT_GT(r.result.counters.restarts, 0);
  // Springs stay on or inside the cone, up to the integration drift of sliding springs (their
  // absolute tolerance is rtol scale_spring; seen: 0.04 at normal forces up to 28, F_n = k_n d).
  EXPECT_LT(r.worstCoulombExcess, 0.2);
}

}  // namespace
}  // namespace shearjam
