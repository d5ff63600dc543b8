// The campaign sweeps of issue 19, shipped in cases/ to be run unchanged (locally or as a Slurm
// array, scripts/slurm-sweep.sh): they expand to the runs they promise, each with the paper's
// protocol (stress +1, -1, 0; gamma_max = 5; mu = inf), and the k_n study scales the mu = inf
// engagement ramp as 1 / k_n. Expanding checks every run as a case; nothing is run.
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "CliHarness.hpp"
#include "shearjam/casefile/CaseParser.hpp"
#include "shearjam/run/CaseSchema.hpp"
#include "shearjam/sweep/SweepPlan.hpp"

namespace shearjam {
namespace {

using testing::sourceDir;

struct Expected {
  const char* file;
  std::size_t runs;
  std::set<std::string> particles, areaFractions;
  int seeds;
};

void expectPaperProtocol(const io::Case& c, bool frictionless = false) {
  EXPECT_EQ(c.reals("protocol", "stage"), (std::vector<double>{1, -1, 0}));
  EXPECT_EQ(c.real("protocol", "max_strain"), 5);
  if (frictionless) {
    EXPECT_FALSE(c.offOrRealOrInfinity("effects", "friction").has_value());  // off: no springs at all
  } else {
    EXPECT_TRUE(std::isinf(*c.offOrRealOrInfinity("effects", "friction")));
  }
}

TEST(CampaignSweeps, ExpandToThePromisedRuns) {
  const std::set<std::string> all{"0.74", "0.75", "0.76", "0.77", "0.78", "0.80"};
  for (const Expected& e : {Expected{"phi_sj_N250.ini", 60, {"250"}, all, 10}, Expected{"phi_sj_N500.ini", 60, {"500"}, all, 10},
                            Expected{"phi_sj_N1000_threshold.ini", 8, {"1000"}, {"0.76", "0.77"}, 4},
                            Expected{"phi_sj_N1000.ini", 60, {"1000"}, all, 10},
                            // Fig. 4 and the denser half of Fig. 3 (the second jammed state).
                            Expected{"second_jammed_state_N250.ini", 60, {"250"}, {"0.77", "0.82", "0.83", "0.84", "0.85", "0.86"}, 10}}) {
    SCOPED_TRACE(e.file);
    const std::vector<app::SweepTask> tasks = app::expandSweep(sourceDir() / "cases" / e.file);
    ASSERT_EQ(tasks.size(), e.runs);
    std::set<std::string> n, phi, seeds;
    for (const app::SweepTask& t : tasks) {
      n.insert(t.particles);
      phi.insert(t.areaFraction);
      seeds.insert(t.seed);
      const io::Case c = io::parseCaseText(t.caseText, t.name, app::caseSchema());
      expectPaperProtocol(c);
      EXPECT_EQ(std::to_string(c.integer("system", "particles")), t.particles);
    }
    EXPECT_EQ(n, e.particles);
    EXPECT_EQ(phi, e.areaFractions);
    EXPECT_EQ(static_cast<int>(seeds.size()), e.seeds);
  }
}

TEST(CampaignSweeps, FrictionlessGridBelowIsotropicJamming) {
  const std::vector<app::SweepTask> tasks = app::expandSweep(sourceDir() / "cases" / "frictionless_fine_N250.ini");
  ASSERT_EQ(tasks.size(), 70u);  // 7 area fractions x 10 seeds
  std::set<std::string> phi;
  for (const app::SweepTask& t : tasks) {
    phi.insert(t.areaFraction);
    const io::Case c = io::parseCaseText(t.caseText, t.name, app::caseSchema());
    expectPaperProtocol(c, true);
    EXPECT_EQ(c.integer("system", "particles"), 250);
  }
  EXPECT_EQ(phi, (std::set<std::string>{"0.82", "0.83", "0.835", "0.84", "0.845", "0.85", "0.855"}));
}

TEST(CampaignSweeps, FrictionToThePapersStrainCap) {
  const std::vector<app::SweepTask> tasks = app::expandSweep(sourceDir() / "cases" / "friction_gamma5_N250.ini");
  ASSERT_EQ(tasks.size(), 16u);  // mu = 0.5 and 0.2 x 8 seeds
  std::set<double> mu;
  for (const app::SweepTask& t : tasks) {
    const io::Case c = io::parseCaseText(t.caseText, t.name, app::caseSchema());
    EXPECT_EQ(c.reals("protocol", "stage"), (std::vector<double>{1}));  // Fig. 5 reads the first stage only
    EXPECT_EQ(c.real("protocol", "max_strain"), 5);
    EXPECT_EQ(c.integer("system", "particles"), 250);
    EXPECT_EQ(c.real("system", "area_fraction"), 0.80);
    mu.insert(*c.offOrRealOrInfinity("effects", "friction"));
  }
  EXPECT_EQ(mu, (std::set<double>{0.2, 0.5}));
}

TEST(CampaignSweeps, StiffnessStudyScalesTheEngagementRamp) {
  const double defaultProduct = 150 * 2e-4;  // k_n = 150, engagement over 2e-4 a (= 500 x 6e-5, today's defaults)
  for (const double kn : {150.0, 500.0, 1500.0}) {
    const std::string file = "kn_study_kn" + std::to_string(static_cast<int>(kn)) + ".ini";
    SCOPED_TRACE(file);
    const std::vector<app::SweepTask> tasks = app::expandSweep(sourceDir() / "cases" / file);
    ASSERT_EQ(tasks.size(), 24u);  // 3 area fractions x 8 seeds
    std::set<std::string> phi;
    for (const app::SweepTask& t : tasks) {
      phi.insert(t.areaFraction);
      const io::Case c = io::parseCaseText(t.caseText, t.name, app::caseSchema());
      expectPaperProtocol(c);
      EXPECT_EQ(c.integer("system", "particles"), 250);
      EXPECT_EQ(c.real("contact", "normal_stiffness"), kn);
      EXPECT_EQ(c.real("friction", "tangential_stiffness"), 0);  // 0: k_t = k_n / 2
      EXPECT_NEAR(kn * c.real("friction", "engagement_overlap"), defaultProduct, 1e-12);
    }
    EXPECT_EQ(phi, (std::set<std::string>{"0.77", "0.80", "0.84"}));
  }
  // The overlap rule at N = 1000 (the default's choice): the old and the new default, phi = 0.80.
  for (const double kn : {150.0, 500.0}) {
    const std::string file = "kn_study_N1000_kn" + std::to_string(static_cast<int>(kn)) + ".ini";
    SCOPED_TRACE(file);
    const std::vector<app::SweepTask> tasks = app::expandSweep(sourceDir() / "cases" / file);
    ASSERT_EQ(tasks.size(), 2u);
    for (const app::SweepTask& t : tasks) {
      const io::Case c = io::parseCaseText(t.caseText, t.name, app::caseSchema());
      expectPaperProtocol(c);
      EXPECT_EQ(c.integer("system", "particles"), 1000);
      EXPECT_EQ(c.real("system", "area_fraction"), 0.80);
      EXPECT_EQ(c.real("contact", "normal_stiffness"), kn);
      EXPECT_NEAR(kn * c.real("friction", "engagement_overlap"), defaultProduct, 1e-12);
    }
  }
}

}  // namespace
}  // namespace shearjam
