#include "IniPreprocessor.hpp"

namespace shearjam::io::detail {

namespace {

bool isBlank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; }

// '#' starts a comment anywhere (as in Boost); ';' at the start of a line or after a blank, so
// that a value such as "a;b" survives.
std::string_view withoutComment(std::string_view line) {
  for (std::size_t i = 0; i < line.size(); ++i) {
    if (line[i] == '#') return line.substr(0, i);
    if (line[i] == ';' && (i == 0 || isBlank(line[i - 1]))) return line.substr(0, i);
  }
  return line;
}

bool isValidHeaderName(std::string_view name) {
  // Boost would misread an empty name or one ending in '.'; brackets inside are typos.
  return !name.empty() && name.front() != '.' && name.back() != '.' &&
         name.find_first_of("[]") == std::string_view::npos;
}

// Built by appending: GCC 12 gives a false -Wrestrict for "\"" + std::string(...) (PR 105329).
std::string inQuotes(std::string_view text) {
  std::string out(1, '"');
  out.append(text);
  out += '"';
  return out;
}

}  // namespace

std::string_view trimBlanks(std::string_view text) {
  while (!text.empty() && isBlank(text.front())) text.remove_prefix(1);
  while (!text.empty() && isBlank(text.back())) text.remove_suffix(1);
  return text;
}

PreprocessedIni preprocessIni(std::string_view text) {
  PreprocessedIni result;
  std::string section;
  bool inSection = false;
  int lineNumber = 0;
  // Some editors start UTF-8 files with a byte-order mark, which would spoil the first header.
  if (text.substr(0, 3) == "\xEF\xBB\xBF") text.remove_prefix(3);
  while (!text.empty()) {
    const std::size_t end = text.find('\n');
    const std::string_view rawLine = text.substr(0, end);
    text = end == std::string_view::npos ? std::string_view() : text.substr(end + 1);
    ++lineNumber;
    const auto error = [&](std::string message) { result.errors.push_back({std::move(message), lineNumber}); };

    const std::string_view line = trimBlanks(withoutComment(rawLine));
    std::string normalised;
    if (line.empty()) {
      // blank or comment only
    } else if (line.front() == '[') {
      const std::string_view name = line.back() == ']' ? trimBlanks(line.substr(1, line.size() - 2)) : "";
      if (line.back() != ']' || !isValidHeaderName(name)) {
        error("expected a section header \"[name]\", got " + inQuotes(line));
      } else {
        section = name;
        inSection = true;
        result.headers.push_back({section, lineNumber});
        normalised = "[" + section + "]";
      }
    } else if (const std::size_t equals = line.find('='); equals != std::string_view::npos) {
      const std::string_view key = trimBlanks(line.substr(0, equals));
      const std::string_view value = trimBlanks(line.substr(equals + 1));
      if (key.empty()) {
        error("expected \"key = value\", got " + inQuotes(line) + " (no key before '=')");
      } else if (!inSection) {
        error("expected a section header before " + inQuotes(line) +
                                " (keys belong to a [section])");
      } else {
        result.keys.push_back({section, std::string(key), lineNumber});
        normalised = std::string(key) + "=" + std::string(value);
      }
    } else {
      error("expected \"key = value\" or \"[section]\", got " + inQuotes(line));
    }
    result.text += normalised;
    result.text += '\n';
  }
  return result;
}

}  // namespace shearjam::io::detail
