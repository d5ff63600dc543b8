// shearjam sweep: the shipped smoke sweep expands into four runs, runs them on two workers and
// aggregates one row per run and stage; a second call runs nothing, also when an earlier version
// wrote its cases; a run removed (as if the
// sweep had been interrupted before it) is the only one run again; a sweep stopped by Ctrl-C
// resumes its interrupted runs; bad sweep files are refused naming the file, [sweep] and the
// offending run before any work.
#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <thread>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "shearjam/io/Json.hpp"
#include "shearjam/io/NumberText.hpp"

namespace {

namespace fs = std::filesystem;

fs::path sourceDir() { return fs::path(SHEARJAM_REFERENCE_DIR).parent_path().parent_path(); }

std::string readFile(const fs::path& p) {
  std::ifstream in(p);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<std::vector<std::string>> readTable(const fs::path& p) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(readFile(p));
  for (std::string line; std::getline(in, line);) {
    // Every tab separates two cells, a trailing one too (an empty last column).
    std::vector<std::string> cells;
    for (std::size_t start = 0;;) {
      const std::size_t tab = line.find('\t', start);
      cells.push_back(line.substr(start, tab == std::string::npos ? std::string::npos : tab - start));
      if (tab == std::string::npos) break;
      start = tab + 1;
    }
    rows.push_back(cells);
  }
  return rows;
}

class Sweep : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("shearjam_sweep_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) +
                                        "_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override {
    if (!HasFailure()) fs::remove_all(dir_);
  }
  // Exit status; stderr into err_.
  int shearjam(const std::string& args) {
    const fs::path err = dir_ / "stderr.txt";
    const int raw = std::system(("cd '" + dir_.string() + "' && '" SHEARJAM_BINARY "' " + args + " >/dev/null 2>'" +
                                 err.string() + "'").c_str());
    err_ = readFile(err);
    return raw != -1 && WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  }
  fs::path dir_;
  std::string err_;
};

TEST_F(Sweep, SmokeSweepRunsResumesAndAggregates) {
  const std::string smoke = (sourceDir() / "cases" / "sweep_smoke.ini").string();
  ASSERT_EQ(shearjam("sweep '" + smoke + "' --out out --jobs 2"), 0) << err_;
  EXPECT_NE(err_.find("4 runs, 4 to run with 2 workers"), std::string::npos) << err_;
  const auto table = readTable(dir_ / "out" / "sweep.tsv");
  ASSERT_EQ(table.size(), 5u) << "a header and one row per run and stage (one stage each)";
  const auto& header = table[0];
  const auto column = [&](const std::string& name) {
    const auto it = std::find(header.begin(), header.end(), name);
    EXPECT_NE(it, header.end()) << "no column " << name;
    return static_cast<std::size_t>(it - header.begin());
  };
  std::set<std::string> combinations;
  for (std::size_t r = 1; r < table.size(); ++r) {
    ASSERT_EQ(table[r].size(), header.size()) << "row " << r;
    EXPECT_EQ(table[r][column("status")], "done");
    EXPECT_EQ(table[r][column("particles")], "32");
    combinations.insert(table[r][column("area_fraction")] + "/" + table[r][column("friction")]);
    // The row is the run's summary.
    const fs::path summary = dir_ / "out" / "runs" / table[r][column("name")] / "summary.json";
    const shearjam::io::Json s = shearjam::io::parseJson(readFile(summary)).at("stages")[0];
    EXPECT_EQ(std::stod(table[r][column("strain")]), std::stod(shearjam::io::formatReal(s.at("strain").get<double>(), 10)));
    EXPECT_EQ(table[r][column("jammed")], s.at("jammed").get<bool>() ? "1" : "0");
    EXPECT_FALSE(table[r][column("Z_time_average")].empty());
  }
  EXPECT_EQ(combinations, (std::set<std::string>{"0.78/inf", "0.78/0.5", "0.82/inf", "0.82/0.5"}));

  // Again: nothing to run, results untouched.
  const fs::path one = dir_ / "out" / "runs" / table[1][column("name")];
  const std::string before = readFile(one / "summary.json");
  ASSERT_EQ(shearjam("sweep '" + smoke + "' --out out --jobs 2"), 0) << err_;
  EXPECT_NE(err_.find("4 runs, 0 to run"), std::string::npos) << err_;
  EXPECT_EQ(readFile(one / "summary.json"), before);

  // A run that never finished is run again, alone, and the table is whole again.
  fs::remove_all(dir_ / "out" / "runs" / table[2][column("name")]);
  ASSERT_EQ(shearjam("sweep --aggregate --out out"), 0) << err_;
  EXPECT_NE(err_.find("3 runs done, 0 failed, 0 interrupted, 1 missing"), std::string::npos) << err_;
  ASSERT_EQ(shearjam("sweep '" + smoke + "' --out out --jobs 2"), 0) << err_;
  EXPECT_NE(err_.find("4 runs, 1 to run"), std::string::npos) << err_;
  EXPECT_EQ(readTable(dir_ / "out" / "sweep.tsv"), table);

  // A case written by an earlier version, which did not have some key yet (its default then is
  // what the run used), is the same case; a changed value is not.
  const fs::path caseFile = dir_ / "out" / "cases" / (table[1][column("name")] + ".ini");
  std::string text = readFile(caseFile);
  const std::size_t line = text.find("max_stage_time =");
  ASSERT_NE(line, std::string::npos);
  text.erase(line, text.find('\n', line) - line + 1);
  std::ofstream(caseFile) << text;
  ASSERT_EQ(shearjam("sweep '" + smoke + "' --out out --jobs 2"), 0) << err_;
  EXPECT_NE(err_.find("4 runs, 0 to run"), std::string::npos) << err_;
  std::ofstream(caseFile) << text.replace(text.find("particles = 32"), 14, "particles = 33");
  EXPECT_EQ(shearjam("sweep '" + smoke + "' --out out --jobs 2"), 2);
  EXPECT_NE(err_.find("has results for another case"), std::string::npos) << err_;
}

