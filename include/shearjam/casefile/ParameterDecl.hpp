#pragma once
// Section declarations of case files (the parameter declarations themselves are plain data in
// core/ParameterDecl.hpp, so that every component declares its own keys).
#include <functional>

#include "shearjam/core/ParameterDecl.hpp"
#include <optional>
#include <string>
#include <vector>

namespace shearjam::io {

class Case;

using shearjam::ParamType;
using shearjam::ParameterDecl;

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
