// Stall detection (StallWatch.hpp): a run whose strain moves by less than [integrator]
// stall_strain over stall_steps steps of a stage, or whose step falls below min_step, stops as a
// numerical failure: exit 3, failure.json saying it stalled (time, strain, step size, the bound),
// and the last periodic checkpoint kept. The bounds here are set so that every run crosses them.
#include <gtest/gtest.h>

#include "CliHarness.hpp"
#include "shearjam/io/Json.hpp"
#include "shearjam/run/RunSetup.hpp"

namespace shearjam {
namespace {

using namespace shearjam::testing;

const std::string kRun = "run --quiet --set system.particles=16 --set system.area_fraction=0.76 "
                         "--set protocol.stage=1 --set output.checkpoint_steps=20 ";

io::Json failureOf(const fs::path& dir) { return io::parseJson(readFile(dir / "failure.json"), "failure.json"); }

TEST_F(Cli, NoStrainProgressOverTheWindowIsAStall) {
  const Outcome o = shearjam(kRun + "--set integrator.stall_steps=50 --set integrator.stall_strain=10 --out s");
  EXPECT_EQ(o.status, 3) << o.err;
  EXPECT_NE(o.err.find("stalled: the strain moved by"), std::string::npos) << o.err;
  const io::Json f = failureOf(path("s"));
  EXPECT_TRUE(f.at("stalled").get<bool>());
  EXPECT_NE(f.at("error").get<std::string>().find("stall_strain = 10 over stall_steps = 50"), std::string::npos)
      << f.dump();
  EXPECT_GT(f.at("step_size").get<double>(), 0);
  EXPECT_GT(f.at("time").get<double>(), 0);
  EXPECT_TRUE(f.contains("strain"));
  EXPECT_EQ(f.at("stage").get<int>(), 0);
  // Which block of the error estimate limits the step (a centre, an angle, a spring or the strain).
  const std::string limit = f.at("limited_by").get<std::string>();
  EXPECT_NE(limit.find("largest weighted local error"), std::string::npos) << limit;
  EXPECT_TRUE(limit.find("particle") != std::string::npos || limit.find("spring") != std::string::npos ||
              limit.find("strain") != std::string::npos)
      << limit;
  EXPECT_TRUE(fs::exists(path("s") / "checkpoint.json"));
  EXPECT_TRUE(fs::exists(path("s") / "last_good.conf"));
}

TEST_F(Cli, AStepBelowTheFloorIsAStall) {
  const Outcome o = shearjam(kRun + "--set integrator.min_step=1e6 --out h");
  EXPECT_EQ(o.status, 3) << o.err;
  const io::Json f = failureOf(path("h"));
  EXPECT_TRUE(f.at("stalled").get<bool>());
  EXPECT_NE(f.at("error").get<std::string>().find("below [integrator] min_step = 1e+06"), std::string::npos)
      << f.dump();
  EXPECT_LT(f.at("step_size").get<double>(), 1e6);
}

// An rtol the centres' rounding cannot honour is refused at the start, with the smallest allowed.
TEST_F(Cli, AnRtolBelowWhatDoublePrecisionHonoursIsRefusedWithTheSmallestAllowed) {
  const Outcome o = shearjam(kRun + "--set integrator.rtol=1e-14 --out tight");
  EXPECT_EQ(o.status, 2) << o.err;
  EXPECT_NE(o.err.find("[integrator] rtol = 1e-14 is below what double precision can honour"), std::string::npos)
      << o.err;
  EXPECT_NE(o.err.find("the smallest rtol allowed here is"), std::string::npos) << o.err;
  EXPECT_FALSE(fs::exists(path("tight") / "run.json")) << "refused before the folder was started";
  // The floor grows with the box: 1e-12 (which located contact events take through at N = 64,
  // docs/performance.md) stays allowed up to N = 4000 at phi = 0.77 (L = 18.6 ... 147 a).
  EXPECT_LT(app::smallestHonouredRtol(18.6, 18.6, 1), 1e-12);
  EXPECT_LT(app::smallestHonouredRtol(147, 147, 1), 1e-12);
  EXPECT_GT(app::smallestHonouredRtol(18.6, 18.6, 1), 1e-14);
}

}  // namespace
}  // namespace shearjam