// Ctrl-C reaches the sweep and its workers (one process group): the worker's run writes a summary
// marked interrupted and keeps its checkpoint. That run is not finished: the next call resumes it.
TEST_F(Sweep, RunsInterruptedByCtrlCAreResumedNotSkipped) {
  std::ofstream(dir_ / "one.ini") << "[sweep]\nparticles = 96\narea_fraction = 0.77\nset = protocol.stage=1\n"
                                     "set = protocol.max_strain=0.6\nset = output.checkpoint_steps=5\n";
  const fs::path run = dir_ / "out" / "runs" / "N96_phi0.77_muinf_seed1";
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    setpgid(0, 0);  // a process group of its own, as a shell gives a foreground job
    if (chdir(dir_.c_str()) == 0) {
      std::freopen("/dev/null", "w", stderr);
      execl(SHEARJAM_BINARY, SHEARJAM_BINARY, "sweep", "one.ini", "--out", "out", static_cast<char*>(nullptr));
    }
    _exit(127);
  }
  setpgid(pid, pid);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::minutes(5);
  // The time series appears with the first periodic checkpoint, once the run integrates and its
  // signal handlers are in place (the checkpoint of the initial state comes before them).
  while (!fs::exists(run / "timeseries.tsv") && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  ASSERT_TRUE(fs::exists(run / "timeseries.tsv")) << "no periodic checkpoint within 5 minutes";
  kill(-pid, SIGINT);
  int status = 0;
  waitpid(pid, &status, 0);
  // The sweep itself stops gracefully too: its workers are waited for and sweep.tsv says where
  // each run stands.
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 130) << status;
  ASSERT_TRUE(fs::exists(dir_ / "out" / "sweep.tsv"));
  EXPECT_EQ(readTable(dir_ / "out" / "sweep.tsv")[1][6], "interrupted");
  while (!fs::exists(run / "summary.json") && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  ASSERT_TRUE(fs::exists(run / "summary.json"));
  ASSERT_TRUE(shearjam::io::parseJson(readFile(run / "summary.json")).value("interrupted", false))
      << "the run finished before the interrupt: make it longer";

  ASSERT_EQ(shearjam("sweep --aggregate --out out"), 0) << err_;
  EXPECT_NE(err_.find("0 runs done, 0 failed, 1 interrupted, 0 missing"), std::string::npos) << err_;
  EXPECT_EQ(readTable(dir_ / "out" / "sweep.tsv")[1][6], "interrupted");
  ASSERT_EQ(shearjam("sweep one.ini --out out"), 0) << err_;
  EXPECT_NE(err_.find("1 runs, 1 to run"), std::string::npos) << err_;
  const shearjam::io::Json summary = shearjam::io::parseJson(readFile(run / "summary.json"));
  EXPECT_FALSE(summary.value("interrupted", false));
  EXPECT_NE(summary.at("stages")[0].at("end").get<std::string>(), "interrupted");
  EXPECT_EQ(readTable(dir_ / "out" / "sweep.tsv")[1][6], "done");
}

