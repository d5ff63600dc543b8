// One process per run folder (RunFolderLock.hpp): while a run works on a folder, a second `run`
// on it (a resume, an --overwrite) is refused with exit 2 naming the first one's pid; once that
// process ends, however it ends, the folder is free again.
#include <gtest/gtest.h>

#include "CliHarness.hpp"

namespace shearjam {
namespace {

using namespace shearjam::testing;

TEST_F(Cli, ASecondProcessOnARunFolderIsRefusedWithTheFirstOnesPid) {
  const std::string run = "run --quiet --set system.particles=32 --set system.area_fraction=0.76 "
                          "--set output.checkpoint_steps=50 --out busy";
  const pid_t pid = start(run);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (std::chrono::steady_clock::now() < deadline &&
         readFile(path("busy") / "checkpoint.json").find("\"steps\":50") == std::string::npos)
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  for (const std::string& second : {std::string("run --quiet --resume busy"), run + " --overwrite"}) {
    SCOPED_TRACE(second);
    const Outcome o = shearjam(second);
    EXPECT_EQ(o.status, 2) << o.err;
    EXPECT_NE(o.err.find("in use by another shearjam process (pid " + std::to_string(pid) + ","), std::string::npos)
        << o.err;
  }
  ::kill(pid, SIGKILL);
  finish(pid);
  // The kernel released the lock with the process: the run resumes.
  const Outcome resumed = shearjam("run --quiet --resume busy");
  EXPECT_EQ(resumed.status, 0) << resumed.err;
}

}  // namespace
}  // namespace shearjam
