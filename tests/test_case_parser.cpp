// Case files: declarations, parsing, validation messages, getters, toIni and generated docs.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "shearjam/casefile/Case.hpp"
#include "shearjam/casefile/CaseParser.hpp"
#include "shearjam/casefile/EditDistance.hpp"
#include "shearjam/casefile/Schema.hpp"
#include "shearjam/casefile/SchemaDocs.hpp"
#include "shearjam/core/Errors.hpp"

namespace {

using namespace shearjam::io;
namespace fs = std::filesystem;

// A small schema shaped like the real one: an always-on [effects] section that switches
// [friction] on and off, required and defaulted keys, a repeated key, every type.
Schema testSchema() {
  Schema schema;
  schema.addSection({.name = "effects", .help = "Which physics is on"});
  schema.addSection({.name = "contact", .help = "Contact forces"});
  schema.addSection({.name = "friction",
                     .help = "Coulomb friction",
                     .enabledBy = "effects.friction = <mu>|inf",
                     .enabled = [](const Case& c) { return c.offOrRealOrInfinity("effects", "friction").has_value(); }});
  schema.addSection({.name = "protocol", .help = "Imposed stress steps"});
  schema.addSection({.name = "output", .help = "What to write"});

  schema.add({.section = "effects", .key = "friction", .type = ParamType::OffOrRealOrInfinity,
              .defaultValue = "off", .min = 0.0, .minExclusive = true, .help = "Friction coefficient"});
  schema.add({.section = "effects", .key = "lubrication", .type = ParamType::Boolean, .defaultValue = "on"});
  schema.add({.section = "contact", .key = "kn", .type = ParamType::Real, .unit = "F0/a",
              .min = 0.0, .minExclusive = true, .help = "Normal stiffness"});
  schema.add({.section = "contact", .key = "kt", .type = ParamType::Real, .unit = "F0/a",
              .defaultValue = "50", .min = 0.0, .help = "Tangential stiffness"});
  schema.add({.section = "contact", .key = "restitution", .type = ParamType::RealOrInfinity,
              .defaultValue = "inf", .min = 0.0});
  schema.add({.section = "contact", .key = "particles", .type = ParamType::Integer, .defaultValue = "100",
              .min = 2.0});
  schema.add({.section = "friction", .key = "mu_r", .type = ParamType::Real, .defaultValue = "0", .min = 0.0});
  schema.add({.section = "friction", .key = "model", .type = ParamType::Choice, .defaultValue = "spring",
              .choices = {"spring", "viscous"}});
  schema.add({.section = "protocol", .key = "stage", .type = ParamType::Real, .unit = "sigma0",
              .defaultValue = "", .repeated = true, .help = "Stress of each stage"});
  schema.add({.section = "output", .key = "directory", .type = ParamType::Path, .defaultValue = "out"});
  schema.add({.section = "output", .key = "label", .type = ParamType::String, .defaultValue = ""});
  return schema;
}

const std::string kMinimalCase = "[contact]\nkn = 1e4\n";

// The message of the InputError `parse` throws (a test failure for anything else).
template <class Parse>
std::string inputErrorOf(Parse parse) {
  try {
    parse();
  } catch (const shearjam::InputError& e) {
    return e.what();
  } catch (const std::exception& e) {
    ADD_FAILURE() << "expected InputError, got another exception: " << e.what();
    return {};
  }
  ADD_FAILURE() << "expected InputError, nothing was thrown";
  return {};
}

std::string errorForText(const std::string& text, const std::vector<std::string>& overrides = {}) {
  const Schema schema = testSchema();
  return inputErrorOf([&] { parseCaseText(text, "cases/x.ini", schema, overrides); });
}

#define EXPECT_CONTAINS(haystack, needle) \
  EXPECT_NE(std::string(haystack).find(needle), std::string::npos) << "message: " << (haystack)

// A fresh directory for files a test writes, removed afterwards.
class CaseFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    directory_ = fs::temp_directory_path() /
                 ("shearjam-case-" + std::to_string(::getpid()) + "-" +
                  ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(directory_);
    fs::create_directories(directory_);
  }
  void TearDown() override { fs::remove_all(directory_); }

