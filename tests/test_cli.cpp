// The shearjam executable as a user meets it: every class of bad input is refused with exit status
// 2 and a message naming the file and the [section] key before any output is written; --version,
// --help and the schema; generate then run from the generated configuration, with every output
// file and its columns; atomic outputs; analyse; reproducibility; the shipped case files and the
// generated docs/case-file.md staying true. Each test works in a fresh temporary directory.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "shearjam/casefile/Case.hpp"
#include "shearjam/casefile/CaseParser.hpp"
#include "shearjam/io/ConfigurationFile.hpp"
#include "shearjam/io/Json.hpp"
#include "shearjam/io/TsvTable.hpp"
#include "shearjam/run/CaseSchema.hpp"
#include "CliHarness.hpp"

namespace shearjam {
namespace {

using namespace shearjam::testing;

// ------------------------------------------------------------------------------------------------
// Bad input

TEST_F(Cli, UnknownKeyIsRefusedWithASuggestion) {
  const std::string f = caseFile("[contact]\nnormal_stifness = 100\n");
  expectRefused("run " + quoted(f), {f, "[contact] normal_stifness", "unknown key", "did you mean 'normal_stiffness'",
                                     "line 2"});
}

TEST_F(Cli, UnknownSectionIsRefused) {
  const std::string f = caseFile("[system]\nparticles = 16\n[contakt]\nnormal_stiffness = 100\n");
  expectRefused("run " + quoted(f), {f, "[contakt]", "unknown section", "did you mean [contact]", "line 3"});
}

TEST_F(Cli, ValueOfTheWrongTypeIsRefused) {
  const std::string f = caseFile("[system]\nparticles = many\n");
  expectRefused("run " + quoted(f), {f, "[system] particles", "expected an integer", "\"many\""});
}

TEST_F(Cli, NaNIsRefused) {
  const std::string f = caseFile("[system]\narea_fraction = nan\n");
  expectRefused("run " + quoted(f), {f, "[system] area_fraction", "expected a real number", "\"nan\""});
}

TEST_F(Cli, OutOfRangeValueIsRefused) {
  const std::string f = caseFile("[system]\narea_fraction = 1.5\n");
  expectRefused("run " + quoted(f), {f, "[system] area_fraction", "(0, 0.95]", "\"1.5\""});
}

// Every key of the case schema has a default (nothing is required), so the case whose only
// problem is a key count is a non-repeatable key given twice.
TEST_F(Cli, SchemaHasNoRequiredKeys) {
  for (const io::ParameterDecl& p : app::caseSchema().parameters())
    EXPECT_TRUE(p.defaultValue.has_value()) << "[" << p.section << "] " << p.key
                                            << " is required now: add a missing-key test to test_cli.cpp";
}

TEST_F(Cli, NonRepeatableKeyGivenTwiceIsRefused) {
  const std::string f = caseFile("[system]\nparticles = 16\nseed = 1\nseed = 2\n");
  expectRefused("run " + quoted(f), {f, "[system] seed", "given twice", "lines 3 and 4"});
}

TEST_F(Cli, SectionOfADisabledEffectIsRefused) {
  const std::string f = caseFile("[system]\nparticles = 16\n[effects]\nfriction = off\n[friction]\nrelaxation_time = 1e-3\n");
  expectRefused("run " + quoted(f), {f, "[friction]", "effect is off", "[friction] relaxation_time", "effects.friction"});
}

TEST_F(Cli, FrictionWithoutContactsIsRefused) {
  const std::string f = caseFile("[system]\nparticles = 16\n[effects]\ncontact = off\nfriction = inf\n");
  expectRefused("run " + quoted(f), {f, "[effects] friction"});
}

TEST_F(Cli, MalformedSetIsRefused) {
  expectRefused("run --set contact.normal_stiffness", {"--set", "contact.normal_stiffness", "section.key=value"});
  expectRefused("run --set normal_stiffness=100", {"--set", "section.key=value"});
}

TEST_F(Cli, BadSetValueIsRefused) {
  expectRefused("run --set contact.normal_stiffness=-1", {"--set", "[contact] normal_stiffness", "\"-1\""});
  expectRefused("run --set contact.normal_stifness=100", {"--set", "[contact] normal_stifness", "did you mean"});
}

TEST_F(Cli, BadSetValueOverACaseFileIsRefused) {
  const std::string f = caseFile("[system]\nparticles = 16\n");
  expectRefused("run " + quoted(f) + " --set system.area_fraction=1.5", {"--set", "[system] area_fraction", "\"1.5\""});
}

TEST_F(Cli, MissingCaseFileIsRefused) {
  const std::string f = path("nothere.ini").string();
  expectRefused("run " + quoted(f), {f, "no such file"});
}

TEST_F(Cli, MissingConfigurationFileIsRefused) {
  const std::string f = path("nothere.conf").string();
  expectRefused("run --set system.particles=16 --set system.configuration=" + quoted(f), {f, "no such file"});
}

TEST_F(Cli, UnknownOptionIsRefused) {
  expectRefused("run --bogus", {"unknown option --bogus"});
  const Outcome o = shearjam("frobnicate");
  EXPECT_EQ(o.status, 2);
  EXPECT_NE(o.err.find("unknown command"), std::string::npos) << o.err;
}

TEST_F(Cli, ControlCharactersInAMessageAreShownEscaped) {
  const std::string f = caseFile(std::string("[system]\nparticles = 1") + '\0' + "6x\n");
  expectRefused("run " + quoted(f), {"[system] particles", "\\06x"});
}

TEST_F(Cli, AnalyseOfAFileSaysItWantsAFolder) {
  writeFile(path("case.ini"), "[system]\n");
  const Outcome o = shearjam("analyse case.ini");
  EXPECT_EQ(o.status, 2);
  EXPECT_NE(o.err.find("not a run folder"), std::string::npos) << o.err;
}

TEST_F(Cli, EveryProblemOfAFileIsReportedAtOnce) {
  const std::string f = caseFile("[system]\nparticles = many\narea_fraction = 1.5\n[contact]\nnormal_stifness = 1\n");
  expectRefused("run " + quoted(f), {"[system] particles", "[system] area_fraction", "[contact] normal_stifness"});
}

// ------------------------------------------------------------------------------------------------
// Version, help, schema, docs

TEST_F(Cli, VersionHelpAndSchema) {
  Outcome o = shearjam("--version");
  EXPECT_EQ(o.status, 0);
  EXPECT_EQ(o.out.rfind("shearjam ", 0), 0u) << o.out;
  o = shearjam("--help");
  EXPECT_EQ(o.status, 0);
  EXPECT_NE(o.out.find("usage"), std::string::npos);
  o = shearjam("run --help");
  EXPECT_EQ(o.status, 0);
  EXPECT_NE(o.out.find("shearjam run"), std::string::npos);
  EXPECT_FALSE(fs::exists(path("out"))) << "--help ran the case";
  o = shearjam("case --schema");
  EXPECT_EQ(o.status, 0);
  EXPECT_NE(o.out.find("normal_stiffness"), std::string::npos);
  EXPECT_NE(o.out.find("[contact]"), std::string::npos);
  o = shearjam("");
  EXPECT_EQ(o.status, 2);  // no command: usage on stderr
}

TEST_F(Cli, CaseFileDocumentationIsUpToDate) {
  const Outcome o = shearjam("case --schema --markdown");
  ASSERT_EQ(o.status, 0) << o.err;
  const fs::path doc = sourceDir() / "docs" / "case-file.md";
  ASSERT_TRUE(fs::exists(doc)) << doc;
  EXPECT_TRUE(readFile(doc) == o.out)
      << doc << " is out of date; regenerate it with: build/shearjam case --schema --markdown > docs/case-file.md";
}

// ------------------------------------------------------------------------------------------------
// generate, run, analyse

void expectMember(const io::Json& object, const std::string& key, const std::string& where) {
  EXPECT_TRUE(object.contains(key)) << where << " has no \"" << key << "\"";
}

std::vector<std::string> hiddenFiles(const fs::path& dir) {
  std::vector<std::string> hidden;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().filename().string().rfind('.', 0) == 0) hidden.push_back(e.path().string());
  return hidden;
}

TEST_F(Cli, GenerateThenRunWritesEveryOutput) {
  Outcome o = shearjam("generate --set system.particles=32 --set system.area_fraction=0.7 --out start.conf");
  ASSERT_EQ(o.status, 0) << o.err;
  ASSERT_TRUE(fs::exists(path("start.conf")));
  const io::ConfigurationData start = io::readConfiguration(path("start.conf"));
  ASSERT_EQ(start.radius.size(), 32u);

  o = shearjam("run --set system.configuration=start.conf --set protocol.stage=1 --set protocol.max_strain=0.05 "
               "--quiet --out run");
  ASSERT_EQ(o.status, 0) << o.err;
  const fs::path run = path("run");
  EXPECT_TRUE(o.err.empty()) << "--quiet printed: " << o.err;

  // It started from the generated configuration, up to wrapping the positions into the box.
  ASSERT_TRUE(fs::exists(run / "initial.conf"));
  const io::ConfigurationData initial = io::readConfiguration(run / "initial.conf");
  ASSERT_EQ(initial.radius.size(), start.radius.size());
  EXPECT_EQ(initial.radius, start.radius);
  EXPECT_DOUBLE_EQ(initial.Lx, start.Lx);
  EXPECT_DOUBLE_EQ(initial.Ly, start.Ly);
  for (std::size_t i = 0; i < start.position.size(); ++i) {
    const double dx = std::remainder(initial.position[i].x - start.position[i].x, start.Lx);
    const double dy = std::remainder(initial.position[i].y - start.position[i].y, start.Ly);
    EXPECT_NEAR(dx, 0, 1e-9) << "particle " << i;
    EXPECT_NEAR(dy, 0, 1e-9) << "particle " << i;
  }

  ASSERT_TRUE(fs::exists(run / "run.json"));
  const io::Json runJson = io::parseJson(readFile(run / "run.json"), "run.json");
  EXPECT_EQ(runJson.at("particles").get<double>(), 32);

  // summary.json
  ASSERT_TRUE(fs::exists(run / "summary.json"));
  const io::Json summary = io::parseJson(readFile(run / "summary.json"), "summary.json");
  const io::Json& stages = summary.at("stages");
  ASSERT_TRUE(stages.is_array());
  ASSERT_EQ(stages.size(), 1u);
  const io::Json& s0 = stages[0];
  for (const char* key : {"stress", "jammed", "strain", "Z", "Z_min", "sigma_xy_over_P", "rattlers", "max_overlap"})
    expectMember(s0, key, "stages[0]");
  EXPECT_EQ(s0.at("stress").get<double>(), 1);
  EXPECT_LE(std::abs(s0.at("strain").get<double>()), 0.05 + 1e-9);
  if (!s0.at("jammed").get<bool>()) {
    EXPECT_NEAR(s0.at("strain").get<double>(), 0.05, 1e-6);  // the strain limit
  }
  expectMember(summary.at("solver"), "steps", "solver");
  expectMember(summary.at("solver"), "factorizations", "solver");
  EXPECT_GT(summary.at("solver").at("steps").get<double>(), 0);
  expectMember(summary, "wall_seconds", "summary");
  expectMember(summary, "peak_rss_mb", "summary");

  // timeseries.tsv
  ASSERT_TRUE(fs::exists(run / "timeseries.tsv"));
  const io::TsvData t = io::readTsv(run / "timeseries.tsv");
  for (const char* column : {"time", "strain", "shear_rate", "sigma_xy", "pressure", "stage", "contacts",
                             "Z_nonrattler", "rattlers", "max_overlap", "max_nonaffine_velocity"})
    EXPECT_TRUE(t.columnIndex(column).has_value()) << "timeseries.tsv has no column " << column;
  ASSERT_FALSE(t.rows.empty());
  const std::vector<double> stageColumn = t.column("stage");
  for (std::size_t k = 0; k < stages.size(); ++k)
    EXPECT_NE(std::find(stageColumn.begin(), stageColumn.end(), static_cast<double>(k)), stageColumn.end())
        << "no time-series row for stage " << k;

  // Snapshots
  int xyz = 0, contacts = 0;
  ASSERT_TRUE(fs::is_directory(run / "snapshots"));
  for (const auto& e : fs::directory_iterator(run / "snapshots")) {
    const std::string name = e.path().filename().string();
    if (name.size() > 4 && name.substr(name.size() - 4) == ".xyz") ++xyz;
    if (name.size() > 13 && name.substr(name.size() - 13) == ".contacts.tsv") ++contacts;
  }
  EXPECT_GE(xyz, 1);
  EXPECT_GE(contacts, 1);

  // Atomic outputs: no temporary (hidden) file is left behind.
  EXPECT_EQ(hiddenFiles(run), std::vector<std::string>{});
  EXPECT_EQ(hiddenFiles(run / "snapshots"), std::vector<std::string>{});

  // The stage analysis in summary.json: time averages and the stage-end network.
  for (const char* key : {"Z_time_average", "sigma_xy_over_P_time_average", "shear_rate_time_average", "Z_min_sampled",
                          "stressed_particles", "stressed_contacts", "orientation_histogram", "stage_end_snapshot"})
    expectMember(s0, key, "stages[0]");
  // The time average of gdot is the stage's strain over its duration, whatever the sampling.
  EXPECT_NEAR(s0.at("shear_rate_time_average").get<double>(), s0.at("strain").get<double>() / s0.at("duration").get<double>(),
              1e-8 * std::abs(s0.at("strain").get<double>() / s0.at("duration").get<double>()));
  // The every-step minimum sees every state that the sampled minima see.
  EXPECT_LE(s0.at("Z_min_every_step").get<double>(), s0.at("Z_min_sampled").get<double>());
  EXPECT_LE(s0.at("Z_min_every_step").get<double>(), s0.at("Z_min").get<double>());
  EXPECT_EQ(s0.at("Z_min_strain_interval").get<double>(), 0.01);  // the default of output.zmin_strain_interval
  // The stage's start, one sample per 0.01 of its strain (0.05 or less: 5 at most) and its end.
  EXPECT_GE(s0.at("Z_min_samples").get<double>(), 2);
  EXPECT_LE(s0.at("Z_min_samples").get<double>(), 7);
  const io::Json& histogram = s0.at("orientation_histogram");
  ASSERT_EQ(histogram.size(), 36u);
  double histogramTotal = 0;
  for (std::size_t k = 0; k < histogram.size(); ++k) histogramTotal += histogram[k].get<double>();
  EXPECT_EQ(histogramTotal, s0.at("stressed_contacts").get<double>());
  EXPECT_GT(s0.at("stressed_particles").get<double>(), 0);
  EXPECT_LT(s0.at("stressed_particles").get<double>(), 32);

  // analyse recomputes the same stage fields from the files of a run whose summary lacks them
  // (a run of an older version): strip them, analyse, and they are back as they were.
  const std::string original = readFile(run / "summary.json");
  io::Json stripped = summary;
  io::Json& bare = stripped.at("stages")[0];
  for (const char* key : {"Z_time_average", "sigma_xy_over_P_time_average", "shear_rate_time_average", "Z_min_sampled",
                          "stressed_particles", "stressed_contacts", "orientation_histogram", "stage_end_snapshot"})
    bare.erase(key);
  ASSERT_FALSE(bare.contains("orientation_histogram"));
  writeFile(run / "summary.json", io::dumpJson(stripped, 1));
  o = shearjam("analyse run");
  EXPECT_EQ(o.status, 0) << o.err;
  EXPECT_EQ(readFile(run / "summary.json"), original);
  ASSERT_TRUE(fs::exists(run / "analysis.json"));
  const io::Json analysis = io::parseJson(readFile(run / "analysis.json"), "analysis.json");
  EXPECT_EQ(analysis.at("min_contacts").get<double>(), 2);
  EXPECT_EQ(analysis.at("snapshots").size(), static_cast<std::size_t>(contacts));
  ASSERT_EQ(analysis.at("stages").size(), 1u);
  EXPECT_EQ(analysis.at("stages")[0].at("orientation_histogram"), histogram);
  // The last snapshot is the stage end: its Z is the summary's.
  const io::Json& snaps = analysis.at("snapshots");
  EXPECT_NEAR(snaps[snaps.size() - 1].at("Z").get<double>(), s0.at("Z").get<double>(), 1e-12);
  EXPECT_EQ(hiddenFiles(run), std::vector<std::string>{});
  // Another rattler rule is an option; a bad value is refused.
  o = shearjam("analyse run --min-contacts 3");
  EXPECT_EQ(o.status, 0) << o.err;
  EXPECT_EQ(io::parseJson(readFile(run / "analysis.json")).at("min_contacts").get<double>(), 3);
  o = shearjam("analyse run --min-contacts two");
  EXPECT_EQ(o.status, 2);
  EXPECT_NE(o.err.find("--min-contacts"), std::string::npos) << o.err;
}

TEST_F(Cli, AnalyseOfANonRunIsRefused) {
  Outcome o = shearjam("analyse /nonexistent");
  EXPECT_EQ(o.status, 2);
  EXPECT_NE(o.err.find("/nonexistent"), std::string::npos) << o.err;
  fs::create_directories(path("empty"));
  o = shearjam("analyse empty");
  EXPECT_EQ(o.status, 2);
  EXPECT_FALSE(fs::exists(path("empty") / "analysis.json"));
  o = shearjam("analyse");
  EXPECT_EQ(o.status, 2);
}

// run.json says how the run started: the relaxed contact-free packing below jamming (no contact
// at t = 0), the minimum-overlap state above it; and where the case came from.
TEST_F(Cli, RunJsonRecordsTheInitialStateAndTheCaseSource) {
  const std::string quick = " --set system.particles=32 --set protocol.stage=1 --set protocol.max_strain=0.005 --quiet";
  Outcome o = shearjam("run --set system.area_fraction=0.75" + quick + " --out below");
  ASSERT_EQ(o.status, 0) << o.err;
  const io::Json below = io::parseJson(readFile(path("below") / "run.json"));
  EXPECT_EQ(below.at("initial_state").get<std::string>(), "contact_free");
  EXPECT_GE(below.at("initial_min_gap").get<double>(), 0.01);  // system.min_gap's default
  EXPECT_EQ(below.at("initial_max_overlap").get<double>(), 0);
  EXPECT_EQ(below.at("case_source").get<std::string>(), "default case");
  const io::TsvData t = io::readTsv(path("below") / "timeseries.tsv");
  ASSERT_FALSE(t.rows.empty());
  EXPECT_EQ(t.column("time")[0], 0);
  EXPECT_EQ(t.column("contacts")[0], 0) << "Z at t = 0 is 0 below jamming";
  EXPECT_EQ(t.column("Z_nonrattler")[0], 0);

  const std::string f = caseFile("[system]\narea_fraction = 0.87\n");
  o = shearjam("run " + quoted(f) + quick + " --out above");
  ASSERT_EQ(o.status, 0) << o.err;
  const io::Json above = io::parseJson(readFile(path("above") / "run.json"));
  EXPECT_EQ(above.at("initial_state").get<std::string>(), "minimum_overlap");
  EXPECT_LT(above.at("initial_min_gap").get<double>(), 0);
  EXPECT_DOUBLE_EQ(above.at("initial_max_overlap").get<double>(), -above.at("initial_min_gap").get<double>());
  EXPECT_EQ(above.at("case_source").get<std::string>(), f);
}

TEST_F(Cli, SameSeedGivesIdenticalStages) {
  const std::string args = "run --set system.particles=32 --set system.area_fraction=0.75 --set system.seed=3 "
                           "--set protocol.stage=1 --set protocol.stage=-1 --set protocol.max_strain=0.03 --quiet ";
  Outcome o = shearjam(args + "--out a");
  ASSERT_EQ(o.status, 0) << o.err;
  o = shearjam(args + "--out b");
  ASSERT_EQ(o.status, 0) << o.err;
  const io::Json a = io::parseJson(readFile(path("a") / "summary.json"), "a/summary.json");
  const io::Json b = io::parseJson(readFile(path("b") / "summary.json"), "b/summary.json");
  ASSERT_EQ(a.at("stages").size(), 2u);
  EXPECT_TRUE(a.at("stages") == b.at("stages")) << a.at("stages").dump(1) << "\n" << b.at("stages").dump(1);
  EXPECT_EQ(a.at("stages").dump(1), b.at("stages").dump(1));
  EXPECT_TRUE(a.at("solver") == b.at("solver"));
  EXPECT_EQ(readFile(path("a") / "timeseries.tsv"), readFile(path("b") / "timeseries.tsv"));
}

// ------------------------------------------------------------------------------------------------
// The shipped case files

const std::vector<std::string>& shippedCases() {
  static const std::vector<std::string> names{"reversal_phi077.ini", "sweep_area_fraction_mu_inf.ini",
                                              "sweep_friction_phi080.ini", "frictionless.ini"};
  return names;
}

TEST_F(Cli, ShippedCaseFilesParse) {
  for (const std::string& name : shippedCases()) {
    SCOPED_TRACE(name);
    const fs::path file = sourceDir() / "cases" / name;
    ASSERT_TRUE(fs::exists(file)) << file;
    const std::string text = readFile(file);
    EXPECT_EQ(text.rfind('#', 0), 0u) << "a case file starts with a comment naming what it reproduces";
    EXPECT_NE(text.find("Seto"), std::string::npos);
    io::Case c = io::parseCaseFile(file.string(), app::caseSchema());  // throws on any problem
    EXPECT_EQ(c.integer("system", "particles"), 1000) << "the paper's N";
    EXPECT_EQ(c.real("protocol", "max_strain"), 5) << "the paper's gamma_max";
    const std::vector<double> stages = c.reals("protocol", "stage");
    ASSERT_FALSE(stages.empty());
    EXPECT_EQ(stages[0], 1);
    // Every sweep value of the comments parses as an override too.
    if (name == "sweep_area_fraction_mu_inf.ini") {
      EXPECT_EQ(c.real("system", "area_fraction"), 0.80);
      EXPECT_TRUE(std::isinf(*c.offOrRealOrInfinity("effects", "friction")));
      for (const char* phi : {"0.75", "0.86"})
        for (const char* seed : {"1", "10"})
          EXPECT_NO_THROW(io::parseCaseFile(file.string(), app::caseSchema(),
                                            {std::string("system.area_fraction=") + phi, std::string("system.seed=") + seed}));
    }
    if (name == "sweep_friction_phi080.ini") {
      EXPECT_EQ(c.real("system", "area_fraction"), 0.80);
      for (const char* mu : {"0.1", "0.2", "0.5", "1", "inf"}) {
        const io::Case m = io::parseCaseFile(file.string(), app::caseSchema(), {std::string("effects.friction=") + mu});
        EXPECT_TRUE(m.offOrRealOrInfinity("effects", "friction").has_value()) << mu;
      }
    }
    if (name == "reversal_phi077.ini") {
      EXPECT_EQ(c.real("system", "area_fraction"), 0.77);
      // Its comment names the embedded default case's N: keep it true.
      const io::Case builtIn = io::parseCaseText(app::kDefaultCase, "default case", app::caseSchema());
      EXPECT_NE(text.find("same test at N = " + std::to_string(builtIn.integer("system", "particles"))), std::string::npos);
      EXPECT_TRUE(std::isinf(*c.offOrRealOrInfinity("effects", "friction")));
      EXPECT_EQ(stages, (std::vector<double>{1, -1, 0}));
    }
    if (name == "frictionless.ini") {
      EXPECT_FALSE(c.offOrRealOrInfinity("effects", "friction").has_value());
      EXPECT_FALSE(c.sectionEnabled("friction"));
      EXPECT_GE(c.real("system", "area_fraction"), 0.8);
    }
  }
}

// Each shipped case runs, small and short but with its own stages and effects, and leaves the
// outputs a user reads: summary.json with one entry per stage of the case at the stress it asks
// for, each stage ended at its strain limit or jammed; run.json with the particle count asked for;
// a time series covering every stage with finite values; a stage-end snapshot per stage.
TEST_F(Cli, ShippedCaseFilesRun) {
  constexpr double kMaxStrain = 0.001;
  for (const std::string& name : shippedCases()) {
    SCOPED_TRACE(name);
    const fs::path file = sourceDir() / "cases" / name;
    const std::string overrides = " --set system.particles=16 --set protocol.max_strain=0.001";
    const io::Case c = io::parseCaseFile(file.string(), app::caseSchema(),
                                         {"system.particles=16", "protocol.max_strain=0.001"});
    const std::vector<double> stress = c.reals("protocol", "stage");
    const Outcome o = shearjam("run " + quoted(file.string()) + overrides + " --quiet --out " + quoted(name));
    ASSERT_EQ(o.status, 0) << o.err;
    const fs::path run = path(name);

    ASSERT_TRUE(fs::exists(run / "summary.json"));
    const io::Json summary = io::parseJson(readFile(run / "summary.json"), "summary.json");
    const io::Json& stages = summary.at("stages");
    ASSERT_TRUE(stages.is_array());
    ASSERT_EQ(stages.size(), stress.size()) << "one summary entry per stage of the case";
    for (std::size_t k = 0; k < stages.size(); ++k) {
      const io::Json& st = stages[k];
      SCOPED_TRACE("stage " + std::to_string(k));
      EXPECT_EQ(st.at("stress").get<double>(), stress[k]);
      const double strain = std::abs(st.at("strain").get<double>());
      EXPECT_LE(strain, kMaxStrain + 1e-9);
      // A zero-stress stage that stops is at rest, never jammed; the others jam or reach the limit.
      EXPECT_FALSE(stress[k] == 0 && st.at("jammed").get<bool>()) << "a zero-stress stage reported jammed";
      EXPECT_EQ(st.at("at_rest").get<bool>(), st.at("end").get<std::string>() == "at_rest");
      if (!st.at("jammed").get<bool>() && !st.at("at_rest").get<bool>()) {
        EXPECT_NEAR(strain, kMaxStrain, 1e-6) << "ended neither jammed, at rest nor at the limit";
      }
      for (const char* key : {"Z", "Z_min", "rattlers", "max_overlap", "duration"}) {
        expectMember(st, key, "stage");
        if (st.contains(key)) {
          EXPECT_TRUE(std::isfinite(st.at(key).get<double>())) << key;
        }
      }
      EXPECT_GE(st.at("Z").get<double>(), 0);
      EXPECT_LE(st.at("Z_min").get<double>(), st.at("Z").get<double>());
      EXPECT_GT(st.at("duration").get<double>(), 0);
    }
    EXPECT_GT(summary.at("solver").at("steps").get<double>(), 0);

    const io::Json runJson = io::parseJson(readFile(run / "run.json"), "run.json");
    EXPECT_EQ(runJson.at("particles").get<double>(), 16);

    const io::TsvData t = io::readTsv(run / "timeseries.tsv");
    ASSERT_FALSE(t.rows.empty());
    for (const auto& row : t.rows)
      for (double value : row) EXPECT_TRUE(std::isfinite(value)) << "a time-series value is not finite";
    const std::vector<double> stageColumn = t.column("stage");
    for (std::size_t k = 0; k < stress.size(); ++k)
      EXPECT_NE(std::find(stageColumn.begin(), stageColumn.end(), static_cast<double>(k)), stageColumn.end())
          << "no time-series row for stage " << k;

    int stageEnds = 0;
    for (const auto& e : fs::directory_iterator(run / "snapshots"))
      if (e.path().filename().string().find("_stage") != std::string::npos &&
          e.path().extension() == ".xyz")
        ++stageEnds;
    EXPECT_EQ(stageEnds, static_cast<int>(stress.size()));
  }
}

// A numerical failure (here the step budget running out) writes a diagnostic and the last good
// state, keeps the time series so far, exits with status 3 and leaves no partial file.
TEST_F(Cli, NumericalFailureWritesDiagnosticAndLastGoodState) {
  const Outcome o = shearjam("run --quiet --set system.particles=32 --set system.area_fraction=0.8 "
                             "--set protocol.max_steps=40 --out out");
  EXPECT_EQ(o.status, 3) << o.err;
  EXPECT_NE(o.err.find("protocol.max_steps"), std::string::npos) << o.err;
  const io::Json f = io::parseJson(readFile(path("out") / "failure.json"));
  EXPECT_NE(f.at("error").get<std::string>().find("step budget"), std::string::npos);
  EXPECT_GT(f.at("time").get<double>(), 0);
  EXPECT_EQ(f.at("stage").get<double>(), 0);
  EXPECT_TRUE(f.contains("strain") && f.contains("worst_particle"));
  EXPECT_TRUE(f.at("finished_stages").is_array());
  EXPECT_TRUE(fs::exists(path("out") / "checkpoint.json"));
  EXPECT_TRUE(fs::exists(path("out") / "last_good.conf"));
  EXPECT_TRUE(fs::exists(path("out") / "timeseries.tsv"));
  EXPECT_FALSE(fs::exists(path("out") / "summary.json"));
  for (const auto& e : fs::recursive_directory_iterator(path("out")))
    EXPECT_NE(e.path().filename().string()[0], '.') << "temporary left behind: " << e.path();
}

}  // namespace
}  // namespace shearjam