// Two values of a list that are one value to the case would run one run twice into one folder.
TEST_F(Sweep, ValuesThatResolveToTheSameRunAreRefused) {
  std::ofstream(dir_ / "dup.ini") << "[sweep]\nparticles = 16\narea_fraction = 0.78 0.780\n";
  EXPECT_EQ(shearjam("sweep dup.ini --out out"), 2);
  for (const char* fragment : {"dup.ini", "[sweep] area_fraction", "\"0.78\" and \"0.780\"", "same value"})
    EXPECT_NE(err_.find(fragment), std::string::npos) << fragment << " not in: " << err_;
  EXPECT_FALSE(fs::exists(dir_ / "out" / "manifest.tsv"));
  std::ofstream(dir_ / "inf.ini") << "[sweep]\nparticles = 16\nfriction = 0.5 inf INF infinity\n";
  EXPECT_EQ(shearjam("sweep inf.ini --out out"), 2);
  for (const char* fragment : {"[sweep] friction", "\"inf\" and \"INF\"", "same value"})
    EXPECT_NE(err_.find(fragment), std::string::npos) << fragment << " not in: " << err_;
  std::ofstream(dir_ / "seeds.ini") << "[sweep]\nparticles = 16\nseed = 1 2 1\n";
  EXPECT_EQ(shearjam("sweep seeds.ini --out out"), 2);
  EXPECT_NE(err_.find("[sweep] seed: \"1\" and \"1\""), std::string::npos) << err_;
}

TEST_F(Sweep, BadSweepFilesAreRefused) {
  std::ofstream(dir_ / "bad.ini") << "[sweep]\nparticles = 16\narea_fraction = 0.7 1.5\n";
  EXPECT_EQ(shearjam("sweep bad.ini --out out"), 2);
  for (const char* fragment : {"bad.ini", "[sweep]", "N16_phi1.5", "area_fraction"})
    EXPECT_NE(err_.find(fragment), std::string::npos) << fragment << " not in: " << err_;
  EXPECT_FALSE(fs::exists(dir_ / "out" / "manifest.tsv"));
  std::ofstream(dir_ / "typo.ini") << "[sweep]\nseeds = 1 2\n";
  EXPECT_EQ(shearjam("sweep typo.ini --out out"), 2);
  EXPECT_NE(err_.find("[sweep] seeds"), std::string::npos) << err_;
  std::ofstream(dir_ / "nocase.ini") << "[sweep]\ncase = nothere.ini\n";
  EXPECT_EQ(shearjam("sweep nocase.ini --out out"), 2);
  EXPECT_NE(err_.find("nothere.ini"), std::string::npos) << err_;
  std::ofstream(dir_ / "ok.ini") << "[sweep]\nparticles = 16\nset = protocol.stage=1\nset = protocol.max_strain=0.001\n";
  ASSERT_EQ(shearjam("sweep ok.ini --out out --plan-only"), 0) << err_;
  EXPECT_EQ(shearjam("sweep --task 1 --out out"), 2);
  EXPECT_NE(err_.find("the manifest has 1 tasks"), std::string::npos) << err_;
  EXPECT_EQ(shearjam("sweep ok.ini --out out --jobs 0"), 2);
}

}  // namespace