  fs::path write(const std::string& name, const std::string& text) const {
    const fs::path path = directory_ / name;
    std::ofstream(path) << text;
    return path;
  }

  fs::path directory_;
};

TEST(CaseParser, DefaultsAreFilledAndSourcesRecorded) {
  const Case c = parseCaseText(kMinimalCase, "cases/x.ini", testSchema(), {});
  EXPECT_EQ(c.real("contact", "kn"), 1e4);
  EXPECT_EQ(c.real("contact", "kt"), 50.0);
  EXPECT_EQ(c.integer("contact", "particles"), 100);
  EXPECT_TRUE(c.boolean("effects", "lubrication"));
  EXPECT_TRUE(std::isinf(c.realOrInfinity("contact", "restitution")));
  EXPECT_FALSE(c.offOrRealOrInfinity("effects", "friction").has_value());
  EXPECT_EQ(c.path("output", "directory"), fs::path("out"));
  EXPECT_EQ(c.string("output", "label"), "");
  EXPECT_TRUE(c.reals("protocol", "stage").empty());
  EXPECT_TRUE(c.isSet("contact", "kn"));
  EXPECT_FALSE(c.isSet("contact", "kt"));
  EXPECT_EQ(c.source("contact", "kn"), ValueSource::File);
  EXPECT_EQ(c.source("contact", "kt"), ValueSource::Default);
  EXPECT_FALSE(c.sectionEnabled("friction"));
  EXPECT_EQ(c.sourceName(), "cases/x.ini");
}

TEST(CaseParser, CommentsAndBlanksAreAllowed) {
  const std::string text =
      "# a comment\n"
      "; another comment\n"
      "\n"
      "[ contact ]   # header with a comment\n"
      "  kn = 2e3   ; stiffness\n"
      "kt=7 # inline\r\n"
      "[output]\n"
      "label = a;b\n";
  const Case c = parseCaseText(text, "cases/x.ini", testSchema(), {});
  EXPECT_EQ(c.real("contact", "kn"), 2e3);
  EXPECT_EQ(c.real("contact", "kt"), 7.0);
  EXPECT_EQ(c.string("output", "label"), "a;b");  // ';' only starts a comment after a blank
}

TEST(CaseParser, ByteOrderMarkAndValuesWithEqualsSigns) {
  const Case c = parseCaseText("\xEF\xBB\xBF" + kMinimalCase + "[output]\nlabel = a=b\n", "x", testSchema(), {"output.directory=d=1"});
  EXPECT_EQ(c.real("contact", "kn"), 1e4);
  EXPECT_EQ(c.string("output", "label"), "a=b");
  EXPECT_EQ(c.string("output", "directory"), "d=1");
}

TEST(CaseParser, EmptyPathMeansNone) {
  const Case c = parseCaseText(kMinimalCase + "[output]\ndirectory =\n", "x", testSchema(), {});
  EXPECT_TRUE(c.path("output", "directory").empty());
  EXPECT_TRUE(c.isSet("output", "directory"));
}

TEST(CaseParser, RepeatedKeyKeepsOrder) {
  const Case c = parseCaseText(kMinimalCase + "[protocol]\nstage = 1\nstage = -1\nstage = 0.5\n", "x",
                               testSchema(), {});
  EXPECT_EQ(c.reals("protocol", "stage"), (std::vector<double>{1, -1, 0.5}));
  EXPECT_EQ(c.strings("protocol", "stage"), (std::vector<std::string>{"1", "-1", "0.5"}));
}

