// Faults of the files a run reads back or writes: a corrupted, truncated or foreign checkpoint,
// an out-of-range stage, a checkpoint of another format version (each refused on --resume with
// exit 2 and the reason), and a full disk (the run fails with a clear error, exit 1, and the last
// complete outputs stay whole).
#include <gtest/gtest.h>

#include <sys/resource.h>

#include <functional>

#include "CliHarness.hpp"
#include "shearjam/io/Json.hpp"
#include "shearjam/io/TsvTable.hpp"
#include "shearjam/run/Checkpoint.hpp"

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
  // An edited checkpoint signed again, as a writer with a bug would leave it: what the value
  // checks (not the checksum) must refuse.
  void writeSigned(const fs::path& dir, const io::Json& k) { writeFile(dir / "checkpoint.json", app::signedCheckpointText(k)); }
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
  writeSigned(d, k);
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
    writeSigned(d, k);
    expectResumeRefused(d, {"stage " + std::to_string(stage) + " is not in [0, 3]"});
  }
}

TEST_F(CheckpointFaults, ShortStateIsRefused) {
  const fs::path d = killedRun("short");
  io::Json k = checkpointOf(d);
  k["particles"].erase(k["particles"].size() - 1);
  writeSigned(d, k);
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
  writeSigned(d, k);
  expectResumeRefused(d, {"format version 1", "version " + std::to_string(app::kCheckpointVersion)});
  writeFile(d / "checkpoint.json", R"({"stage": 0, "particles": []})");
  expectResumeRefused(d, {"not a shearjam checkpoint"});
}

// Any change of the text after it was written, here one digit of the time, is refused by the
// checkpoint's own checksum, whatever the value it makes.
TEST_F(CheckpointFaults, AnEditedCheckpointFailsItsChecksum) {
  const fs::path d = killedRun("edited");
  std::string text = readFile(d / "checkpoint.json");
  const std::size_t at = text.find("\"time\":") + 8;
  text[at] = text[at] == '1' ? '2' : '1';
  writeFile(d / "checkpoint.json", text);
  expectResumeRefused(d, {"checksum", "does not match its content"});
  // Without its checksum member (cut off, or a checkpoint of an older writer).
  io::Json k = checkpointOf(killedRun("unsigned"));
  k.erase("checksum");
  writeFile(d / "checkpoint.json", k.dump());
  expectResumeRefused(d, {"no \"checksum\" member"});
}

// Values a run cannot hold, even when signed: fractional integers, times out of order,
// counters out of order, a spring taken off a contact or given twice.
TEST_F(CheckpointFaults, ValuesARunCannotHoldAreRefused) {
  const fs::path d = killedRun("values");
  const io::Json good = checkpointOf(d);
  const auto refusedWith = [&](const std::function<void(io::Json&)>& edit, const std::vector<std::string>& fragments) {
    io::Json k = good;
    edit(k);
    writeSigned(d, k);
    expectResumeRefused(d, fragments);
  };
  refusedWith([](io::Json& k) { k["stage"] = 0.5; }, {"\"stage\" is 0.5, not a whole number"});
  refusedWith([](io::Json& k) { k["steps"] = 200.0; }, {"\"steps\" is 200.0, not a whole number"});
  refusedWith([](io::Json& k) { k["solver"]["rhs_evals"] = 12.25; }, {"rhs_evals", "not a whole number"});
  refusedWith([](io::Json& k) { k["time"] = -1; }, {"times out of order"});
  refusedWith([](io::Json& k) { k["stage_start_time"] = k["time"].get<double>() * 2; }, {"times out of order"});
  refusedWith([](io::Json& k) { k["stage_steps"] = k["steps"].get<long>() + 1; }, {"exceeds the run's steps"});
  refusedWith([](io::Json& k) { k["springs"][0][3] = 2; }, {"0 (stick) or 1 (slide)"});
  refusedWith([](io::Json& k) { k["springs"][0][1] = k["springs"][0][0]; }, {"which are not a pair i < j"});
  refusedWith([](io::Json& k) { k["springs"].push_back(k["springs"][0]); }, {"two springs for particles"});
  // Every spring taken away: the contacts of the configuration have none.
  refusedWith([](io::Json& k) { k["springs"] = io::Json::array(); }, {"are in contact", "holds no spring"});
  // The recorder's counts against the files they vouch for.
  refusedWith([](io::Json& k) { k["recorder"]["timeseries_rows"] = k["recorder"]["timeseries_rows"].get<long>() - 1; },
              {"timeseries.tsv", "has other first"});
  refusedWith([](io::Json& k) { k["recorder"]["snapshots"] = 1; }, {"1 snapshots but 0 snapshot files"});
}

// The files a checkpoint vouches for are checked before any work: a damaged, shortened or
// missing earlier snapshot, or a changed row of the time series, is named at once.
TEST_F(CheckpointFaults, DamagedFilesTheCheckpointVouchesForAreRefusedBeforeAnyWork) {
  const std::string run = "run " + kCase + "--set output.snapshot_strain=0.002 --raise-after-steps 250:KILL --out ";
  ASSERT_EQ(shearjam(run + "snaps").status, 137);
  ASSERT_GE(checkpointOf(path("snaps"))["recorder"]["snapshots"].get<int>(), 2) << "the case writes too few snapshots";
  const io::Json k = checkpointOf(path("snaps"));
  const std::string first = k["recorder"]["snapshot_files"][0][0], contacts = k["recorder"]["snapshot_files"][3][0];
  const auto copy = [&](const std::string& name) {
    fs::copy(path("snaps"), path(name), fs::copy_options::recursive);
    return path(name);
  };
  fs::path d = copy("damaged");
  std::string text = readFile(d / first);
  text[text.size() / 2] ^= 1;
  writeFile(d / first, text);
  expectResumeRefused(d, {first, "has another content"});
  d = copy("short");
  text = readFile(d / contacts);
  writeFile(d / contacts, text.substr(0, text.size() - 1));
  expectResumeRefused(d, {contacts, "bytes long"});
  d = copy("gap");
  fs::remove(d / first);
  expectResumeRefused(d, {first, "is missing"});
  d = copy("row");
  text = readFile(d / "timeseries.tsv");
  const std::size_t secondRow = text.find('\n', text.find('\n') + 1) + 1;
  text[secondRow] = text[secondRow] == '1' ? '2' : '1';
  writeFile(d / "timeseries.tsv", text);
  expectResumeRefused(d, {"timeseries.tsv", "has other first"});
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
