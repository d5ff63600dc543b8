#pragma once
// Private to the case parser. Boost.Program_options reads INI text but knows neither line numbers
// nor ';' comments, and throws on the first malformed line. This pass runs first: it strips
// comments, normalises "[ name ]" to "[name]", records the line of every section header and
// key, and turns malformed lines into messages (replacing them by blank lines), so Boost then
// sees only well-formed lines and every problem can be reported at once with its line number.
#include <string>
#include <string_view>
#include <vector>

namespace shearjam::io::detail {

struct IniSectionHeader {
  std::string name;
  int line = 0;
};

struct IniKeyLine {
  std::string section, key;
  int line = 0;
};

struct IniSyntaxError {
  std::string message;  // "expected ..., got ..."
  int line = 0;
};

struct PreprocessedIni {
  std::string text;                       // what Boost parses; same line count as the input
  std::vector<IniSectionHeader> headers;  // in file order
  std::vector<IniKeyLine> keys;           // in file order: the n-th is Boost's n-th option
  std::vector<IniSyntaxError> errors;
};

PreprocessedIni preprocessIni(std::string_view text);

// Without surrounding blanks (spaces, tabs, CR, LF).
std::string_view trimBlanks(std::string_view text);

}  // namespace shearjam::io::detail