TEST(CaseParser, BooleanSpellings) {
  for (const char* on : {"on", "true", "yes", "1", "ON", "True"})
    EXPECT_TRUE(parseCaseText(kMinimalCase + "[effects]\nlubrication = " + on + "\n", "x", testSchema(), {})
                    .boolean("effects", "lubrication"))
        << on;
  for (const char* off : {"off", "false", "no", "0"})
    EXPECT_FALSE(parseCaseText(kMinimalCase + "[effects]\nlubrication = " + off + "\n", "x", testSchema(), {})
                     .boolean("effects", "lubrication"))
        << off;
}

TEST(CaseParser, FrictionOffRealOrInfinity) {
  const Schema schema = testSchema();
  EXPECT_EQ(*parseCaseText(kMinimalCase + "[effects]\nfriction = 0.5\n", "x", schema, {})
                 .offOrRealOrInfinity("effects", "friction"),
            0.5);
  const auto infinite =
      parseCaseText(kMinimalCase + "[effects]\nfriction = inf\n", "x", schema, {}).offOrRealOrInfinity("effects", "friction");
  ASSERT_TRUE(infinite.has_value());
  EXPECT_TRUE(std::isinf(*infinite) && *infinite > 0);
  EXPECT_FALSE(parseCaseText(kMinimalCase + "[effects]\nfriction = off\n", "x", schema, {})
                   .offOrRealOrInfinity("effects", "friction")
                   .has_value());
}

TEST(CaseParser, EnabledSectionAccepted) {
  const Case c =
      parseCaseText(kMinimalCase + "[effects]\nfriction = 0.5\n[friction]\nmu_r = 0.1\nmodel = viscous\n", "x",
                    testSchema(), {});
  EXPECT_TRUE(c.sectionEnabled("friction"));
  EXPECT_EQ(c.real("friction", "mu_r"), 0.1);
  EXPECT_EQ(c.string("friction", "model"), "viscous");
}

TEST(CaseParser, UnknownKeySuggestsNearMiss) {
  const std::string message = errorForText("[contact]\nkn = 1\nknn = 3\n");
  EXPECT_CONTAINS(message, "cases/x.ini");
  EXPECT_CONTAINS(message, "[contact] knn");
  EXPECT_CONTAINS(message, "unknown key");
  EXPECT_CONTAINS(message, "did you mean 'kn'?");
  EXPECT_CONTAINS(message, "line 3");
}

TEST(CaseParser, UnknownKeyInWrongSectionPointsToTheRightOne) {
  const std::string message = errorForText(kMinimalCase + "[output]\nmu_r = 0.1\n");
  EXPECT_CONTAINS(message, "[output] mu_r");
  EXPECT_CONTAINS(message, "did you mean [friction] mu_r?");
}

TEST(CaseParser, UnknownSectionSuggestsNearMiss) {
  const std::string message = errorForText(kMinimalCase + "[frction]\nmu_r = 0\n");
  EXPECT_CONTAINS(message, "cases/x.ini");
  EXPECT_CONTAINS(message, "[frction]");
  EXPECT_CONTAINS(message, "unknown section");
  EXPECT_CONTAINS(message, "did you mean [friction]?");
  EXPECT_CONTAINS(message, "line 3");
}

TEST(CaseParser, BadTypeNamesKeyExpectationAndValue) {
  const std::string message = errorForText("[contact]\nkn = stiff\n");
  EXPECT_CONTAINS(message, "cases/x.ini: [contact] kn: expected a real number > 0 (F0/a), got \"stiff\"");
  EXPECT_CONTAINS(errorForText(kMinimalCase + "particles = 2.5\n"), "[contact] particles: expected an integer >= 2");
  EXPECT_CONTAINS(errorForText(kMinimalCase + "[effects]\nlubrication = maybe\n"),
                  "[effects] lubrication: expected on or off");
  EXPECT_CONTAINS(errorForText(kMinimalCase + "[effects]\nfriction = 0.5\n[friction]\nmodel = sprung\n"),
                  "[friction] model: expected one of \"spring\", \"viscous\", got \"sprung\" (did you mean \"spring\"?)");
}

