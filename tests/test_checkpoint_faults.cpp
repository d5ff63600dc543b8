// Faults of the files a run reads back or writes: a corrupted, truncated or foreign checkpoint,
// an out-of-range stage, a checkpoint of another format version (each refused on --resume with
// exit 2 and the reason), and a full disk (the run fails with a clear error, exit 1, and the last
// complete outputs stay whole).
#include <gtest/gtest.h>

#include <sys/resource.h>

#include "CliHarness.hpp"
#include "shearjam/app/Checkpoint.hpp"
#include "shearjam/io/Json.hpp"
#include "shearjam/io/TsvTable.hpp"

namespace shearjam {
namespace {

using namespace shearjam::testing;

const std::string kCase =
    "--quiet --set system.particles=32 --set system.area_fraction=0.76 --set output.checkpoint_steps=100 ";

class CheckpointFaults : public Cli {
 protected:
  // A run killed after 250 steps (its checkpoint is at step 200), copied to `name`.
  fs::path killedRun(const std::string& name) {
    if (!fs::exists(path("killed"))) {
      const Outcome o = shearjam("run " + kCase + "--raise-after-steps 250:KILL --out killed");
      EXPECT_EQ(o.status, 137) << o.err;
    }
    fs::copy(path("killed"), path(name), fs::copy_options::recursive);
    return path(name);
  }
  io::Json checkpointOf(const fs::path& dir) { return io::parseJson(readFile(dir / "checkpoint.json")); }
  void expectResumeRefused(const fs::path& dir, const std::vector<std::string>& fragments) {
    SCOPED_TRACE(dir.filename().string());
    const std::string before = readFile(dir / "timeseries.tsv");
    const Outcome o = shearjam("run --quiet --resume " + dir.filename().string());
    EXPECT_EQ(o.status, 2) << o.err;
    EXPECT_NE(o.err.find("checkpoint.json"), std::string::npos) << o.err;
    for (const std::string& f : fragments) EXPECT_NE(o.err.find(f), std::string::npos) << "no \"" << f << "\" in " << o.err;
    EXPECT_EQ(readFile(dir / "timeseries.tsv"), before) << "a refused resume changed the run";
    EXPECT_FALSE(fs::exists(dir / "summary.json"));
  }
};

TEST_F(CheckpointFaults, TruncatedCheckpointIsRefused) {
  const fs::path d = killedRun("truncated");
  const std::string text = readFile(d / "checkpoint.json");
  writeFile(d / "checkpoint.json", text.substr(0, text.size() / 2));
  expectResumeRefused(d, {"not valid JSON"});
}

TEST_F(CheckpointFaults, CorruptedValuesAreRefused) {
  const fs::path d = killedRun("corrupt");
  io::Json k = checkpointOf(d);
  k["particles"][5] = "x";
  writeFile(d / "checkpoint.json", k.dump());
  expectResumeRefused(d, {"/particles/5", "number"});
  // A number beyond the range of double cannot stand for a state: the parser refuses it.
  const std::string text = checkpointOf(killedRun("overflow")).dump();
  const std::size_t at = text.find("\"time\":");
  writeFile(path("overflow") / "checkpoint.json", std::string(text).replace(at, text.find(',', at) - at, "\"time\":1e999"));
  expectResumeRefused(path("overflow"), {"not valid JSON", "number overflow"});
}

TEST_F(CheckpointFaults, StageOutOfRangeIsRefused) {
  for (int stage : {-1, 7}) {
    const fs::path d = killedRun("stage" + std::to_string(stage + 1));
    io::Json k = checkpointOf(d);
    k["stage"] = stage;
    writeFile(d / "checkpoint.json", k.dump());
    expectResumeRefused(d, {"stage " + std::to_string(stage) + " is not in [0, 3]"});
  }
}

TEST_F(CheckpointFaults, ShortStateIsRefused) {
  const fs::path d = killedRun("short");
  io::Json k = checkpointOf(d);
  k["particles"].erase(k["particles"].size() - 1);
  writeFile(d / "checkpoint.json", k.dump());
  expectResumeRefused(d, {"95 particle values, expected 3 N = 96"});
}

TEST_F(CheckpointFaults, ForeignCheckpointIsRefused) {
  // Another case (another seed) with the same particle count.
  ASSERT_EQ(shearjam("run " + kCase + "--set system.seed=7 --raise-after-steps 150:KILL --out other").status, 137);
  const fs::path d = killedRun("foreign");
  fs::copy_file(path("other") / "checkpoint.json", d / "checkpoint.json", fs::copy_options::overwrite_existing);
  expectResumeRefused(d, {"belongs to another run"});
}

TEST_F(CheckpointFaults, OtherFormatVersionIsRefused) {
  const fs::path d = killedRun("version");
  io::Json k = checkpointOf(d);
  k["version"] = 1;
  writeFile(d / "checkpoint.json", k.dump());
  expectResumeRefused(d, {"format version 1", "version " + std::to_string(app::kCheckpointVersion)});
  writeFile(d / "checkpoint.json", R"({"stage": 0, "particles": []})");
  expectResumeRefused(d, {"not a shearjam checkpoint"});
}

// A file-size limit stands for a full disk: the write that crosses it fails (EFBIG), the run
// stops with exit 1 naming the file, and what was written before stays complete.
TEST_F(Cli, FullDiskFailsClearlyAndKeepsTheLastCompleteOutputs) {
  // 12 kB: room for run.json, initial.conf and the checkpoints (6 kB), not for the whole time series (22 kB).
  const pid_t pid = ::fork();
  if (pid == 0) {
    const rlimit limit{12000, 12000};
    ::setrlimit(RLIMIT_FSIZE, &limit);
    const std::string command = "cd " + quoted(dir_.string()) + " && exec " + quoted(SHEARJAM_BINARY) + " run " +
                                kCase + "--out full 2>err.txt";
    ::execl("/bin/sh", "sh", "-c", command.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  const int raw = finish(pid);
  ASSERT_TRUE(WIFEXITED(raw)) << raw;
  EXPECT_EQ(WEXITSTATUS(raw), 1);
  const std::string err = readFile(path("err.txt"));
  EXPECT_NE(err.find("full/"), std::string::npos) << err;
  EXPECT_NE(err.find("File too large"), std::string::npos) << err;
  EXPECT_NO_THROW(io::parseJson(readFile(path("full") / "checkpoint.json")));
  EXPECT_NO_THROW(io::parseJson(readFile(path("full") / "run.json")));
  EXPECT_NO_THROW(io::readTsv(path("full") / "timeseries.tsv"));
  for (const auto& e : fs::recursive_directory_iterator(path("full")))
    EXPECT_NE(e.path().filename().string()[0], '.') << "temporary left behind: " << e.path();
}

}  // namespace
}  // namespace shearjam
