// The signals a shell or a scheduler sends (README "What survives which fault"): SIGINT, SIGTERM,
// SIGHUP and SIGXCPU each stop a run gracefully after the current step (exit 128 + the signal, an
// interrupted summary, a run that resumes to the uninterrupted result); a repeat within a second
// is the same request (two SIGTERMs a millisecond apart, as GNU timeout sends to the process and
// its group), also when it arrives inside a METIS call; a SIGINT a second or more after the first
// ends the process at once; a closed stdout and stderr (SIGPIPE) do not end a run at all.
#include <gtest/gtest.h>

#include <fcntl.h>

#include <Eigen/SparseCore>

#include "CliHarness.hpp"
#include "shearjam/io/Json.hpp"
#include "shearjam/linalg/BlockCholesky.hpp"
#include "shearjam/run/StopSignals.hpp"

namespace shearjam {
namespace {

using namespace shearjam::testing;

// 32 discs, one stage: 841 steps, checkpoints every 50 (a stop at the first leaves 791 steps to run).
const std::string kCase =
    "--quiet --set system.particles=32 --set system.area_fraction=0.76 --set output.checkpoint_steps=50 "
    "--set protocol.stage=1";

std::string resultsOf(const fs::path& dir) {
  io::Json s = io::parseJson(readFile(dir / "summary.json"), "summary.json");
  s.erase("wall_seconds");
  s.erase("peak_rss_mb");
  return s.dump() + readFile(dir / "timeseries.tsv") + readFile(dir / "final.conf");
}

void expectInterrupted(const fs::path& dir) {
  const io::Json s = io::parseJson(readFile(dir / "summary.json"), "summary.json");
  EXPECT_TRUE(s.value("interrupted", false)) << dir;
}

// The handler's own rules, in a child process (a late SIGINT must end it).
TEST(StopSignals, ARepeatWithinASecondIsOneRequestALaterOneEndsAtOnce) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    app::StopSignals signals;
    std::raise(SIGTERM);
    std::raise(SIGTERM);
    std::raise(SIGINT);
    std::raise(SIGHUP);
    if (app::StopSignals::received() != SIGTERM) ::_exit(10);
    ::usleep(1100 * 1000);
    std::raise(SIGHUP);  // a later SIGHUP or SIGXCPU changes nothing
    std::raise(SIGXCPU);
    std::raise(SIGINT);  // a second Ctrl-C: the default action, at once
    ::_exit(11);
  }
  int status = 0;
  ::waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status)) << "the child exited with " << WEXITSTATUS(status);
  EXPECT_EQ(WTERMSIG(status), SIGINT);
}

// The pattern of a w x h lattice of 3x3 blocks with nearest and diagonal neighbours (a packing's).
Eigen::SparseMatrix<double> latticePattern(int w, int h) {
  std::vector<Eigen::Triplet<double>> t;
  const auto couple = [&](int i, int j) {
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) {
        t.emplace_back(3 * i + r, 3 * j + c, 1.0);
        if (i != j) t.emplace_back(3 * j + c, 3 * i + r, 1.0);
      }
  };
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const int i = y * w + x;
      couple(i, i);
      if (x + 1 < w) couple(i, i + 1);
      if (y + 1 < h) couple(i, i + w);
      if (x + 1 < w && y + 1 < h) couple(i, i + w + 1);
    }
  Eigen::SparseMatrix<double> A(3 * w * h, 3 * w * h);
  A.setFromTriplets(t.begin(), t.end());
  A.makeCompressed();
  return A;
}