TEST(CaseParser, NaNAndInfinityRejectedWhereNotAllowed) {
  for (const char* bad : {"nan", "NaN", "inf", "-inf", "infinity"}) {
    const std::string message = errorForText(std::string("[contact]\nkn = ") + bad + "\n");
    EXPECT_CONTAINS(message, "[contact] kn: expected a real number > 0 (F0/a), got \"" + std::string(bad) + "\"");
  }
  EXPECT_CONTAINS(errorForText(kMinimalCase + "restitution = nan\n"),
                  "[contact] restitution: expected a real number >= 0 or inf");
  EXPECT_CONTAINS(errorForText(kMinimalCase + "restitution = -inf\n"), "[contact] restitution");
  EXPECT_CONTAINS(errorForText(kMinimalCase + "[effects]\nfriction = nan\n"),
                  "[effects] friction: expected off, a real number > 0, or inf");
}

TEST(CaseParser, OutOfRangeRejected) {
  EXPECT_CONTAINS(errorForText("[contact]\nkn = -3\n"),
                  "cases/x.ini: [contact] kn: expected a real number > 0 (F0/a), got \"-3\" (line 2)");
  EXPECT_CONTAINS(errorForText("[contact]\nkn = 0\n"), "got \"0\"");
  EXPECT_CONTAINS(errorForText(kMinimalCase + "particles = 1\n"), "[contact] particles: expected an integer >= 2, got \"1\"");
  EXPECT_CONTAINS(errorForText(kMinimalCase + "[effects]\nfriction = 0\n"), "[effects] friction");
  EXPECT_CONTAINS(errorForText("[contact]\nkn = 1e999\n"), "got \"1e999\"");
}

TEST(CaseParser, MissingRequiredKey) {
  const std::string message = errorForText("[contact]\nkt = 3\n");
  EXPECT_CONTAINS(message, "cases/x.ini: [contact] kn: missing required key");
  EXPECT_CONTAINS(message, "expected a real number > 0 (F0/a)");
}

TEST(CaseParser, NonRepeatedKeyGivenTwice) {
  const std::string message = errorForText("[contact]\nkn = 1\n\nkn = 2\n");
  EXPECT_CONTAINS(message, "cases/x.ini: [contact] kn: given twice (lines 2 and 4)");
  EXPECT_CONTAINS(message, "expected a single value");
  EXPECT_CONTAINS(errorForText(kMinimalCase, {"contact.kt=1", "contact.kt=2"}), "--set: [contact] kt: given twice");
}

TEST(CaseParser, DisabledSectionRejected) {
  const std::string message = errorForText(kMinimalCase + "[friction]\nmu_r = 0.2\n");
  EXPECT_CONTAINS(message, "cases/x.ini: [friction] given but the effect is off "
                           "(enable it with effects.friction = <mu>|inf)");
  EXPECT_CONTAINS(message, "[friction] mu_r");
  EXPECT_CONTAINS(message, "line 4");
  EXPECT_CONTAINS(errorForText(kMinimalCase, {"friction.mu_r=0.2"}), "--set: [friction] given but the effect is off");
}

TEST(CaseParser, SyntaxErrorsHaveLineNumbers) {
  EXPECT_CONTAINS(errorForText("[contact]\nkn 3\n"),
                  "cases/x.ini: expected \"key = value\" or \"[section]\", got \"kn 3\" (line 2)");
  EXPECT_CONTAINS(errorForText("kn = 3\n[contact]\nkn = 1\n"), "cases/x.ini: expected a section header before \"kn = 3\"");
  EXPECT_CONTAINS(errorForText("[contact\nkn = 1\n"), "expected a section header \"[name]\", got \"[contact\" (line 1)");
  EXPECT_CONTAINS(errorForText("[contact]\n= 1\n"), "expected \"key = value\", got \"= 1\" (no key before '=') (line 2)");
  EXPECT_CONTAINS(errorForText("[]\n"), "expected a section header \"[name]\", got \"[]\" (line 1)");
}

