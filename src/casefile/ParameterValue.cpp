#include "shearjam/casefile/ParameterValue.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>

#include "shearjam/io/NumberText.hpp"

namespace shearjam::io {

namespace {

std::string lowercase(std::string_view text) {
  std::string out(text);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

std::string withUnit(std::string text, const ParameterDecl& decl) {
  if (!decl.unit.empty()) text += " (" + decl.unit + ")";
  return text;
}

// The shortest exact text, with exponents as people write them: 1e6 rather than 1e+06.
std::string formatBound(double value) {
  std::string text = formatReal(value);
  const std::size_t e = text.find('e');
  if (e == std::string::npos) return text;
  std::string exponent = text.substr(e + 1);
  const bool negative = !exponent.empty() && exponent[0] == '-';
  if (!exponent.empty() && (exponent[0] == '+' || exponent[0] == '-')) exponent.erase(0, 1);
  while (exponent.size() > 1 && exponent[0] == '0') exponent.erase(0, 1);
  return text.substr(0, e + 1) + (negative ? "-" : "") + exponent;
}

std::string spaced(const std::string& text) { return text.empty() ? text : " " + text; }

bool isFiniteRealWithinBounds(const ParameterDecl& decl, std::string_view text) {
  const auto value = parseReal(text);
  return value && std::isfinite(*value) && isWithinBounds(decl, *value);
}

}  // namespace

std::string typeName(ParamType type) {
  switch (type) {
    case ParamType::Real: return "real";
    case ParamType::Integer: return "integer";
    case ParamType::Boolean: return "boolean";
    case ParamType::String: return "string";
    case ParamType::RealOrInfinity: return "real or inf";
    case ParamType::OffOrRealOrInfinity: return "off, real or inf";
    case ParamType::Choice: return "choice";
    case ParamType::Path: return "path";
  }
  return "unknown";
}

std::string describeRange(const ParameterDecl& decl) {
  if (decl.min && decl.max)
    return std::string("in ") + (decl.minExclusive ? "(" : "[") + formatBound(*decl.min) + ", " +
           formatBound(*decl.max) + (decl.maxExclusive ? ")" : "]");
  if (decl.min) return (decl.minExclusive ? "> " : ">= ") + formatBound(*decl.min);
  if (decl.max) return (decl.maxExclusive ? "< " : "<= ") + formatBound(*decl.max);
  return "";
}

std::string describeExpectation(const ParameterDecl& decl) {
  const std::string range = spaced(describeRange(decl));
  switch (decl.type) {
    case ParamType::Real: return withUnit("a real number" + range, decl);
    case ParamType::Integer: return withUnit("an integer" + range, decl);
    case ParamType::Boolean: return "on or off (or true/false, yes/no, 1/0)";
    case ParamType::String: return "a string";
    case ParamType::Path: return "a file path (empty for none)";
    case ParamType::RealOrInfinity: return withUnit("a real number" + range + " or inf", decl);
    case ParamType::OffOrRealOrInfinity: return withUnit("off, a real number" + range + ", or inf", decl);
    case ParamType::Choice: {
      std::string text = "one of";
      for (std::size_t i = 0; i < decl.choices.size(); ++i)
        text += (i == 0 ? " \"" : ", \"") + decl.choices[i] + "\"";
      return text;
    }
  }
  return "a value";
}

std::string describeAllowed(const ParameterDecl& decl) {
  const std::string range = describeRange(decl);
  switch (decl.type) {
    case ParamType::Real:
    case ParamType::Integer: return range.empty() ? "any" : range;
    case ParamType::Boolean: return "on, off";
    case ParamType::String: return "any";
    case ParamType::Path: return "a path, or empty for none";
    case ParamType::RealOrInfinity: return (range.empty() ? "any real" : range) + " or inf";
    case ParamType::OffOrRealOrInfinity: return "off, " + (range.empty() ? "any real" : range) + " or inf";
    case ParamType::Choice: {
      std::string text;
      for (std::size_t i = 0; i < decl.choices.size(); ++i) text += (i == 0 ? "" : ", ") + decl.choices[i];
      return text;
    }
  }
  return "";
}

bool isWithinBounds(const ParameterDecl& decl, double value) {
  if (decl.min && (decl.minExclusive ? !(value > *decl.min) : !(value >= *decl.min))) return false;
  if (decl.max && (decl.maxExclusive ? !(value < *decl.max) : !(value <= *decl.max))) return false;
  return true;
}

bool isValidValue(const ParameterDecl& decl, std::string_view text) {
  switch (decl.type) {
    case ParamType::Real: return isFiniteRealWithinBounds(decl, text);
    case ParamType::Integer: {
      const auto value = parseInteger(text);
      return value && isWithinBounds(decl, static_cast<double>(*value));
    }
    case ParamType::Boolean: return parseBoolean(text).has_value();
    case ParamType::String: return true;
    // Empty is allowed so that an optional file ("start from this configuration, if any") can
    // default to none; whoever opens the file checks that it exists.
    case ParamType::Path: return true;
    // "inf" is allowed whatever the upper bound: it is the declared meaning of the type.
    case ParamType::RealOrInfinity: return isInfinityWord(text) || isFiniteRealWithinBounds(decl, text);
    case ParamType::OffOrRealOrInfinity:
      return isOffWord(text) || isInfinityWord(text) || isFiniteRealWithinBounds(decl, text);
    case ParamType::Choice:
      return std::find(decl.choices.begin(), decl.choices.end(), text) != decl.choices.end();
  }
  return false;
}

std::optional<bool> parseBoolean(std::string_view text) {
  const std::string word = lowercase(text);
  if (word == "on" || word == "true" || word == "yes" || word == "1") return true;
  if (word == "off" || word == "false" || word == "no" || word == "0") return false;
  return std::nullopt;
}

bool isInfinityWord(std::string_view text) {
  const std::string word = lowercase(text);
  return word == "inf" || word == "+inf" || word == "infinity" || word == "+infinity";
}

bool isOffWord(std::string_view text) { return lowercase(text) == "off"; }

bool isRepresentableInIni(std::string_view text) {
  const auto isBlank = [](char c) { return c == ' ' || c == '\t'; };
  if (!text.empty() && (isBlank(text.front()) || isBlank(text.back()))) return false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '#' || c == '\n' || c == '\r') return false;
    if (c == ';' && (i == 0 || isBlank(text[i - 1]))) return false;
  }
  return true;
}

}  // namespace shearjam::io
