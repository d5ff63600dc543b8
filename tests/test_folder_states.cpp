// Every state a kill or a full disk can leave a run folder in is resumable or restartable without
// --overwrite (README "What survives which fault"): run.json is written last of a run's first
// files, so a folder with run.json resumes and one without it is no run yet and `run` starts it
// afresh; temporaries of writes cut short are removed by the next run or resume.
#include <gtest/gtest.h>

#include <sys/resource.h>

#include "CliHarness.hpp"
#include "shearjam/io/Json.hpp"

namespace shearjam {
namespace {

using namespace shearjam::testing;

const std::string kRun = "run --quiet --set system.particles=16 --set system.area_fraction=0.76 "
                         "--set protocol.stage=1 --set protocol.max_strain=0.002 --set output.checkpoint_steps=20";

bool finishedRun(const fs::path& dir) {
  if (!fs::exists(dir / "summary.json")) return false;
  return !io::parseJson(readFile(dir / "summary.json")).value("interrupted", false);
}

std::vector<std::string> temporariesIn(const fs::path& dir) {
  std::vector<std::string> found;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.path().filename().string().find(".tmp.") != std::string::npos) found.push_back(e.path().string());
  return found;
}

TEST_F(Cli, AFolderWithoutRunJsonIsStartedAfresh) {
  fs::create_directories(path("early") / "snapshots");
  writeFile(path("early") / "initial.conf", "half a configuration");
  writeFile(path("early") / "checkpoint.json", "{}");
  writeFile(path("early") / ".run.json.tmp.12345.0", "{\"case\":");
  writeFile(path("early") / "notes.txt", "mine");
  const Outcome o = shearjam(kRun + " --out early");
  ASSERT_EQ(o.status, 0) << o.err;
  EXPECT_TRUE(finishedRun(path("early")));
  EXPECT_TRUE(temporariesIn(path("early")).empty());
  EXPECT_EQ(readFile(path("early") / "notes.txt"), "mine");
  // --resume on such a folder says how to go on.
  fs::create_directories(path("none"));
  writeFile(path("none") / "initial.conf", "x");
  const Outcome r = shearjam("run --quiet --resume none");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("no run.json"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("start it again with shearjam run"), std::string::npos) << r.err;
}

// Killed a few milliseconds after the start, at many points of the first writes: whatever is
// left, `run --resume` (with run.json) or the same `run` (without) finishes it.
TEST_F(Cli, AKillAtAnyPointOfTheStartLeavesAFolderThatGoesOn) {
  for (int delay : {0, 1, 2, 4, 8, 15, 30, 60}) {
    SCOPED_TRACE("killed after " + std::to_string(delay) + " ms");
    const std::string dir = "k" + std::to_string(delay);
    const pid_t pid = start(kRun + " --out " + dir);
    std::this_thread::sleep_for(std::chrono::milliseconds(delay));
    ::kill(pid, SIGKILL);
    finish(pid);
    const bool resumable = fs::exists(path(dir) / "run.json");
    const Outcome o = shearjam(resumable ? "run --quiet --resume " + dir : kRun + " --out " + dir);
    EXPECT_EQ(o.status, 0) << (resumable ? "resume: " : "run: ") << o.err;
    EXPECT_TRUE(finishedRun(path(dir)));
  }
}

TEST_F(Cli, StaleTemporariesAreRemovedOnResume) {
  const std::string longer = "run --quiet --set system.particles=16 --set system.area_fraction=0.76 "
                             "--set protocol.stage=1 --set output.checkpoint_steps=20";
  ASSERT_EQ(shearjam(longer + " --raise-after-steps 30:KILL --out stale").status, 137);
  fs::create_directories(path("stale") / "snapshots");
  writeFile(path("stale") / ".timeseries.tsv.tmp.99999.3", "time\tstr");
  writeFile(path("stale") / ".checkpoint.json.tmp.99999.4", "{\"format");
  writeFile(path("stale") / "snapshots" / ".0000_strain.xyz.tmp.99999.5", "16\n");
  const Outcome o = shearjam("run --quiet --resume stale");
  ASSERT_EQ(o.status, 0) << o.err;
  EXPECT_TRUE(temporariesIn(path("stale")).empty());
}

// A disk that fills up during the first writes (a file-size limit stands for it): the next run
// with room, without --overwrite, starts or continues the run.
TEST_F(Cli, ADiskFullAtTheStartLeavesAFolderThatGoesOn) {
  // 100 bytes: not even initial.conf (910 bytes); 1500: not the first checkpoint; 2200: not
  // run.json or the first snapshot.
  for (const rlim_t limit : {rlim_t{100}, rlim_t{1500}, rlim_t{2200}}) {
    SCOPED_TRACE("limit " + std::to_string(limit));
    const std::string dir = "full" + std::to_string(limit);
    const pid_t pid = ::fork();
    if (pid == 0) {
      const rlimit l{limit, limit};
      ::setrlimit(RLIMIT_FSIZE, &l);
      const std::string command = "cd " + quoted(dir_.string()) + " && exec " + quoted(SHEARJAM_BINARY) + " " + kRun +
                                  " --out " + dir + " 2>/dev/null";
      ::execl("/bin/sh", "sh", "-c", command.c_str(), static_cast<char*>(nullptr));
      ::_exit(127);
    }
    const int raw = finish(pid);
    ASSERT_TRUE(WIFEXITED(raw));
    EXPECT_EQ(WEXITSTATUS(raw), 1);
    const bool resumable = fs::exists(path(dir) / "run.json");
    const Outcome o = shearjam(resumable ? "run --quiet --resume " + dir : kRun + " --out " + dir);
    EXPECT_EQ(o.status, 0) << o.err;
    EXPECT_TRUE(finishedRun(path(dir)));
  }
}

}  // namespace
}  // namespace shearjam