TEST(CaseParser, AllProblemsReportedAtOnceInLineOrder) {
  const std::string message = errorForText("[contact]\nkn = -1\nkt = x\n[nope]\nfoo\n", {"contact.kt=-1"});
  const std::vector<std::string> expectedOrder = {"[contact] kn", "[contact] kt", "[nope]", "\"foo\"", "--set: [contact] kt"};
  std::size_t from = 0;
  for (const std::string& part : expectedOrder) {
    const std::size_t at = message.find(part, from);
    EXPECT_NE(at, std::string::npos) << "\"" << part << "\" missing or out of order in:\n" << message;
    if (at != std::string::npos) from = at;
  }
}

TEST(CaseParser, BoundsAreWrittenAsPeopleWriteThem) {
  Schema schema;
  schema.addSection({.name = "s"});
  schema.add({.section = "s", .key = "x", .min = 1e-6, .max = 1e6, .maxExclusive = true});
  EXPECT_CONTAINS(inputErrorOf([&] { parseCaseText("[s]\nx = 0\n", "f", schema, {}); }),
                  "[s] x: expected a real number in [1e-6, 1e6), got \"0\"");
}

TEST(CaseParser, SetOverridesFileValue) {
  const Case c = parseCaseText("[contact]\nkn = 1\n", "x", testSchema(), {"contact.kn=5", " contact.kt = 8 "});
  EXPECT_EQ(c.real("contact", "kn"), 5.0);
  EXPECT_EQ(c.real("contact", "kt"), 8.0);
  EXPECT_EQ(c.source("contact", "kn"), ValueSource::CommandLine);
  EXPECT_TRUE(c.isSet("contact", "kt"));
}

TEST(CaseParser, SetReplacesRepeatedList) {
  const Case c = parseCaseText(kMinimalCase + "[protocol]\nstage = 1\nstage = 2\n", "x", testSchema(),
                               {"protocol.stage=3", "protocol.stage=-4"});
  EXPECT_EQ(c.reals("protocol", "stage"), (std::vector<double>{3, -4}));
}

TEST(CaseParser, SetIsValidated) {
  EXPECT_CONTAINS(errorForText(kMinimalCase, {"contact.kn=-3"}),
                  "--set: [contact] kn: expected a real number > 0 (F0/a), got \"-3\"");
  EXPECT_CONTAINS(errorForText(kMinimalCase, {"contact.knn=3"}), "--set: [contact] knn: unknown key (did you mean 'kn'?)");
  EXPECT_CONTAINS(errorForText(kMinimalCase, {"contat.kn=3"}), "--set: [contat]: unknown section (did you mean [contact]?)");
  EXPECT_CONTAINS(errorForText(kMinimalCase, {"output.label=a#b"}), "--set: [output] label: expected a value without '#'");
}

TEST(CaseParser, MalformedSetRejected) {
  const std::string noEquals = errorForText(kMinimalCase, {"contact.kn"});
  EXPECT_CONTAINS(noEquals, "--set");
  EXPECT_CONTAINS(noEquals, "\"contact.kn\": expected section.key=value");
  EXPECT_CONTAINS(noEquals, "no '='");
  const std::string noDot = errorForText(kMinimalCase, {"kn=3"});
  EXPECT_CONTAINS(noDot, "--set: \"kn=3\": expected section.key=value");
  EXPECT_CONTAINS(errorForText(kMinimalCase, {".kn=3"}), "expected section.key=value");
  EXPECT_CONTAINS(errorForText(kMinimalCase, {"contact.=3"}), "expected section.key=value");
}

TEST_F(CaseFileTest, ParsesAFile) {
  const fs::path path = write("good.ini", kMinimalCase);
  const Case c = parseCaseFile(path.string(), testSchema(), {});
  EXPECT_EQ(c.real("contact", "kn"), 1e4);
  EXPECT_EQ(c.sourceName(), path.string());
}

