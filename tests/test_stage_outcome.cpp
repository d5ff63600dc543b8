// A stage's outcome as the outputs report it: a zero-stress stage stopped by the jamming
// thresholds is at rest, not shear-jammed (protocol/StageOutcome.hpp), in summary.json's "end",
// "jammed" and "at_rest", and it reads back as the protocol's stop.
#include <gtest/gtest.h>

#include "UserCaseRun.hpp"
#include "shearjam/protocol/StageOutcome.hpp"
#include "shearjam/run/ResultJson.hpp"

namespace shearjam {
namespace {

StageResult stage(Real stress, StageEnd end) {
  StageResult r;
  r.stress = stress;
  r.end = end;
  return r;
}

TEST(StageOutcome, ZeroStressThatStopsIsAtRest) {
  EXPECT_EQ(stageOutcome(stage(0, StageEnd::Jammed)), StageOutcome::AtRest);
  EXPECT_EQ(stageOutcome(stage(1, StageEnd::Jammed)), StageOutcome::Jammed);
  EXPECT_EQ(stageOutcome(stage(-1, StageEnd::Jammed)), StageOutcome::Jammed);
  EXPECT_EQ(stageOutcome(stage(1e-9, StageEnd::Jammed)), StageOutcome::Jammed);  // a stress held is a stress
  EXPECT_EQ(stageOutcome(stage(0, StageEnd::StrainLimit)), StageOutcome::StrainLimit);
  EXPECT_EQ(stageOutcome(stage(0, StageEnd::TimeLimit)), StageOutcome::TimeLimit);
  EXPECT_EQ(stageOutcome(stage(1, StageEnd::Interrupted)), StageOutcome::Interrupted);
}

TEST(StageOutcome, SummaryFieldsSayItAndReadBack) {
  const io::Json rest = app::stageResultJson(stage(0, StageEnd::Jammed));
  EXPECT_EQ(rest.at("end"), "at_rest");
  EXPECT_FALSE(rest.at("jammed").get<bool>());
  EXPECT_TRUE(rest.at("at_rest").get<bool>());
  const io::Json jam = app::stageResultJson(stage(-1, StageEnd::Jammed));
  EXPECT_EQ(jam.at("end"), "jammed");
  EXPECT_TRUE(jam.at("jammed").get<bool>());
  EXPECT_FALSE(jam.at("at_rest").get<bool>());
  // Checkpoints hold finished stages in this form: both read back as the protocol's stop.
  EXPECT_EQ(app::stageResultFromJson(rest).end, StageEnd::Jammed);
  EXPECT_EQ(stageOutcome(app::stageResultFromJson(rest)), StageOutcome::AtRest);
  EXPECT_EQ(stageOutcome(app::stageResultFromJson(jam)), StageOutcome::Jammed);
}

// The default programme at N = 64, phi = 0.82: +1 and -1 jam, 0 comes to rest.
TEST(StageOutcome, TheReversalProgrammeEndsAtRest) {
  testing::UserCaseRun user({"system.area_fraction=0.82"});
  const ProtocolResult r = user.run();
  ASSERT_EQ(r.stages.size(), 3u);
  EXPECT_EQ(stageOutcome(r.stages[0]), StageOutcome::Jammed);
  EXPECT_EQ(stageOutcome(r.stages[1]), StageOutcome::Jammed);
  EXPECT_EQ(stageOutcome(r.stages[2]), StageOutcome::AtRest);
  EXPECT_EQ(app::stageResultJson(r.stages[2]).at("end"), "at_rest");
}

}  // namespace
}  // namespace shearjam
