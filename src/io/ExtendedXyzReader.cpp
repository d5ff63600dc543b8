#include "shearjam/io/ExtendedXyzReader.hpp"

#include <sstream>
#include <string>

#include "shearjam/core/Errors.hpp"
#include "shearjam/io/NumberText.hpp"
#include "shearjam/io/TextFile.hpp"

namespace shearjam::io {

std::vector<double> readXyzColumn(const std::filesystem::path& path, std::string_view name) {
  const std::string text = readTextFile(path, "snapshot");
  std::istringstream in(text);
  std::string countLine, header;
  std::getline(in, countLine);
  std::getline(in, header);
  const auto fail = [&](const std::string& why) { throw InputError(path.string() + ": " + why); };
  const auto count = parseReal(countLine);
  if (!count || *count < 0) fail("line 1: expected the particle count");
  // Properties=name:type:components:name:type:components...
  const std::size_t at = header.find("Properties=");
  if (at == std::string::npos) fail("line 2: no Properties=");
  std::string spec = header.substr(at + 11, header.find(' ', at) - at - 11);
  std::vector<std::string> parts;
  for (std::size_t start = 0;;) {
    const std::size_t colon = spec.find(':', start);
    parts.push_back(spec.substr(start, colon - start));
    if (colon == std::string::npos) break;
    start = colon + 1;
  }
  if (parts.size() % 3 != 0) fail("line 2: Properties= is not name:type:count triples");
  std::size_t offset = 0, components = 0, width = 0;
  bool found = false;
  for (std::size_t k = 0; k < parts.size(); k += 3) {
    const auto n = parseReal(parts[k + 2]);
    if (!n || *n < 1) fail("line 2: bad component count for \"" + parts[k] + "\"");
    if (parts[k] == name) {
      found = true;
      offset = width;
      components = static_cast<std::size_t>(*n);
    }
    width += static_cast<std::size_t>(*n);
  }
  if (!found) fail("no column \"" + std::string(name) + "\" in Properties=");
  std::vector<double> values;
  const auto particles = static_cast<std::size_t>(*count);
  values.reserve(particles * components);
  for (std::size_t i = 0; i < particles; ++i) {
    std::string line;
    if (!std::getline(in, line)) fail("the frame ends after " + std::to_string(i) + " of " + std::to_string(particles) + " particles");
    std::istringstream fields(line);
    std::vector<std::string> tokens;
    for (std::string t; fields >> t;) tokens.push_back(t);
    if (tokens.size() != width)
      fail("line " + std::to_string(i + 3) + ": " + std::to_string(tokens.size()) + " fields, expected " + std::to_string(width));
    for (std::size_t c = 0; c < components; ++c) {
      const auto v = parseReal(tokens[offset + c]);
      if (!v) fail("line " + std::to_string(i + 3) + ": \"" + tokens[offset + c] + "\" is not a number");
      values.push_back(*v);
    }
  }
  return values;
}

}  // namespace shearjam::io