TEST_F(CaseFileTest, ErrorsNameTheFile) {
  const fs::path path = write("bad.ini", "[contact]\nkn = -3\n");
  const Schema schema = testSchema();
  const std::string message = inputErrorOf([&] { parseCaseFile(path.string(), schema, {}); });
  EXPECT_CONTAINS(message, path.string() + ": [contact] kn: expected a real number > 0 (F0/a), got \"-3\"");
}

TEST_F(CaseFileTest, MissingFileRejected) {
  const std::string path = (directory_ / "absent.ini").string();
  const Schema schema = testSchema();
  const std::string message = inputErrorOf([&] { parseCaseFile(path, schema, {}); });
  EXPECT_CONTAINS(message, path + ": cannot read the case file");
  EXPECT_CONTAINS(message, "no such file");
}

TEST_F(CaseFileTest, UnreadableFileRejected) {
  // Root reads any file whatever its mode, so unreadability is tested with a directory.
  const Schema schema = testSchema();
  const std::string message = inputErrorOf([&] { parseCaseFile(directory_.string(), schema, {}); });
  EXPECT_CONTAINS(message, directory_.string() + ": cannot read the case file: it is a directory");
}

TEST(CaseToIni, RoundTripGivesTheSameCase) {
  const Schema schema = testSchema();
  const Case original =
      parseCaseText("[effects]\nfriction = 0.5\n[contact]\nkn = 1e4\n[protocol]\nstage = 1\nstage = -1\n"
                    "[friction]\nmodel = viscous\n",
                    "cases/x.ini", schema, {"output.label=run 1", "contact.kt=3"});
  const std::string ini = original.toIni();
  const Case reread = parseCaseText(ini, "recorded.ini", schema, {});
  EXPECT_TRUE(reread.sameValues(original)) << ini;
  EXPECT_EQ(reread.reals("protocol", "stage"), (std::vector<double>{1, -1}));
  EXPECT_EQ(reread.string("output", "label"), "run 1");
  EXPECT_EQ(reread.real("contact", "kt"), 3.0);
  // Written defaults read back as file values, so the text settles after one round.
  const std::string again = reread.toIni();
  EXPECT_EQ(parseCaseText(again, "recorded.ini", schema, {}).toIni(), again);
}

TEST(CaseToIni, DisabledSectionsAreLeftOut) {
  const Schema schema = testSchema();
  const Case original = parseCaseText(kMinimalCase, "x", schema, {});
  const std::string ini = original.toIni();
  EXPECT_EQ(ini.find("[friction]"), std::string::npos) << ini;
  EXPECT_NE(ini.find("kt = 50"), std::string::npos) << ini;  // defaults are written out
  EXPECT_TRUE(parseCaseText(ini, "y", schema, {}).sameValues(original));
}

TEST(CaseToIni, SameValuesDetectsDifferences) {
  const Schema schema = testSchema();
  const Case a = parseCaseText(kMinimalCase, "x", schema, {});
  const Case b = parseCaseText(kMinimalCase, "x", schema, {"contact.kt=1"});
  EXPECT_FALSE(a.sameValues(b));
}

TEST(CaseGetters, UndeclaredOrMistypedKeyIsALogicError) {
  const Case c = parseCaseText(kMinimalCase, "x", testSchema(), {});
  EXPECT_THROW(c.real("contact", "nope"), std::logic_error);
  EXPECT_THROW(c.real("nope", "kn"), std::logic_error);
  EXPECT_THROW(c.isSet("contact", "nope"), std::logic_error);
  EXPECT_THROW(c.boolean("contact", "kn"), std::logic_error);       // wrong type
  EXPECT_THROW(c.real("protocol", "stage"), std::logic_error);      // repeated: use reals()
  EXPECT_THROW(c.reals("contact", "kn"), std::logic_error);         // not repeated
  EXPECT_THROW(c.integer("contact", "kn"), std::logic_error);
  try {
    c.real("contact", "kx");
  } catch (const shearjam::InputError&) {
    FAIL() << "a programming error must not look like bad input";
  } catch (const std::logic_error& e) {
    EXPECT_CONTAINS(e.what(), "[contact] kx");
  }
}

