#pragma once
// Declarations of case-file parameters: plain data, so that every component can declare its own
// keys next to its code (the io layer parses and validates from these declarations alone).
#include <optional>
#include <string>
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
};

// Shorthands for the common declarations.
inline ParameterDecl realParameter(std::string section, std::string key, std::string unit, std::string defaultValue,
                                   std::optional<double> min, std::optional<double> max, std::string help,
                                   bool minExclusive = false) {
  ParameterDecl d;
  d.section = std::move(section);
  d.key = std::move(key);
  d.type = ParamType::Real;
  d.unit = std::move(unit);
  d.defaultValue = std::move(defaultValue);
  d.min = min;
  d.max = max;
  d.minExclusive = minExclusive;
  d.help = std::move(help);
  return d;
}

inline ParameterDecl integerParameter(std::string section, std::string key, std::string defaultValue, double min,
                                      double max, std::string help) {
  ParameterDecl d = realParameter(std::move(section), std::move(key), "", std::move(defaultValue), min, max,
                                  std::move(help));
  d.type = ParamType::Integer;
  return d;
}

}  // namespace shearjam
