#pragma once
// Declarations of case-file parameters: plain data, so that every component can declare its own
// keys next to its code (the io layer parses and validates from these declarations alone).
#include <charconv>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace shearjam {

enum class ParamType {
  Real,
  Integer,
  Boolean,              // on|off|true|false|yes|no|1|0 (any letter case)
  String,
  RealOrInfinity,       // a real or "inf"
  OffOrRealOrInfinity,  // "off", a real, or "inf" (e.g. friction = off|<mu>|inf)
  Choice,               // one of `choices`
  Path,                 // a file path as written; empty means "none" (optional files)
};

struct ParameterDecl {
  // Every member has a default member initializer, so owners can use designated initializers
  // naming only what they need without -Wmissing-field-initializers warnings.
  std::string section{}, key{};
  ParamType type = ParamType::Real;
  std::string unit{};                       // shown in messages and docs, e.g. "F0/a"
  std::optional<std::string> defaultValue{};  // nullopt = required. For a repeated key, "" means
                                              // "no values" and any other text is a single value.
  std::optional<double> min{}, max{};       // bounds for the real/integer part of the value
  bool minExclusive = false, maxExclusive = false;
  std::vector<std::string> choices{};  // for ParamType::Choice
  bool repeated = false;               // may appear several times, order kept (stage = 1, stage = -1)
  std::string help{};
  // Names ("section.key") the key had before it was moved: still read, as this key, so that older
  // case files and the case stored in an older run folder (which --resume reads) keep working.
  std::vector<std::string> formerNames{};
};

// Shorthands for the common declarations.
inline ParameterDecl realParameter(std::string section, std::string key, std::string unit, std::string defaultValue,
                                   std::optional<double> min, std::optional<double> max, std::string help,
                                   bool minExclusive = false) {
  return {.section = std::move(section), .key = std::move(key), .type = ParamType::Real, .unit = std::move(unit),
          .defaultValue = std::move(defaultValue), .min = min, .max = max, .minExclusive = minExclusive,
          .help = std::move(help)};
}

inline ParameterDecl choiceParameter(std::string section, std::string key, std::string defaultValue,
                                     std::vector<std::string> choices, std::string help) {
  return {.section = std::move(section), .key = std::move(key), .type = ParamType::Choice,
          .defaultValue = std::move(defaultValue), .choices = std::move(choices), .help = std::move(help)};
}

inline ParameterDecl integerParameter(std::string section, std::string key, std::string defaultValue, double min,
                                      double max, std::string help) {
  ParameterDecl d = realParameter(std::move(section), std::move(key), "", std::move(defaultValue), min, max,
                                  std::move(help));
  d.type = ParamType::Integer;
  return d;
}

// The declared default text of section.key in a component's declarations. The settings structs take
// their default member values from here, so that the value a user gets from the case schema and the
// value of a default-constructed struct are one declaration and cannot disagree.
inline std::string declaredDefaultText(const std::vector<ParameterDecl>& decls, std::string_view section,
                                              std::string_view key) {
  for (const ParameterDecl& d : decls)
    if (d.section == section && d.key == key && d.defaultValue) return *d.defaultValue;
  throw std::logic_error("no declared default for [" + std::string(section) + "] " + std::string(key));
}

// The same default as a number (a real or an integer declaration; "inf" is not accepted here).
inline double declaredDefault(const std::vector<ParameterDecl>& decls, std::string_view section,
                              std::string_view key) {
  const std::string text = declaredDefaultText(decls, section, key);
  double value = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error != std::errc() || end != text.data() + text.size())
    throw std::logic_error("declared default of [" + std::string(section) + "] " + std::string(key) +
                           " is not a number: " + text);
  return value;
}

}  // namespace shearjam