TEST(CaseGetters, AssignRejectsInvalidValues) {
  Case c(testSchema(), "built");
  EXPECT_THROW(c.assign("contact", "kn", {"-1"}, ValueSource::File), std::logic_error);
  EXPECT_THROW(c.assign("contact", "kn", {"1", "2"}, ValueSource::File), std::logic_error);
  c.assign("contact", "kn", {"2"}, ValueSource::File);
  EXPECT_EQ(c.real("contact", "kn"), 2.0);
  EXPECT_FALSE(Case(testSchema()).hasValue("contact", "kn"));
}

TEST(CaseSchema, DuplicateOrInconsistentDeclarationsAreLogicErrors) {
  Schema schema = testSchema();
  EXPECT_THROW(schema.addSection({.name = "contact"}), std::logic_error);
  EXPECT_THROW(schema.add({.section = "contact", .key = "kn", .type = ParamType::Real}), std::logic_error);
  EXPECT_THROW(schema.add({.section = "nosuch", .key = "x"}), std::logic_error);
  EXPECT_THROW(schema.add({.section = "contact", .key = "bad.key"}), std::logic_error);
  EXPECT_THROW(schema.add({.section = "contact", .key = "x", .defaultValue = "-1", .min = 0.0}), std::logic_error);
  EXPECT_THROW(schema.add({.section = "contact", .key = "y", .type = ParamType::Choice}), std::logic_error);
  EXPECT_THROW(schema.add({.section = "contact", .key = "z", .min = 2.0, .max = 1.0}), std::logic_error);
  EXPECT_THROW(schema.addSection({.name = "bad name"}), std::logic_error);
}

// A key moved to another section (ParameterDecl::formerNames): its old name is read as the key,
// from a file and from --set; both names at once are one key given twice; toIni writes the new
// name; the docs say what it was.
Schema schemaWithAMovedKey() {
  Schema schema = testSchema();
  ParameterDecl moved{.section = "protocol", .key = "max_steps", .type = ParamType::Integer, .defaultValue = "100",
                      .min = 1.0, .help = "Step budget"};
  moved.formerNames = {"contact.max_steps"};
  schema.add(moved);
  return schema;
}

TEST(CaseSchema, AFormerNameIsReadAsTheMovedKey) {
  const Schema schema = schemaWithAMovedKey();
  const Case fromFile = parseCaseText(kMinimalCase + "max_steps = 40\n", "cases/x.ini", schema, {});
  EXPECT_EQ(fromFile.integer("protocol", "max_steps"), 40);
  EXPECT_EQ(fromFile.source("protocol", "max_steps"), ValueSource::File);
  const Case fromSet = parseCaseText(kMinimalCase, "cases/x.ini", schema, {"contact.max_steps=7"});
  EXPECT_EQ(fromSet.integer("protocol", "max_steps"), 7);
  const std::string ini = fromFile.toIni();
  EXPECT_CONTAINS(ini, "[protocol]");
  EXPECT_EQ(parseCaseText(ini, "again.ini", schema, {}).integer("protocol", "max_steps"), 40);
  const std::string both = inputErrorOf(
      [&] { parseCaseText(kMinimalCase + "max_steps = 40\n[protocol]\nmax_steps = 50\n", "cases/x.ini", schema, {}); });
  EXPECT_CONTAINS(both, "[protocol] max_steps: given twice");
  const std::string bad = inputErrorOf([&] { parseCaseText(kMinimalCase + "max_steps = 0\n", "cases/x.ini", schema, {}); });
  EXPECT_CONTAINS(bad, "max_steps: expected");
  EXPECT_CONTAINS(schemaMarkdown(schema), "Step budget (formerly contact.max_steps, still read)");
  EXPECT_CONTAINS(schemaText(schema), "formerly contact.max_steps, still read");
}

