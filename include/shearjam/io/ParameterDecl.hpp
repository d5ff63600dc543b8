#pragma once
// Declarations of case-file parameters. The io layer knows no physics: every module declares its
// own sections and keys with these types, and the parser, the Case getters and the generated
// documentation all work from the declarations alone.
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace shearjam::io {

class Case;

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

struct SectionDecl {
  std::string name{}, help{};
  // Empty: always allowed. Otherwise a human text naming what enables the section, e.g.
  // "effects.friction = <mu>|inf"; quoted when the section is given while disabled.
  std::string enabledBy{};
  // Empty: always enabled. Evaluated on the resolved case; it should only read keys of sections
  // that are always enabled (their required keys are checked before any predicate runs).
  std::function<bool(const Case&)> enabled{};
};

}  // namespace shearjam::io
