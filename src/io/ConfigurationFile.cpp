#include "shearjam/io/ConfigurationFile.hpp"

#include <cmath>
#include <stdexcept>

#include "shearjam/core/Errors.hpp"
#include "shearjam/io/AtomicFile.hpp"
#include "shearjam/io/NumberText.hpp"
#include "shearjam/io/TextFile.hpp"

namespace shearjam::io {

namespace {

constexpr std::string_view kHeader = "# shearjam configuration v1";
constexpr std::string_view kColumns = "# id radius x y angle";

std::string exact(double value) { return formatReal(value, 17); }

std::vector<std::string_view> splitBlanks(std::string_view line) {
  std::vector<std::string_view> fields;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t')) ++i;
    const std::size_t start = i;
    while (i < line.size() && line[i] != ' ' && line[i] != '\t') ++i;
    if (i > start) fields.push_back(line.substr(start, i - start));
  }
  return fields;
}

// Reads the lines in order, each failure naming the file, the line and what was expected.
class ConfigurationReader {
 public:
  ConfigurationReader(std::string_view text, std::string_view sourceName)
      : lines_(splitLines(text)), sourceName_(sourceName) {
    // A trailing blank line is harmless; blank lines elsewhere are not allowed.
    while (!lines_.empty() && lines_.back().find_first_not_of(" \t") == std::string_view::npos) lines_.pop_back();
  }

  ConfigurationData read() {
    ConfigurationData data;
    if (trimmed(nextLine("the header \"" + std::string(kHeader) + "\"")) != kHeader)
      fail("expected the header \"" + std::string(kHeader) + "\", got " + quotedExcerpt(current()));
    const auto box = keywordLine("box", 2, "box <Lx> <Ly>");
    data.Lx = positive(box[0], "Lx");
    data.Ly = positive(box[1], "Ly");
    data.strain = finite(keywordLine("strain", 1, "strain <gamma>")[0], "the strain");
    const auto count = keywordLine("particles", 1, "particles <N>")[0];
    const auto n = parseInteger(count);
    if (!n || *n < 0) fail("expected a particle count N >= 0, got " + quotedExcerpt(count));
    if (trimmed(nextLine("the column line \"" + std::string(kColumns) + "\"")) != kColumns)
      fail("expected the column line \"" + std::string(kColumns) + "\", got " + quotedExcerpt(current()));

    const auto particles = static_cast<std::size_t>(*n);
    for (std::size_t i = 0; i < particles; ++i) {
      if (index_ >= lines_.size()) {
        ++index_;
        fail("expected " + std::to_string(particles) + " particle lines (from \"particles " +
             std::to_string(particles) + "\"), got " + std::to_string(i));
      }
      const auto fields = splitBlanks(nextLine("a particle line"));
      if (fields.size() != 5)
        fail("expected 5 fields \"id radius x y angle\", got " + std::to_string(fields.size()));
      const auto id = parseInteger(fields[0]);
      if (!id || *id != static_cast<long long>(i))
        fail("expected particle id " + std::to_string(i) + ", got " + quotedExcerpt(fields[0]));
      data.radius.push_back(positive(fields[1], "a radius"));
      data.position.push_back({finite(fields[2], "x"), finite(fields[3], "y")});
      data.angle.push_back(finite(fields[4], "an angle"));
    }
    if (index_ < lines_.size()) {
      ++index_;
      fail("expected the end of the file after " + std::to_string(particles) + " particles, got " +
           quotedExcerpt(current()));
    }
    return data;
  }

 private:
  [[noreturn]] void fail(const std::string& message) const {
    throw InputError(std::string(sourceName_) + ": line " + std::to_string(index_) + ": " + message);
  }

  static std::string_view trimmed(std::string_view line) {
    const std::size_t first = line.find_first_not_of(" \t");
    if (first == std::string_view::npos) return {};
    return line.substr(first, line.find_last_not_of(" \t") - first + 1);
  }

  std::string_view current() const { return lines_[index_ - 1]; }

  std::string_view nextLine(const std::string& expected) {
    if (index_ >= lines_.size()) {
      ++index_;
      fail("expected " + expected + ", got the end of the file");
    }
    return lines_[index_++];
  }

  std::vector<std::string_view> keywordLine(std::string_view keyword, std::size_t values, const std::string& form) {
    const auto fields = splitBlanks(nextLine("\"" + form + "\""));
    if (fields.size() != values + 1 || fields[0] != keyword)
      fail("expected \"" + form + "\", got " + quotedExcerpt(current()));
    return {fields.begin() + 1, fields.end()};
  }

  double finite(std::string_view text, const std::string& what) const {
    const auto value = parseReal(text);
    if (!value || !std::isfinite(*value))
      fail("expected " + what + " as a finite real number, got " + quotedExcerpt(text));
    return *value;
  }

  double positive(std::string_view text, const std::string& what) const {
    const double value = finite(text, what);
    if (!(value > 0)) fail("expected " + what + " > 0, got " + quotedExcerpt(text));
    return value;
  }

  std::vector<std::string_view> lines_;
  std::string_view sourceName_;
  std::size_t index_ = 0;  // lines consumed, so the 1-based number of the current line
};

}  // namespace

std::string formatConfiguration(const ConfigurationData& data) {
  const std::size_t n = data.radius.size();
  if (data.position.size() != n || (!data.angle.empty() && data.angle.size() != n))
    throw std::invalid_argument("formatConfiguration: " + std::to_string(n) + " radii, " +
                                std::to_string(data.position.size()) + " positions, " +
                                std::to_string(data.angle.size()) + " angles");
  std::string out;
  out += std::string(kHeader) + "\n";
  out += "box " + exact(data.Lx) + " " + exact(data.Ly) + "\n";
  out += "strain " + exact(data.strain) + "\n";
  out += "particles " + std::to_string(n) + "\n";
  out += std::string(kColumns) + "\n";
  for (std::size_t i = 0; i < n; ++i) {
    out += std::to_string(i) + " " + exact(data.radius[i]) + " " + exact(data.position[i].x) + " " +
           exact(data.position[i].y) + " " + exact(data.angle.empty() ? 0.0 : data.angle[i]) + "\n";
  }
  return out;
}

void writeConfiguration(const std::filesystem::path& path, const ConfigurationData& data) {
  writeFileAtomically(path, formatConfiguration(data));
}

ConfigurationData readConfiguration(const std::filesystem::path& path) {
  return parseConfiguration(readTextFileWithLineLimit(path, "configuration file"), path.string());
}

ConfigurationData parseConfiguration(std::string_view text, std::string_view sourceName) {
  return ConfigurationReader(text, sourceName).read();
}

}  // namespace shearjam::io
