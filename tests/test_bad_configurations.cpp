// Bad configurations are refused before any work starts (exit 2, file and line, no folder left),
// or accepted with a warning where a user may mean them; run.json records what the run used.
#include <gtest/gtest.h>

#include "CliHarness.hpp"
#include "shearjam/io/ConfigurationFile.hpp"
#include "shearjam/io/Json.hpp"

namespace shearjam {
namespace {

using namespace shearjam::testing;

class BadConfigurations : public Cli {
 protected:
  // 16 discs (radii 1 and 1.4) on a 4 x 4 grid of spacing 5 in a 20 x 20 box, far apart, with
  // particle `moved` put at `to`.
  std::string configuration(const std::string& name, int moved = -1, Vec2 to = {}) {
    io::ConfigurationData d = start();
    if (moved >= 0) d.position[moved] = to;
    io::writeConfiguration(path(name), d);
    return name;
  }
  static io::ConfigurationData start() {
    io::ConfigurationData d;
    d.Lx = d.Ly = 20;
    for (int i = 0; i < 16; ++i) {
      d.radius.push_back(i % 2 ? 1.4 : 1.0);
      d.position.push_back({2.5 + 5 * (i % 4), 2.5 + 5 * (i / 4)});
    }
    return d;
  }
  // Refused like any bad input: exit 2, the fragments in the message, no output folder.
  void expectRefused(const std::string& args, const std::vector<std::string>& fragments) {
    SCOPED_TRACE(args);
    const Outcome o = shearjam(args + " --quiet --out out");
    EXPECT_EQ(o.status, 2) << o.err;
    for (const std::string& f : fragments) EXPECT_NE(o.err.find(f), std::string::npos) << "no \"" << f << "\" in " << o.err;
    EXPECT_FALSE(fs::exists(path("out"))) << "a refused run left its output folder";
  }
};

const std::string kShort = "--set protocol.stage=1 --set protocol.max_strain=0.001 ";

TEST_F(BadConfigurations, CoincidentCentresAreRefusedWithFileAndLines) {
  const Vec2 x3 = start().position[3];
  const std::string f = configuration("same.conf", 7, x3);
  expectRefused("run " + kShort + "--set system.configuration=" + f,
                {"[system] configuration", "particle 3 (same.conf line 9)", "particle 7 (same.conf line 13)",
                 "coincident centres"});
  // Nearly coincident: overlapping by almost both radii.
  const std::string g = configuration("near.conf", 7, {x3.x + 1e-9, x3.y});
  expectRefused("run " + kShort + "--set system.configuration=" + g, {"near.conf line 9", "near.conf line 13"});
}

TEST_F(BadConfigurations, DeepOverlapsAreRefusedModerateOnesWarned) {
  const io::ConfigurationData d = start();
  const Vec2 x3 = d.position[3];
  const double contact = d.radius[3] + d.radius[7], smaller = std::min(d.radius[3], d.radius[7]);
  // Overlap 0.6 of the smaller radius: beyond the bound of 0.5.
  const std::string deep = configuration("deep.conf", 7, {x3.x + contact - 0.6 * smaller, x3.y});
  expectRefused("run " + kShort + "--set system.configuration=" + deep, {"deep.conf line 9", "overlap", "0.5"});
  // Overlap 0.1 of it: accepted with a warning naming the pair, recorded in run.json.
  const std::string some = configuration("some.conf", 7, {x3.x + contact - 0.1 * smaller, x3.y});
  const Outcome o = shearjam("run " + kShort + "--quiet --set system.configuration=" + some + " --out ok");
  ASSERT_EQ(o.status, 0) << o.err;
  EXPECT_NE(o.err.find("warning"), std::string::npos) << o.err;
  EXPECT_NE(o.err.find("some.conf line 13"), std::string::npos) << o.err;
  const io::Json run = io::parseJson(readFile(path("ok") / "run.json"));
  EXPECT_NEAR(run.at("initial_max_overlap").get<double>(), 0.1 * smaller, 1e-9);
}

TEST_F(BadConfigurations, RunJsonRecordsWhatTheConfigurationUsedAndOverriddenKeysAreWarned) {
  const std::string f = configuration("c.conf");
  const std::string ini = "[system]\nparticles = 1000\narea_fraction = 0.8\nconfiguration = " + f + "\n" +
                          "[protocol]\nstage = 1\nmax_strain = 0.001\n";
  writeFile(path("case.ini"), ini);
  const Outcome o = shearjam("run case.ini --quiet --out r");
  ASSERT_EQ(o.status, 0) << o.err;
  for (const char* fragment : {"[system] particles = 1000 is not used", "16 particles", "[system] area_fraction = 0.8"})
    EXPECT_NE(o.err.find(fragment), std::string::npos) << fragment << " not in " << o.err;
  const io::Json run = io::parseJson(readFile(path("r") / "run.json"));
  EXPECT_EQ(run.at("particles").get<int>(), 16);
  EXPECT_NEAR(run.at("area_fraction").get<double>(), 8 * 3.14159265358979 * (1 + 1.96) / 400, 1e-9);
  EXPECT_TRUE(run.contains("configuration_file"));
  EXPECT_FALSE(run.contains("seed")) << "the seed is not used with a configuration file";
}

TEST_F(BadConfigurations, BoxTooSmallNamesTheKeysAndLeavesNoFolder) {
  expectRefused("run --set system.particles=4 " + kShort, {"[system] particles / size_ratio / skin", "box too small"});
  expectRefused("run --set system.particles=16 --set system.skin=3 " + kShort, {"[system] particles / size_ratio / skin"});
}

}  // namespace
}  // namespace shearjam
