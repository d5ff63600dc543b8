// Output helpers: atomic files, JSON, TSV time series and extended XYZ frames.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "shearjam/core/Errors.hpp"
#include "shearjam/io/AtomicFile.hpp"
#include "shearjam/io/ExtendedXyz.hpp"
#include "shearjam/io/ExtendedXyzReader.hpp"
#include "shearjam/io/Json.hpp"
#include "shearjam/io/NumberText.hpp"
#include "shearjam/io/TsvTable.hpp"

namespace {

using namespace shearjam::io;
namespace fs = std::filesystem;

#define EXPECT_CONTAINS(haystack, needle) \
  EXPECT_NE(std::string(haystack).find(needle), std::string::npos) << "text: " << (haystack)

std::string contentOf(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream content;
  content << in.rdbuf();
  return content.str();
}

class OutputTest : public ::testing::Test {
 protected:
  void SetUp() override {
    directory_ = fs::temp_directory_path() /
                 ("shearjam-io-" + std::to_string(::getpid()) + "-" +
                  ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(directory_);
    fs::create_directories(directory_);
  }
  void TearDown() override { fs::remove_all(directory_); }

  std::vector<std::string> entries() const {
    std::vector<std::string> names;
    for (const auto& entry : fs::directory_iterator(directory_)) names.push_back(entry.path().filename().string());
    return names;
  }

  fs::path directory_;
};

using AtomicFileTest = OutputTest;

TEST_F(AtomicFileTest, WritesContentAndLeavesNoTemporary) {
  const fs::path target = directory_ / "summary.json";
  writeFileAtomically(target, "hello\n");
  EXPECT_EQ(contentOf(target), "hello\n");
  EXPECT_EQ(entries(), std::vector<std::string>{"summary.json"});
}

TEST_F(AtomicFileTest, ReplacesAnExistingFile) {
  const fs::path target = directory_ / "a.txt";
  writeFileAtomically(target, "old");
  writeFileAtomically(target, "new content");
  EXPECT_EQ(contentOf(target), "new content");
  EXPECT_EQ(entries().size(), 1u);
}

TEST_F(AtomicFileTest, StreamIsInvisibleUntilCommit) {
  const fs::path target = directory_ / "big.txt";
  std::string expected;
  {
    AtomicOutputFile out(target);
    for (int i = 0; i < 100000; ++i) {  // larger than the internal buffer
      out << i << '\n';
      expected += std::to_string(i) + "\n";
    }
    EXPECT_FALSE(fs::exists(target));
    EXPECT_TRUE(fs::exists(out.temporaryPath()));
    EXPECT_EQ(out.temporaryPath().parent_path(), target.parent_path());
    out.commit();
    EXPECT_THROW(out.commit(), std::logic_error);
  }
  EXPECT_EQ(contentOf(target), expected);
  EXPECT_EQ(entries(), std::vector<std::string>{"big.txt"});
}

TEST_F(AtomicFileTest, DestructorWithoutCommitRemovesTheTemporary) {
  const fs::path target = directory_ / "abandoned.txt";
  {
    AtomicOutputFile out(target);
    out << "partial";
  }
  EXPECT_FALSE(fs::exists(target));
  EXPECT_TRUE(entries().empty());
}

TEST_F(AtomicFileTest, MissingDirectoryThrowsNamingThePath) {
  const fs::path target = directory_ / "no" / "such" / "dir" / "file.txt";
  try {
    writeFileAtomically(target, "x");
    FAIL() << "expected std::runtime_error";
  } catch (const std::runtime_error& e) {
    EXPECT_CONTAINS(e.what(), target.string());
  }
  EXPECT_FALSE(fs::exists(target));
}

TEST_F(AtomicFileTest, FailedWriteLeavesNoFileAndNoTemporary) {
  const fs::path target = directory_ / "failed.txt";
  {
    AtomicOutputFile out(target);
    out << "some data";
    out.setstate(std::ios::badbit);  // a simulated write failure
    try {
      out.commit();
      FAIL() << "expected std::runtime_error";
    } catch (const std::runtime_error& e) {
      EXPECT_CONTAINS(e.what(), target.string());
    }
  }
  EXPECT_FALSE(fs::exists(target));
  EXPECT_TRUE(entries().empty());
}

TEST_F(AtomicFileTest, FailedRenameLeavesNoTemporary) {
  // Renaming a file over a non-empty directory fails.
  const fs::path target = directory_ / "occupied";
  fs::create_directories(target / "inside");
  EXPECT_THROW(writeFileAtomically(target, "x"), std::runtime_error);
  EXPECT_EQ(entries(), std::vector<std::string>{"occupied"});
  EXPECT_TRUE(fs::is_directory(target));
}

TEST(IoNumberText, RoundTripsAndRejectsGarbage) {
  for (double v : {0.1, 1.0 / 3.0, -2.5e-300, 6.02214076e23, std::numeric_limits<double>::denorm_min()})
    EXPECT_EQ(parseReal(formatReal(v, 17)), v) << formatReal(v, 17);
  EXPECT_EQ(formatReal(0.5, 10), "0.5");
  EXPECT_EQ(formatReal(1e20, 17), "1e+20");
  EXPECT_EQ(parseReal("+1.5"), 1.5);
  EXPECT_EQ(parseReal("1."), 1.0);
  EXPECT_FALSE(parseReal(" 1").has_value());
  EXPECT_FALSE(parseReal("1x").has_value());
  EXPECT_FALSE(parseReal("").has_value());
  EXPECT_FALSE(parseReal("+-1").has_value());
  EXPECT_FALSE(parseReal("0x10").has_value());
  EXPECT_EQ(parseInteger("-42"), -42);
  EXPECT_FALSE(parseInteger("4.2").has_value());
}

// The JSON layer is nlohmann-json; these pin down what the outputs rely on: exact doubles,
// member order, null for non-finite numbers, and bad input worded as InputError with its source.
TEST(Json, DoublesRoundTripExactlyAndMembersKeepTheirOrder) {
  Json root = Json::object();
  root["z"] = 1.0 / 3.0;
  root["a"] = 0.1;
  root["big"] = 1e300;
  root["tiny"] = 4.9406564584124654e-324;
  root["count"] = 42;
  for (int indent : {-1, 1}) {
    const Json back = parseJson(dumpJson(root, indent));
    EXPECT_EQ(back, root);
    EXPECT_EQ(back.at("z").get<double>(), 1.0 / 3.0);  // bit-exact
    EXPECT_EQ(back.at("tiny").get<double>(), 4.9406564584124654e-324);
  }
  EXPECT_EQ(dumpJson(root), R"({"z":0.3333333333333333,"a":0.1,"big":1e+300,"tiny":5e-324,"count":42})");
}

TEST(Json, NonFiniteNumbersBecomeNullAndInvalidUtf8IsReplaced) {
  Json a = Json::array({std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()});
  EXPECT_EQ(dumpJson(a), "[null,null]");
  EXPECT_EQ(dumpJson(Json(std::string("a\xff") + "b")), "\"a\xEF\xBF\xBD" "b\"");
}

TEST(Json, SyntaxErrorsAreInputErrorsNamingTheSourceAndPosition) {
  try {
    parseJson("{\n  \"a\": [1, 2,, 3]\n}", "summary.json");
    FAIL() << "expected InputError";
  } catch (const shearjam::InputError& e) {
    EXPECT_CONTAINS(e.what(), "summary.json: not valid JSON");
    EXPECT_CONTAINS(e.what(), "line 2, column 14");
  }
  for (const char* bad : {"", "[1,]", "{\"a\" 1}", "01", "1.", "+1", "\"unterminated", "tru", "[1] 2", "\"\\x\"",
                          "{'a':1}", "nan", "1e999"})
    EXPECT_THROW(parseJson(bad), shearjam::InputError) << bad;
  // Deep nesting is read without recursion: no stack overflow on hostile input.
  EXPECT_NO_THROW(parseJson(std::string(100000, '[') + std::string(100000, ']')));
}

TEST(Json, MissingOrMistypedMembersAreInputErrorsWithTheirPath) {
  const Json v = parseJson(R"({"stages": [{"Z": "text"}]})");
  try {
    readJsonFields("checkpoint.json", [&] { return v.at("stages").at(0).at("Z").get<double>(); });
    FAIL() << "expected InputError";
  } catch (const shearjam::InputError& e) {
    EXPECT_CONTAINS(e.what(), "checkpoint.json: ");
    EXPECT_CONTAINS(e.what(), "/stages/0/Z");
    EXPECT_CONTAINS(e.what(), "number");
  }
  EXPECT_THROW(readJsonFields("x", [&] { return v.at("missing").get<int>(); }), shearjam::InputError);
  EXPECT_THROW(readJsonFields("x", [&] { return v.at("stages").at(3); }), shearjam::InputError);
}

TEST(Tsv, HeaderIsTabSeparatedNamesWithoutHash) {
  TsvTable table({"time", "strain", "shear_rate"});
  table.addRow({0, 0, 1.5});
  table.addRow({0.1, 1.0 / 3.0, -2e-12});
  EXPECT_EQ(table.headerLine(), "time\tstrain\tshear_rate\n");
  EXPECT_EQ(table.text(), "time\tstrain\tshear_rate\n0\t0\t1.5\n0.1\t0.3333333333\t-2e-12\n");
  EXPECT_EQ(table.rowCount(), 2u);
}

TEST(Tsv, RowCountAndNamesChecked) {
  TsvTable table({"a", "b"});
  EXPECT_THROW(table.addRow({1}), std::invalid_argument);
  EXPECT_THROW(table.addRow({1, 2, 3}), std::invalid_argument);
  EXPECT_THROW(TsvTable({"a", "a"}), std::invalid_argument);
  EXPECT_THROW(TsvTable({"has space"}), std::invalid_argument);
  EXPECT_THROW(TsvTable({"#x"}), std::invalid_argument);
  EXPECT_THROW(TsvTable({}), std::invalid_argument);
}

TEST_F(OutputTest, TsvReadBackWhatWasWritten) {
  TsvTable table({"t", "sigma"});
  table.addRow({1, 2.5});
  table.addRow({2, std::numeric_limits<double>::quiet_NaN()});
  const fs::path path = directory_ / "series.tsv";
  writeFileAtomically(path, table.text());
  const TsvData data = readTsv(path);
  EXPECT_EQ(data.names, (std::vector<std::string>{"t", "sigma"}));
  ASSERT_EQ(data.rows.size(), 2u);
  EXPECT_EQ(data.rows[0], (std::vector<double>{1, 2.5}));
  EXPECT_TRUE(std::isnan(data.rows[1][1]));
  EXPECT_EQ(data.column("t"), (std::vector<double>{1, 2}));
  EXPECT_THROW(data.column("nope"), shearjam::InputError);
}

TEST(Tsv, MalformedRowsRejectedWithLineNumbers) {
  try {
    parseTsv("a\tb\n1\t2\n3\n", "series.tsv");
    FAIL() << "expected InputError";
  } catch (const shearjam::InputError& e) {
    EXPECT_CONTAINS(e.what(), "series.tsv: line 3: expected 2 tab-separated numbers, got 1");
  }
  try {
    parseTsv("a\tb\n1\tx\n", "series.tsv");
    FAIL() << "expected InputError";
  } catch (const shearjam::InputError& e) {
    EXPECT_CONTAINS(e.what(), "series.tsv: line 2: column b: expected a number, got \"x\"");
  }
  EXPECT_THROW(parseTsv("", "empty.tsv"), shearjam::InputError);
  EXPECT_THROW(readTsv("/nonexistent/series.tsv"), shearjam::InputError);
}

XyzFrame twoParticleFrame() {
  XyzFrame frame;
  frame.Lx = 10;
  frame.Ly = 8;
  frame.strain = 0.25;
  frame.time = 3.5;
  frame.position = {{1, 2}, {3.5, 4}};
  frame.columns.push_back({"radius", XyzColumn::Type::Real, 1, {1.0, 1.4}});
  frame.columns.push_back({"velocity", XyzColumn::Type::Real, 2, {0.1, 0.2, -0.3, 0.4}});
  frame.columns.push_back({"contacts", XyzColumn::Type::Integer, 1, {3, 0}});
  frame.extraHeader = {"Stress=1.5"};
  return frame;
}

std::vector<std::string> linesOf(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

TEST(Xyz, HeaderHasLatticePropertiesAndShear) {
  const auto lines = linesOf(formatXyz(twoParticleFrame()));
  ASSERT_EQ(lines.size(), 4u);
  EXPECT_EQ(lines[0], "2");
  EXPECT_CONTAINS(lines[1], "Lattice=\"10 0 0 0 8 0 0 0 1\"");
  EXPECT_CONTAINS(lines[1], "Properties=id:I:1:pos:R:3:radius:R:1:velocity:R:2:contacts:I:1 ");
  EXPECT_CONTAINS(lines[1], "Time=3.5");
  EXPECT_CONTAINS(lines[1], "Strain=0.25");
  EXPECT_CONTAINS(lines[1], "LeesEdwardsShift=2");
  EXPECT_CONTAINS(lines[1], "pbc=\"T T F\"");
  EXPECT_CONTAINS(lines[1], " Stress=1.5");
  EXPECT_EQ(lines[2], "0 1 2 0 1 0.1 0.2 3");
  EXPECT_EQ(lines[3], "1 3.5 4 0 1.4 -0.3 0.4 0");
}

TEST(Xyz, ColumnCountsMatchProperties) {
  // Every particle line has as many fields as the Properties declare: 1 + 3 + sum of components.
  const auto lines = linesOf(formatXyz(twoParticleFrame()));
  for (std::size_t i = 2; i < lines.size(); ++i) {
    std::istringstream fields(lines[i]);
    std::size_t count = 0;
    for (std::string field; fields >> field;) ++count;
    EXPECT_EQ(count, 1u + 3u + 1u + 2u + 1u) << lines[i];
  }
}

TEST(Xyz, InconsistentFramesRejected) {
  XyzFrame frame = twoParticleFrame();
  frame.columns[1].values.pop_back();
  EXPECT_THROW(formatXyz(frame), std::invalid_argument);
  frame = twoParticleFrame();
  frame.columns[0].name = "pos";
  EXPECT_THROW(formatXyz(frame), std::invalid_argument);
  frame = twoParticleFrame();
  frame.columns[2].values[0] = 1.5;
  EXPECT_THROW(formatXyz(frame), std::invalid_argument);
  frame = twoParticleFrame();
  frame.columns[0].name = "bad name";
  EXPECT_THROW(formatXyz(frame), std::invalid_argument);
}

TEST(Xyz, EmptyFrame) {
  XyzFrame frame;
  frame.Lx = frame.Ly = 1;
  const auto lines = linesOf(formatXyz(frame));
  ASSERT_EQ(lines.size(), 2u);
  EXPECT_EQ(lines[0], "0");
}

}  // namespace

namespace {

using XyzReadTest = OutputTest;

TEST_F(XyzReadTest, ColumnsReadBackAsWritten) {
  const fs::path file = directory_ / "frame.xyz";
  std::ofstream(file) << formatXyz(twoParticleFrame());
  EXPECT_EQ(readXyzColumn(file, "radius"), (std::vector<double>{1.0, 1.4}));
  EXPECT_EQ(readXyzColumn(file, "velocity"), (std::vector<double>{0.1, 0.2, -0.3, 0.4}));
  EXPECT_EQ(readXyzColumn(file, "contacts"), (std::vector<double>{3, 0}));
  EXPECT_EQ(readXyzColumn(file, "pos"), (std::vector<double>{1, 2, 0, 3.5, 4, 0}));
  try {
    readXyzColumn(file, "pressure");
    ADD_FAILURE() << "a missing column was read";
  } catch (const shearjam::InputError& e) {
    EXPECT_CONTAINS(e.what(), file.string());
    EXPECT_CONTAINS(e.what(), "\"pressure\"");
  }
  std::ofstream(file) << "2\nProperties=id:I:1:pos:R:3\n0 1 2 0\n1 1 2\n";  // the second row is short
  try {
    readXyzColumn(file, "pos");
    ADD_FAILURE() << "a short row was read";
  } catch (const shearjam::InputError& e) {
    EXPECT_CONTAINS(e.what(), "line 4");
  }
}

}  // namespace
