// What a run survives (README "Outputs"): SIGKILL, SIGINT and SIGTERM at several points followed
// by --resume give byte for byte the files of a run that never stopped; a second signal a second or
// more after the first stops the run at once without breaking a file, a repeat within a second is
// the same request as the first;
// one run per folder; resuming a finished run changes nothing.
#include <gtest/gtest.h>

#include <algorithm>
#include <map>

#include "CliHarness.hpp"
#include "shearjam/io/Json.hpp"
#include "shearjam/io/TsvTable.hpp"

namespace shearjam {
namespace {

using namespace shearjam::testing;

// 32 discs through the three reversal stages: 1767 steps (stages end at steps 885, 1591 and 1767),
// checkpoints every 200.
const std::string kCase =
    "--quiet --set system.particles=32 --set system.area_fraction=0.76 --set output.checkpoint_steps=200 "
    "--set output.snapshot_strain=0.01";

// summary.json without what depends on the machine (wall time and memory).
std::string summaryResults(const fs::path& dir) {
  io::Json s = io::parseJson(readFile(dir / "summary.json"), "summary.json");
  s.erase("wall_seconds");
  s.erase("peak_rss_mb");
  return s.dump(1);
}

std::map<std::string, std::string> snapshots(const fs::path& dir) {
  std::map<std::string, std::string> files;
  for (const auto& e : fs::directory_iterator(dir / "snapshots")) files[e.path().filename().string()] = readFile(e.path());
  return files;
}

void expectSameResults(const fs::path& whole, const fs::path& resumed) {
  EXPECT_EQ(summaryResults(resumed), summaryResults(whole));
  EXPECT_TRUE(readFile(resumed / "timeseries.tsv") == readFile(whole / "timeseries.tsv")) << "timeseries.tsv differs";
  EXPECT_TRUE(snapshots(resumed) == snapshots(whole)) << "snapshots differ";
  EXPECT_EQ(readFile(resumed / "final.conf"), readFile(whole / "final.conf"));
}

// The step counts of the uninterrupted run's stages, so that the cuts fall inside the stages
// whatever the defaults make of the case.
std::vector<long> stageSteps(const fs::path& dir) {
  const io::Json stages = io::parseJson(readFile(dir / "summary.json")).at("stages");
  std::vector<long> steps;
  for (std::size_t k = 0; k < stages.size(); ++k) steps.push_back(stages.at(k).at("steps").get<long>());
  return steps;
}

TEST_F(Cli, KilledOrStoppedRunsResumeToTheBitwiseSameResults) {
  ASSERT_EQ(shearjam("run " + kCase + " --out whole").status, 0);
  const std::vector<long> steps = stageSteps(path("whole"));
  ASSERT_EQ(steps.size(), 3u);
  ASSERT_GT(steps[0], 400) << "stage 0 must outlast the first periodic checkpoint (200 steps) by far";
  ASSERT_GT(steps[2], 10);
  // Before the first periodic checkpoint, inside stage 0, inside stage 1 (SIGINT), stage 2 (SIGTERM).
  // (The shell reports a process killed by SIGKILL as 137.)
  const long inStage1 = steps[0] + steps[1] / 2, inStage2 = steps[0] + steps[1] + steps[2] / 2;
  const std::vector<std::pair<std::string, int>> cuts{{"1:KILL", 137},
                                                      {"300:KILL", 137},
                                                      {std::to_string(inStage1) + ":INT", 130},
                                                      {std::to_string(inStage2) + ":TERM", 143}};
  for (const auto& [cut, status] : cuts) {
    SCOPED_TRACE(cut);
    const std::string dir = "cut" + cut.substr(0, cut.find(':'));
    const Outcome stopped = shearjam("run " + kCase + " --raise-after-steps " + cut + " --out " + dir);
    EXPECT_EQ(stopped.status, status) << stopped.err;
    if (status != 137) {
      // A stop by a signal: one line, a summary with the interrupted stage marked.
      EXPECT_NE(stopped.err.find("--resume " + dir), std::string::npos) << stopped.err;
      EXPECT_EQ(std::count(stopped.err.begin(), stopped.err.end(), '\n'), 1) << stopped.err;
      const io::Json s = io::parseJson(readFile(path(dir) / "summary.json"));
      EXPECT_TRUE(s.at("interrupted").get<bool>());
      EXPECT_EQ(s.at("stages").back().at("end"), "interrupted");
      EXPECT_EQ(s.at("stages").size(), status == 130 ? 2u : 3u);
    } else {
      EXPECT_FALSE(fs::exists(path(dir) / "summary.json"));
    }
    const Outcome resumed = shearjam("run --quiet --resume " + dir);
    ASSERT_EQ(resumed.status, 0) << resumed.err;
    expectSameResults(path("whole"), path(dir));
  }
  // Stopped twice, resumed twice.
  ASSERT_EQ(shearjam("run " + kCase + " --raise-after-steps 300:KILL --out again").status, 137);
  ASSERT_EQ(shearjam("run --quiet --resume again --raise-after-steps " + std::to_string(inStage1) + ":INT").status, 130);
  ASSERT_EQ(shearjam("run --quiet --resume again").status, 0);
  expectSameResults(path("whole"), path("again"));
}

// With located contact events (rtol below 2e-5: contact_events = auto locates them) the held
// contact phases are those of the gaps at the last accepted state, so a checkpoint needs nothing
// more and a killed run resumes to the same files, per-stage event counts included.
TEST_F(Cli, RunsWithLocatedContactEventsResumeToTheBitwiseSameResults) {
  const std::string located = kCase + " --set integrator.rtol=1e-6 --set protocol.max_strain=0.1";
  ASSERT_EQ(shearjam("run " + located + " --out whole").status, 0);
  const io::Json s = io::parseJson(readFile(path("whole") / "summary.json"));
  ASSERT_GT(s.at("stages").at(0).at("work").at("located_events").get<long>(), 0) << "no event was located";
  const std::vector<long> steps = stageSteps(path("whole"));
  ASSERT_GT(steps.at(1), 20);
  // Inside stage 1, after stage 0's located events.
  const std::string cut = std::to_string(steps[0] + steps[1] / 2) + ":KILL";
  ASSERT_EQ(shearjam("run " + located + " --raise-after-steps " + cut + " --out cut").status, 137);
  const Outcome resumed = shearjam("run --quiet --resume cut");
  ASSERT_EQ(resumed.status, 0) << resumed.err;
  expectSameResults(path("whole"), path("cut"));
}

// Two signals in a row are one request (StopSignals.hpp): a graceful stop, every file whole.
TEST_F(Cli, RepeatedSignalIsOneStopAndLeavesEveryFileWhole) {
  ASSERT_EQ(shearjam("run " + kCase + " --out whole").status, 0);
  const pid_t pid = start("run " + kCase + " --out twice");
  // Wait for the first periodic checkpoint, then two signals in a row.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (std::chrono::steady_clock::now() < deadline) {
    if (readFile(path("twice") / "checkpoint.json").find("\"steps\":200") != std::string::npos) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  ::kill(pid, SIGINT);
  ::kill(pid, SIGINT);
  const int status = finish(pid);
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 130) << status;
  // Every file is complete (written atomically), and the run resumes to the uninterrupted result.
  EXPECT_NO_THROW(io::parseJson(readFile(path("twice") / "checkpoint.json")));
  EXPECT_NO_THROW(io::parseJson(readFile(path("twice") / "run.json")));
  EXPECT_NO_THROW(io::readTsv(path("twice") / "timeseries.tsv"));
  const Outcome resumed = shearjam("run --quiet --resume twice");
  ASSERT_EQ(resumed.status, 0) << resumed.err;
  expectSameResults(path("whole"), path("twice"));
}

// A second Ctrl-C more than a second after the first is not a repeat: it ends the run at once (killed
// by SIGINT, not the graceful exit 130 with an interrupted summary that the first alone gives, as
// the run at 250:INT shows), and every file is still whole: the run resumes to the uninterrupted result.
TEST_F(Cli, ALateSecondSignalEndsTheRunAtOnceAndLeavesEveryFileWhole) {
  ASSERT_EQ(shearjam("run " + kCase + " --out whole").status, 0);
  const int graceful = finish(start("run " + kCase + " --raise-after-steps 250:INT --out once"));
  ASSERT_TRUE(WIFEXITED(graceful) && WEXITSTATUS(graceful) == 130) << graceful;
  ASSERT_TRUE(fs::exists(path("once") / "summary.json")) << "the graceful stop writes an interrupted summary";

  const int status = finish(start("run " + kCase + " --raise-after-steps 250:INTlate --out late"));
  ASSERT_TRUE(WIFSIGNALED(status)) << "the run was not ended at once: wait status " << status;
  EXPECT_EQ(WTERMSIG(status), SIGINT);
  EXPECT_FALSE(fs::exists(path("late") / "summary.json")) << "the run stopped normally after the first signal";
  EXPECT_NO_THROW(io::parseJson(readFile(path("late") / "checkpoint.json")));
  EXPECT_NO_THROW(io::parseJson(readFile(path("late") / "run.json")));
  EXPECT_NO_THROW(io::readTsv(path("late") / "timeseries.tsv"));
  const Outcome resumed = shearjam("run --quiet --resume late");
  ASSERT_EQ(resumed.status, 0) << resumed.err;
  expectSameResults(path("whole"), path("late"));
}

TEST_F(Cli, ResumingAFinishedRunChangesNothing) {
  ASSERT_EQ(shearjam("run " + kCase + " --set protocol.stage=1 --out done").status, 0);
  std::map<std::string, std::string> before;
  for (const auto& e : fs::recursive_directory_iterator(path("done")))
    if (e.is_regular_file()) before[e.path().string()] = readFile(e.path());
  const Outcome o = shearjam("run --resume done");
  EXPECT_EQ(o.status, 0) << o.err;
  EXPECT_NE(o.err.find("finished"), std::string::npos) << o.err;
  std::map<std::string, std::string> after;
  for (const auto& e : fs::recursive_directory_iterator(path("done")))
    if (e.is_regular_file()) after[e.path().string()] = readFile(e.path());
  EXPECT_TRUE(before == after);
}

TEST_F(Cli, AFolderHoldsOneRun) {
  const std::string shortRun = "run --quiet --set system.particles=16 --set protocol.stage=1 --set protocol.max_strain=0.002 ";
  ASSERT_EQ(shearjam(shortRun + "--out r").status, 0);
  const std::string summary = readFile(path("r") / "summary.json");
  // A second run into it is refused, saying what is there and how to go on; nothing is touched.
  Outcome o = shearjam(shortRun + "--set system.seed=2 --out r");
  EXPECT_EQ(o.status, 2);
  for (const char* f : {"holds a run", "run.json", "--resume r", "--overwrite"})
    EXPECT_NE(o.err.find(f), std::string::npos) << f << " not in " << o.err;
  EXPECT_EQ(readFile(path("r") / "summary.json"), summary);
  // A refused --overwrite (bad input) leaves the old run alone too.
  o = shearjam(shortRun + "--set system.particles=many --overwrite --out r");
  EXPECT_EQ(o.status, 2);
  EXPECT_EQ(readFile(path("r") / "summary.json"), summary);
  // --overwrite removes the old run's files (a stale failure and snapshot here), and only those.
  writeFile(path("r") / "failure.json", "{}");
  writeFile(path("r") / "snapshots" / "9999_stale.xyz", "stale");
  writeFile(path("r") / "notes.txt", "mine");
  o = shearjam(shortRun + "--set system.seed=2 --overwrite --out r");
  ASSERT_EQ(o.status, 0) << o.err;
  EXPECT_FALSE(fs::exists(path("r") / "failure.json"));
  EXPECT_FALSE(fs::exists(path("r") / "snapshots" / "9999_stale.xyz"));
  EXPECT_EQ(readFile(path("r") / "notes.txt"), "mine");
  EXPECT_NE(readFile(path("r") / "summary.json"), summary);
  // Which folder was meant?
  o = shearjam(shortRun + "--out a --out b");
  EXPECT_EQ(o.status, 2);
  EXPECT_NE(o.err.find("--out given twice"), std::string::npos) << o.err;
}

}  // namespace
}  // namespace shearjam