// METIS (called on every new pattern by the automatic ordering) puts its own SIGTERM handler in
// for the length of each call, one that longjmps back into METIS: a SIGTERM arriving then never
// reached the stop handler, ended the process (glibc's longjmp check aborts; CI saw "ended by
// signal 6" in the test below) or left it hung. A burst of SIGTERMs at a process that does nothing but order
// patterns with METIS must reach the stop handler and end nothing.
TEST(StopSignals, SigtermsThatArriveInsideMetisReachTheStopHandler) {
  const Eigen::SparseMatrix<double> A = latticePattern(60, 60);
  int ready[2];
  ASSERT_EQ(::pipe(ready), 0);
  const pid_t pid = ::fork();
  if (pid == 0) {
    app::StopSignals signals;
    linalg::BlockCholesky cholesky(linalg::BlockCholesky::Ordering::Metis);
    cholesky.analyzePattern(A);
    const char byte = 1;
    if (::write(ready[1], &byte, 1) != 1) ::_exit(12);
    // Ordering on through the burst (300 ms) and after it, at least ten times however slow the
    // build (no signal comes after the burst, so the one-second window of repeats does not matter).
    int analyses = 0;
    const auto end = std::chrono::steady_clock::now() + std::chrono::milliseconds(600);
    while (std::chrono::steady_clock::now() < end || analyses < 10) {
      cholesky.analyzePattern(A);
      ++analyses;
    }
    ::_exit(app::StopSignals::received() != SIGTERM ? 10 : 0);
  }
  ::close(ready[1]);
  char byte = 0;
  ASSERT_EQ(::read(ready[0], &byte, 1), 1);
  ::close(ready[0]);
  const auto burstEnd = std::chrono::steady_clock::now() + std::chrono::milliseconds(300);
  while (std::chrono::steady_clock::now() < burstEnd) {
    ::kill(pid, SIGTERM);
    ::usleep(200);
  }
  // A longjmp out of a handler that interrupted srandom (METIS seeds its generator on each call)
  // leaves the generator's lock taken, and the next call waits for it for ever: a hang fails too.
  int status = 0;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(30);
  while (::waitpid(pid, &status, WNOHANG) == 0) {
    if (std::chrono::steady_clock::now() > deadline) {
      ::kill(pid, SIGKILL);
      ::waitpid(pid, &status, 0);
      FAIL() << "hung in METIS after the SIGTERMs";
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  ASSERT_TRUE(WIFEXITED(status)) << "ended by signal " << WTERMSIG(status);
  EXPECT_EQ(WEXITSTATUS(status), 0) << "10: no SIGTERM reached the handler";
}

TEST_F(Cli, EachStopSignalStopsGracefullyAndResumesToTheSameResult) {
  ASSERT_EQ(shearjam("run " + kCase + " --out whole").status, 0);
  const std::vector<std::pair<std::string, int>> cuts{{"HUP", 128 + SIGHUP}, {"XCPU", 128 + SIGXCPU},
                                                      {"TERMx2", 128 + SIGTERM}};
  for (const auto& [name, status] : cuts) {
    SCOPED_TRACE(name);
    const Outcome o = shearjam("run " + kCase + " --raise-after-steps 250:" + name + " --out " + name);
    EXPECT_EQ(o.status, status) << o.err;
    EXPECT_NE(o.err.find(name == "TERMx2" ? "SIGTERM" : "SIG" + name), std::string::npos) << o.err;
    expectInterrupted(path(name));
    ASSERT_EQ(shearjam("run --quiet --resume " + name).status, 0);
    EXPECT_EQ(resultsOf(path(name)), resultsOf(path("whole")));
  }
  // A SIGPIPE raised at a step is ignored: the run ends as if nothing happened.
  ASSERT_EQ(shearjam("run " + kCase + " --raise-after-steps 250:PIPE --out pipe").status, 0);
  EXPECT_EQ(resultsOf(path("pipe")), resultsOf(path("whole")));
}

TEST_F(Cli, TwoSigtermsAMillisecondApartAreOneGracefulStop) {
  const pid_t pid = start("run " + kCase + " --out twice");
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (std::chrono::steady_clock::now() < deadline &&
         readFile(path("twice") / "checkpoint.json").find("\"steps\":50") == std::string::npos)
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  ::kill(pid, SIGTERM);
  ::usleep(1000);
  ::kill(pid, SIGTERM);
  std::string err;
  const int status = finish(pid, &err);
  ASSERT_TRUE(WIFEXITED(status)) << "ended by signal " << WTERMSIG(status);
  EXPECT_EQ(WEXITSTATUS(status), 143) << err;
  expectInterrupted(path("twice"));
  EXPECT_EQ(shearjam("run --quiet --resume twice").status, 0);
}

// stdout and stderr into a pipe whose reader is gone: every write raises SIGPIPE (ignored) and
// fails with EPIPE; the run still finishes and writes its results.
TEST_F(Cli, AClosedStdoutAndStderrDoNotEndARun) {
  int fds[2];
  ASSERT_EQ(::pipe(fds), 0);
  ::close(fds[0]);
  const std::string args = "run --set system.particles=16 --set system.area_fraction=0.76 --set protocol.stage=1";
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::dup2(fds[1], STDOUT_FILENO);
    ::dup2(fds[1], STDERR_FILENO);
    ::close(fds[1]);
    const std::string command = "cd " + quoted(dir_.string()) + " && exec " + quoted(SHEARJAM_BINARY) + " " + args +
                                " --out piped </dev/null";
    ::execl("/bin/sh", "sh", "-c", command.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  ::close(fds[1]);
  const int status = finish(pid);
  ASSERT_TRUE(WIFEXITED(status)) << "ended by signal " << WTERMSIG(status);
  EXPECT_EQ(WEXITSTATUS(status), 0);
  const io::Json s = io::parseJson(readFile(path("piped") / "summary.json"), "summary.json");
  EXPECT_FALSE(s.value("interrupted", false));
  EXPECT_TRUE(fs::exists(path("piped") / "final.conf"));
}

}  // namespace
}  // namespace shearjam
