// Limits of the input (README "Limits", docs/reliability.md): a case or configuration file with a
// line over 1 MB (here /dev/zero, which has no line break at all) is refused after reading that
// much, not held whole in memory; a bad value is quoted with at most 80 characters; a particle
// count this machine's memory cannot hold is refused before anything of its size is allocated,
// with the estimate; long set-up phases say so on stderr (nothing with --quiet).
#include <gtest/gtest.h>

#include <unistd.h>

#include "CliHarness.hpp"
#include "shearjam/run/MemoryEstimate.hpp"

namespace shearjam {
namespace {

using namespace shearjam::testing;

TEST_F(Cli, AFileWithoutLineBreaksIsRefusedAfterOneMegabyte) {
  fs::create_symlink("/dev/zero", path("zero.ini"));
  expectRefused("run zero.ini", {"zero.ini", "line 1 is longer than 1048576 bytes", "case file"});
  expectRefused("run --set system.configuration=/dev/zero", {"/dev/zero", "line 1 is longer than 1048576 bytes"});
}

TEST_F(Cli, ABadValueIsQuotedWithAtMost80Characters) {
  const std::string huge(5000, '7');
  // Built by appending: GCC 12 gives a false -Wrestrict for "..." + std::string (PR 105329).
  std::string args = "run --set system.area_fraction=x";
  args += huge;
  args += " --out out";
  const Outcome o = shearjam(args);
  EXPECT_EQ(o.status, 2) << o.err;
  EXPECT_NE(o.err.find("[system] area_fraction"), std::string::npos) << o.err.substr(0, 400);
  EXPECT_NE(o.err.find("(5001 characters)"), std::string::npos) << o.err.substr(0, 400);
  EXPECT_EQ(o.err.find(std::string(80, '7')), std::string::npos) << "more than 80 characters quoted";
  EXPECT_LT(o.err.size(), 1000u);
}

TEST_F(Cli, ARunTooLargeForThisMachinesMemoryIsRefusedWithTheEstimate) {
  const long long n = 10000000;  // the schema's largest N
  if (app::estimatedPeakBytes(n) <= app::availableMemoryBytes()) GTEST_SKIP() << "this machine holds N = 10^7";
  expectRefused("run --set system.particles=" + std::to_string(n),
                {"[system] particles", "10000000 particles need about", "GB of memory", "particles fit"});
}

TEST_F(Cli, LongSetUpPhasesShowProgressUnlessQuiet) {
  const std::string run = "run --set system.particles=2000 --set protocol.stage=1 --raise-after-steps 1:KILL";
  Outcome o = shearjam(run + " --out loud");
  EXPECT_EQ(o.status, 137) << o.err;
  for (const char* f : {"2000 particles: placing the discs at random", "2000 particles: building the pair list", "done in"})
    EXPECT_NE(o.err.find(f), std::string::npos) << f << " not in " << o.err;
  o = shearjam(run + " --quiet --out quiet");
  EXPECT_EQ(o.status, 137) << o.err;
  EXPECT_EQ(o.err.find("particles:"), std::string::npos) << o.err;
}

}  // namespace
}  // namespace shearjam
