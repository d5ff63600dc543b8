#pragma once
// Running the shearjam executable from a test: each test works in a fresh temporary directory,
// captures stdout and stderr, and can start the program in the background to signal it.
#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace shearjam::testing {

namespace fs = std::filesystem;

// The source tree: SHEARJAM_REFERENCE_DIR is <source>/tests/data.
inline fs::path sourceDir() { return fs::path(SHEARJAM_REFERENCE_DIR).parent_path().parent_path(); }

inline std::string readFile(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

inline void writeFile(const fs::path& p, const std::string& text) {
  std::ofstream out(p, std::ios::binary);
  out << text;
}

// Single quotes for the shell.
inline std::string quoted(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

struct Outcome {
  int status = -1;  // the exit status; -1 if the process did not exit normally
  std::string out, err;
};

class Cli : public ::testing::Test {
 protected:
  void SetUp() override {
    static std::atomic<int> counter{0};
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() / ("shearjam_cli_" + std::string(info->name()) + "_" +
                                        std::to_string(::getpid()) + "_" + std::to_string(counter++));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override {
    std::error_code ignored;
    if (!HasFailure()) fs::remove_all(dir_, ignored);  // kept for inspection after a failure
  }

  // Runs `shearjam ARGS` in the test's directory with stdout and stderr captured to files.
  Outcome shearjam(const std::string& args) const {
    const fs::path out = dir_ / "stdout.txt", err = dir_ / "stderr.txt";
    const std::string command = "cd " + quoted(dir_.string()) + " && " + quoted(SHEARJAM_BINARY) + " " + args +
                                " >" + quoted(out.string()) + " 2>" + quoted(err.string()) + " </dev/null";
    const int raw = std::system(command.c_str());
    Outcome o;
    o.status = raw != -1 && WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
    o.out = readFile(out);
    o.err = readFile(err);
    fs::remove(out);
    fs::remove(err);
    return o;
  }

  fs::path path(const std::string& name) const { return dir_ / name; }

  // A bad input: exit status 2, every expected fragment in the message, and no work done (the
  // output folder not created, or at least left empty; no run.json in any case).
  void expectRefused(const std::string& args, const std::vector<std::string>& fragments) const {
    SCOPED_TRACE("shearjam " + args);
    const Outcome o = shearjam(args + " --out out");
    EXPECT_EQ(o.status, 2) << o.err;
    for (const std::string& f : fragments) EXPECT_NE(o.err.find(f), std::string::npos) << "no \"" << f << "\" in: " << o.err;
    EXPECT_NE(o.err.find("error"), std::string::npos) << o.err;
    EXPECT_FALSE(fs::exists(path("out") / "run.json"));
    EXPECT_TRUE(!fs::exists(path("out")) || fs::is_empty(path("out"))) << "output written for a bad input";
  }

  // A case file holding `text`, named by its absolute path (so messages can be matched against it).
  std::string caseFile(const std::string& text, const std::string& name = "case.ini") const {
    writeFile(path(name), text);
    return path(name).string();
  }

  // Starts `shearjam ARGS` in the background (stdout and stderr to files in the test's
  // directory); wait for it with finish().
  pid_t start(const std::string& args) const {
    const fs::path out = dir_ / "bg_stdout.txt", err = dir_ / "bg_stderr.txt";
    const std::string command = "cd " + quoted(dir_.string()) + " && exec " + quoted(SHEARJAM_BINARY) + " " + args +
                                " >" + quoted(out.string()) + " 2>" + quoted(err.string()) + " </dev/null";
    const pid_t pid = ::fork();
    if (pid == 0) {
      ::execl("/bin/sh", "sh", "-c", command.c_str(), static_cast<char*>(nullptr));
      ::_exit(127);
    }
    return pid;
  }
  // The raw wait status of a started process (WIFEXITED / WIFSIGNALED), and its stderr.
  int finish(pid_t pid, std::string* err = nullptr) const {
    int status = 0;
    ::waitpid(pid, &status, 0);
    if (err) *err = readFile(dir_ / "bg_stderr.txt");
    return status;
  }

  fs::path dir_;
};


}  // namespace shearjam::testing
