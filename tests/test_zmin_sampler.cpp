// Z_min over samples at a fixed strain interval (protocol/ZminSampler.hpp), driven by synthetic
// stages whose Z is a known function of the strain, so that the same stage can be stepped coarsely
// and finely; and through real runs: the every-step minimum is a lower bound, and the protocol's
// output sampling, which leaves the trajectory as it is, leaves Z_min as it is too.
#include <gtest/gtest.h>

#include <cmath>

#include "UserCaseRun.hpp"
#include "shearjam/core/Errors.hpp"
#include "shearjam/protocol/ZminSampler.hpp"

namespace shearjam {
namespace {

// Z along a stage: 3 with a dip to 1 over [0.0305, 0.0315] (between two multiples of 0.01) and a
// dip to 2 at [0.049, 0.051] (around one).
Real zOf(Real strain) {
  const Real g = std::abs(strain);
  if (g >= 0.0305 && g <= 0.0315) return 1;
  if (g >= 0.049 && g <= 0.051) return 2;
  return 3;
}

Sample sampleAt(int stage, Real Z) {
  Sample s;
  s.stage = stage;
  s.count.Z = Z;
  return s;
}

// One stage of strain `total` (signed) in steps of `step`; the stage ends at `total`.
ZminStage stepStage(Real step, Real total, Real interval = 0.01) {
  Real strain = 0;
  ZminSampler z([&] { return zOf(strain); }, interval);
  z.onSample(sampleAt(0, zOf(0)));
  long steps = 0;
  const Real sign = total < 0 ? -1 : 1;
  while (std::abs(strain) < std::abs(total)) {
    strain = sign * std::min(std::abs(strain) + step, std::abs(total));
    z.onStep(0, 0, strain, 0, ++steps, {});
    // The protocol's own samples (every few steps) are not Z_min samples.
    if (steps % 3 == 0) z.onSample(sampleAt(0, zOf(strain)));
  }
  z.onStageEnd(sampleAt(0, zOf(strain)), StageResult{});
  return z.stage(0);
}

TEST(ZminSampler, SamplesAreFixedByTheStrainNotByTheSteps) {
  // 0.1 of strain at 0.01: the start, ten multiples (the last is the end) .
  for (Real step : {1e-4, 3e-4, 1e-3, 7e-3}) {
    SCOPED_TRACE(step);
    const ZminStage s = stepStage(step, 0.1);
    EXPECT_EQ(s.samples, 11);
    // The dip between two multiples is missed however finely the stage is stepped; the one around
    // 0.05 is seen whenever a step lands inside it just past the multiple.
    EXPECT_GE(s.Zmin, 2);
  }
  EXPECT_EQ(stepStage(1e-4, 0.1).Zmin, 2);
  EXPECT_EQ(stepStage(1e-4, -0.1).Zmin, 2);  // a reversed stage: |strain|
  EXPECT_EQ(stepStage(1e-4, -0.1).samples, 11);
}

TEST(ZminSampler, AStepOverSeveralMultiplesIsOneSampleAndTheEndIsSampled) {
  // Steps of 0.025 over 0.1 at 0.01: the start, steps ending at 0.025, 0.05, 0.075, 0.1.
  EXPECT_EQ(stepStage(0.025, 0.1).samples, 5);
  // A stage shorter than the interval: its start and its end.
  EXPECT_EQ(stepStage(1e-4, 0.004).samples, 2);
  EXPECT_EQ(stepStage(1e-4, 0.0305, 0.01).samples, 5);  // 0, 0.01, 0.02, 0.03, the end
  EXPECT_EQ(stepStage(1e-4, 0.0305, 0.01).Zmin, 1);      // the end is in the dip
}

TEST(ZminSampler, StagesAndResumeKeepTheirOwnMinima) {
  Real strain = 0, Z = 3;
  ZminSampler a([&] { return Z; }, 0.01);
  a.onSample(sampleAt(0, 3));
  strain = 0.012;
  Z = 2.5;
  a.onStep(0, 0, strain, 0, 1, {});
  a.onStageEnd(sampleAt(0, 2.5), StageResult{});
  Z = 1;
  a.onSample(sampleAt(1, 1.5));  // the next stage starts at its own strain 0
  EXPECT_EQ(a.stage(0).Zmin, 2.5);
  EXPECT_EQ(a.stage(0).samples, 2);
  EXPECT_EQ(a.stage(1).Zmin, 1.5);
  // A sampler continued from a's position goes on as a would.
  ZminSampler b([&] { return Z; }, 0.01, a.position());
  for (ZminSampler* z : {&a, &b}) {
    z->onStep(1, 0, -0.02, 0, 1, {});
    z->onStageEnd(sampleAt(1, 4), StageResult{});
  }
  EXPECT_EQ(a.stage(1).Zmin, 1);
  EXPECT_EQ(b.stage(1).Zmin, 1);
  EXPECT_EQ(b.stage(1).samples, 2);  // the end is the state of the step that sampled
  EXPECT_EQ(b.position().finished.size(), 2u);
  EXPECT_THROW(ZminSampler([] { return 0.0; }, 0), std::invalid_argument);
}

// A real reversal (N = 64, phi = 0.82): the fixed-interval minimum of each stage is at least the
// every-step one and at most the stage-end Z; the protocol's output sampling (sample_steps), which
// does not change the trajectory, does not change it.
TEST(ZminSampler, RealRunsBoundedByTheEveryStepMinimumAndIndependentOfOutputSampling) {
  std::vector<std::vector<ZminStage>> zmin;
  std::vector<ProtocolResult> results;
  for (const char* every : {"output.sample_steps=1", "output.sample_steps=1000"}) {
    testing::UserCaseRun user({"system.area_fraction=0.82", "protocol.stage=1", "protocol.stage=-1", every});
    ShearProtocol protocol(*user.model, user.setup.integrator, user.setup.plan);
    ZminSampler z(currentZOf(*user.model, protocol), user.setup.output.zminStrainInterval);
    protocol.addObserver(z);
    results.push_back(protocol.run(
        user.model->makeState(user.setup.initial.position, user.setup.initial.angle, user.setup.initial.strain)));
    zmin.push_back(z.position().finished);
  }
  ASSERT_EQ(zmin[0].size(), 2u);
  ASSERT_EQ(zmin[1].size(), 2u);
  for (std::size_t s = 0; s < 2; ++s) {
    SCOPED_TRACE(s);
    const StageResult& r = results[0].stages[s];
    EXPECT_GE(zmin[0][s].Zmin, r.Zmin);
    EXPECT_LE(zmin[0][s].Zmin, r.Z);
    EXPECT_LE(zmin[0][s].samples, static_cast<long>(std::abs(r.strain) / 0.01) + 2);
    EXPECT_GE(zmin[0][s].samples, 2);
    EXPECT_EQ(results[0].stages[s].strain, results[1].stages[s].strain);  // the same trajectory
    EXPECT_EQ(zmin[0][s].Zmin, zmin[1][s].Zmin);
    EXPECT_EQ(zmin[0][s].samples, zmin[1][s].samples);
  }
}

// The interval is a case key ([output] zmin_strain_interval): out of range, the error names it.
TEST(ZminSampler, ABadIntervalIsRefusedNamingTheKey) {
  for (const char* bad : {"output.zmin_strain_interval=0", "output.zmin_strain_interval=-0.01",
                          "output.zmin_strain_interval=11"}) {
    SCOPED_TRACE(bad);
    try {
      io::parseCaseText(app::kDefaultCase, "case.ini", app::caseSchema(), {bad});
      ADD_FAILURE() << "accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("zmin_strain_interval"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("output"), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace shearjam
