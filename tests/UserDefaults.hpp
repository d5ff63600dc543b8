#pragma once
// The settings a user gets from a case file that names only `overrides` (key=value, as with --set):
// the case schema's defaults, through the same parsing and RunSetup as a run. Tests build their
// scenes' effects from here, so that they run what users run; a test that needs another value sets
// it after this and says why.
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "shearjam/casefile/CaseParser.hpp"
#include "shearjam/run/CaseSchema.hpp"
#include "shearjam/run/RunSetup.hpp"

namespace shearjam::testing {

inline app::RunSetup userDefaults(const std::vector<std::string>& overrides = {}) {
  return app::setupFromCase(io::parseCaseText("", "schema defaults", app::caseSchema(), overrides));
}

// The [effects] friction value for mu (inf: never slides).
inline std::string frictionOverride(Real mu) {
  return "effects.friction=" + (std::isinf(mu) ? std::string("inf") : std::to_string(mu));
}

// `geometry` (cell, radii, skin) with the effects of userDefaults(overrides).
inline Scene withUserEffects(Scene geometry, const std::vector<std::string>& overrides = {}) {
  const Scene user = userDefaults(overrides).scene;
  geometry.lubrication = user.lubrication;
  geometry.contact = user.contact;
  geometry.friction = user.friction;
  geometry.optional = user.optional;
  return geometry;
}

}  // namespace shearjam::testing
