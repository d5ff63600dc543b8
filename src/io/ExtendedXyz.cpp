#include "shearjam/io/ExtendedXyz.hpp"

#include <cmath>
#include <set>
#include <stdexcept>

#include "shearjam/io/NumberText.hpp"

namespace shearjam::io {

namespace {

// Ten digits are plenty to look at and keep trajectories small; checkpoints use ConfigurationFile.
std::string number(double value) { return formatReal(value, 10); }

void checkColumn(const XyzColumn& column, std::size_t particles, std::set<std::string>& names) {
  const auto fail = [&](const std::string& why) {
    throw std::invalid_argument("formatXyz: column \"" + column.name + "\": " + why);
  };
  if (column.name.empty() || column.name.find_first_of(" \t\r\n:=\"") != std::string::npos)
    fail("invalid name (no blanks, ':', '=' or '\"')");
  if (!names.insert(column.name).second) fail("name used twice (id and pos are taken)");
  if (column.components < 1) fail("needs at least one component");
  if (column.values.size() != particles * static_cast<std::size_t>(column.components))
    fail(std::to_string(column.values.size()) + " values for " + std::to_string(particles) + " particles x " +
         std::to_string(column.components) + " components");
  if (column.type == XyzColumn::Type::Integer)
    for (double v : column.values)
      if (!std::isfinite(v) || v != std::trunc(v)) fail("non-integral value " + number(v) + " in an integer column");
}

}  // namespace

std::string formatXyz(const XyzFrame& frame) {
  const std::size_t n = frame.position.size();
  std::set<std::string> names{"id", "pos"};
  for (const XyzColumn& column : frame.columns) checkColumn(column, n, names);
  for (const std::string& token : frame.extraHeader)
    if (token.find_first_of("\r\n") != std::string::npos)
      throw std::invalid_argument("formatXyz: extra header \"" + token + "\" contains a line break");

  std::string out = std::to_string(n) + "\n";
  out += "Lattice=\"" + number(frame.Lx) + " 0 0 0 " + number(frame.Ly) + " 0 0 0 1\"";
  out += " Properties=id:I:1:pos:R:3";
  for (const XyzColumn& column : frame.columns)
    out += ":" + column.name + (column.type == XyzColumn::Type::Integer ? ":I:" : ":R:") +
           std::to_string(column.components);
  out += " Time=" + number(frame.time) + " Strain=" + number(frame.strain);
  // The x offset of the periodic image above the box under Lees-Edwards boundaries.
  out += " LeesEdwardsShift=" + number(frame.strain * frame.Ly);
  out += " pbc=\"T T F\"";
  for (const std::string& token : frame.extraHeader) out += " " + token;
  out += "\n";

  for (std::size_t i = 0; i < n; ++i) {
    out += std::to_string(i) + " " + number(frame.position[i].x) + " " + number(frame.position[i].y) + " 0";
    for (const XyzColumn& column : frame.columns) {
      const auto components = static_cast<std::size_t>(column.components);
      for (std::size_t c = 0; c < components; ++c) {
        const double v = column.values[i * components + c];
        out += " ";
        out += column.type == XyzColumn::Type::Integer ? std::to_string(static_cast<long long>(v)) : number(v);
      }
    }
    out += "\n";
  }
  return out;
}

}  // namespace shearjam::io