TEST(CaseSchema, AFormerNameThatIsTakenIsALogicError) {
  Schema schema = schemaWithAMovedKey();
  ParameterDecl clash{.section = "protocol", .key = "other", .type = ParamType::Integer, .defaultValue = "1"};
  clash.formerNames = {"contact.kn"};  // a current key
  EXPECT_THROW(schema.add(clash), std::logic_error);
  clash.formerNames = {"contact.max_steps"};  // another key's former name
  EXPECT_THROW(schema.add(clash), std::logic_error);
  clash.formerNames = {"no_dot"};
  EXPECT_THROW(schema.add(clash), std::logic_error);
  EXPECT_THROW(schema.add({.section = "contact", .key = "max_steps", .type = ParamType::Integer}), std::logic_error);
}

TEST(CaseSchema, FindAndList) {
  const Schema schema = testSchema();
  ASSERT_NE(schema.find("contact", "kn"), nullptr);
  EXPECT_EQ(schema.find("contact", "kn")->unit, "F0/a");
  EXPECT_EQ(schema.find("contact", "mu_r"), nullptr);
  ASSERT_NE(schema.findSection("friction"), nullptr);
  EXPECT_EQ(schema.findSection("friction")->enabledBy, "effects.friction = <mu>|inf");
  EXPECT_EQ(schema.sections().size(), 5u);
  EXPECT_EQ(schema.parametersOf("contact").size(), 4u);
  EXPECT_EQ(schema.parametersOf("contact").front()->key, "kn");
}

TEST(CaseSchemaDocs, TextListsEveryKey) {
  const std::string text = schemaText(testSchema());
  EXPECT_CONTAINS(text, "[contact]");
  EXPECT_CONTAINS(text, "kn");
  EXPECT_CONTAINS(text, "F0/a");
  EXPECT_CONTAINS(text, "required");
  EXPECT_CONTAINS(text, "> 0");
  EXPECT_CONTAINS(text, "Normal stiffness");
  EXPECT_CONTAINS(text, "effects.friction = <mu>|inf");
  EXPECT_CONTAINS(text, "real, repeated");
}

TEST(CaseSchemaDocs, MarkdownHasOneTablePerSection) {
  const std::string md = schemaMarkdown(testSchema());
  EXPECT_CONTAINS(md, "## [contact]");
  EXPECT_CONTAINS(md, "| Key | Type | Unit | Default | Allowed | Description |");
  EXPECT_CONTAINS(md, "| `kn` | real | F0/a | *required* | > 0 | Normal stiffness |");
  EXPECT_CONTAINS(md, "| `kt` | real | F0/a | `50` | >= 0 | Tangential stiffness |");
  EXPECT_CONTAINS(md, "Allowed only with `effects.friction = <mu>|inf`.");
  EXPECT_CONTAINS(md, "| `model` | choice |  | `spring` | spring, viscous |");
}

TEST(IoEditDistance, CountsEditsAndSwaps) {
  EXPECT_EQ(editDistance("kn", "kn"), 0u);
  EXPECT_EQ(editDistance("kn", "knn"), 1u);
  EXPECT_EQ(editDistance("kn", "nk"), 1u);
  EXPECT_EQ(editDistance("friction", "frction"), 1u);
  EXPECT_EQ(editDistance("Kn", "kn"), 0u);
  EXPECT_EQ(editDistance("", "abc"), 3u);
  EXPECT_EQ(closestMatch("kx", {"kt", "kn"}), std::optional<std::string>("kt"));
  EXPECT_EQ(closestMatch("mu", {"kn"}), std::nullopt);  // two edits of a two-letter word is no match
  EXPECT_EQ(closestMatch("zzzzzz", {"kn", "friction"}), std::nullopt);
}

}  // namespace
