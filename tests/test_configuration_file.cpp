// Configuration files: exact round trip and strict rejection of malformed input.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

#include "shearjam/core/Errors.hpp"
#include "shearjam/io/ConfigurationFile.hpp"

namespace {

using namespace shearjam::io;
namespace fs = std::filesystem;

ConfigurationData sample() {
  ConfigurationData data;
  data.Lx = 20.123456789012345;
  data.Ly = 1.0 / 3.0 * 60;
  data.strain = 1.2345678901234567e-3;
  data.radius = {1.0, 1.4, 0.1 + 0.2};
  data.position = {{0.1, 0.2}, {19.999999999999996, 1e-17}, {-3.3333333333333335, 7.0 / 3.0}};
  data.angle = {0.0, -3.141592653589793, 1e300};
  return data;
}

void expectSame(const ConfigurationData& a, const ConfigurationData& b) {
  EXPECT_EQ(a.Lx, b.Lx);
  EXPECT_EQ(a.Ly, b.Ly);
  EXPECT_EQ(a.strain, b.strain);
  EXPECT_EQ(a.radius, b.radius);
  EXPECT_EQ(a.angle, b.angle);
  ASSERT_EQ(a.position.size(), b.position.size());
  for (std::size_t i = 0; i < a.position.size(); ++i) {
    EXPECT_EQ(a.position[i].x, b.position[i].x) << i;
    EXPECT_EQ(a.position[i].y, b.position[i].y) << i;
  }
}

// The message of the InputError thrown for `text` (a test failure otherwise).
std::string errorFor(const std::string& text) {
  try {
    parseConfiguration(text, "start.conf");
  } catch (const shearjam::InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "expected InputError for:\n" << text;
  return {};
}

#define EXPECT_CONTAINS(haystack, needle) \
  EXPECT_NE(std::string(haystack).find(needle), std::string::npos) << "message: " << (haystack)

const std::string kHead = "# shearjam configuration v1\nbox 10 10\nstrain 0\nparticles 2\n# id radius x y angle\n";

TEST(Configuration, FormatIsAsDocumented) {
  ConfigurationData data;
  data.Lx = 10;
  data.Ly = 5;
  data.strain = 0.5;
  data.radius = {1, 1.4};
  data.position = {{1, 2}, {3, 4}};
  data.angle = {0, 0.25};
  EXPECT_EQ(formatConfiguration(data), "# shearjam configuration v1\nbox 10 5\nstrain 0.5\nparticles 2\n"
                                       "# id radius x y angle\n0 1 1 2 0\n1 1.3999999999999999 3 4 0.25\n");
}

TEST(Configuration, FileRoundTripIsExact) {
  const fs::path path = fs::temp_directory_path() / ("shearjam-conf-" + std::to_string(::getpid()) + ".conf");
  writeConfiguration(path, sample());
  const ConfigurationData back = readConfiguration(path);
  fs::remove(path);
  expectSame(back, sample());
}

TEST(Configuration, EmptyAnglesAreWrittenAsZeros) {
  ConfigurationData data = sample();
  data.angle.clear();
  const ConfigurationData back = parseConfiguration(formatConfiguration(data), "x");
  EXPECT_EQ(back.angle, (std::vector<double>{0, 0, 0}));
}

TEST(Configuration, InconsistentDataRejectedOnWrite) {
  ConfigurationData data = sample();
  data.radius.pop_back();
  EXPECT_THROW(formatConfiguration(data), std::invalid_argument);
}

TEST(Configuration, AcceptsTrailingNewlinesAndCrLf) {
  std::string text = kHead + "0 1 1 1 0\n1 1 2 2 0\n\n";
  EXPECT_EQ(parseConfiguration(text, "x").radius.size(), 2u);
  std::string crlf;
  for (char c : text) crlf += c == '\n' ? std::string("\r\n") : std::string(1, c);
  EXPECT_EQ(parseConfiguration(crlf, "x").position[1].x, 2.0);
}

TEST(Configuration, MissingHeaderRejected) {
  const std::string message = errorFor("box 10 10\nstrain 0\nparticles 0\n# id radius x y angle\n");
  EXPECT_CONTAINS(message, "start.conf: line 1: expected the header \"# shearjam configuration v1\"");
  EXPECT_CONTAINS(errorFor(""), "start.conf: line 1: expected the header");
  EXPECT_CONTAINS(errorFor("# shearjam configuration v2\n"), "line 1: expected the header");
}

TEST(Configuration, MalformedHeaderLinesRejected) {
  EXPECT_CONTAINS(errorFor("# shearjam configuration v1\nbox 10\n"), "start.conf: line 2: expected \"box <Lx> <Ly>\", got \"box 10\"");
  EXPECT_CONTAINS(errorFor("# shearjam configuration v1\nbox 10 -1\n"), "line 2: expected Ly > 0, got \"-1\"");
  EXPECT_CONTAINS(errorFor("# shearjam configuration v1\nbox 10 10\nstrain x\n"),
                  "line 3: expected the strain as a finite real number, got \"x\"");
  EXPECT_CONTAINS(errorFor("# shearjam configuration v1\nbox 10 10\nstrain 0\nparticles -2\n"),
                  "line 4: expected a particle count N >= 0, got \"-2\"");
  EXPECT_CONTAINS(errorFor("# shearjam configuration v1\nbox 10 10\nstrain 0\nparticles 2\n0 1 1 1 0\n"),
                  "line 5: expected the column line \"# id radius x y angle\"");
  EXPECT_CONTAINS(errorFor("# shearjam configuration v1\nbox 10 10\nstrain 0\n"),
                  "line 4: expected \"particles <N>\", got the end of the file");
}

TEST(Configuration, MalformedParticleLinesRejectedWithLineNumbers) {
  EXPECT_CONTAINS(errorFor(kHead + "0 1 1 1\n1 1 2 2 0\n"),
                  "start.conf: line 6: expected 5 fields \"id radius x y angle\", got 4");
  EXPECT_CONTAINS(errorFor(kHead + "0 1 1 1 0\n1 1 2 2 0 9\n"), "line 7: expected 5 fields");
  EXPECT_CONTAINS(errorFor(kHead + "0 1 1 1 0\n1 1 two 2 0\n"), "line 7: expected x as a finite real number, got \"two\"");
  EXPECT_CONTAINS(errorFor(kHead + "0 1 1 1 0\n1 1 2 nan 0\n"), "line 7: expected y as a finite real number, got \"nan\"");
  EXPECT_CONTAINS(errorFor(kHead + "0 0 1 1 0\n1 1 2 2 0\n"), "line 6: expected a radius > 0, got \"0\"");
  EXPECT_CONTAINS(errorFor(kHead + "0 -1 1 1 0\n1 1 2 2 0\n"), "line 6: expected a radius > 0, got \"-1\"");
  EXPECT_CONTAINS(errorFor(kHead + "1 1 1 1 0\n0 1 2 2 0\n"), "line 6: expected particle id 0, got \"1\"");
}

TEST(Configuration, ParticleCountMismatchRejected) {
  EXPECT_CONTAINS(errorFor(kHead + "0 1 1 1 0\n"),
                  "start.conf: line 7: expected 2 particle lines (from \"particles 2\"), got 1");
  EXPECT_CONTAINS(errorFor(kHead + "0 1 1 1 0\n1 1 2 2 0\n2 1 3 3 0\n"),
                  "line 8: expected the end of the file after 2 particles");
  EXPECT_CONTAINS(errorFor(kHead + "0 1 1 1 0\n\n1 1 2 2 0\n"), "line 7: expected 5 fields");
}

TEST(Configuration, MissingFileIsInputError) {
  try {
    readConfiguration("/nonexistent/start.conf");
    FAIL() << "expected InputError";
  } catch (const shearjam::InputError& e) {
    EXPECT_CONTAINS(e.what(), "/nonexistent/start.conf: cannot read the configuration file");
  }
}

}  // namespace
