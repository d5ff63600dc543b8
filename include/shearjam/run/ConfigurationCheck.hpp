#pragma once
// Checks of an initial configuration before any work starts (README "Bad configurations").
// Coincident centres and overlaps beyond a bound are refused; large overlaps that a user may mean
// (a dense packing whose contacts are to push it apart) are accepted with a warning:
//
//   refused:  centres closer than kCoincidentDistance * (a_i + a_j) / 2 (the contact normal is
//             undefined there), or an overlap -h above kRefusedOverlap * min(a_i, a_j);
//   warning:  an overlap above kWarnedOverlap * min(a_i, a_j).
//
// Distances use the Lees-Edwards minimum image at the configuration's strain. The pair search is
// all pairs: it runs once per run, and N^2/2 separations cost 0.015 s at N = 1000 and 1 s at
// N = 10^4 (measured).
#include <functional>
#include <string>
#include <vector>

#include "shearjam/core/Types.hpp"
#include "shearjam/core/Vec2.hpp"

namespace shearjam::app {

constexpr Real kCoincidentDistance = 1e-6;
constexpr Real kRefusedOverlap = 0.5;
constexpr Real kWarnedOverlap = 0.05;

struct ConfigurationFacts {
  Real areaFraction = 0;  // sum pi a_i^2 / (Lx Ly)
  Real sizeRatio = 1;     // largest over smallest radius
  Real maxOverlap = 0;    // largest -h over all pairs, in a (0 without overlaps)
  std::vector<std::string> warnings;
};

// `describe(i)` names particle i in messages (e.g. "particle 3 (start.conf line 9)"). Throws
// InputError for a refused configuration, naming both particles and the bound.
ConfigurationFacts checkConfiguration(const std::vector<Vec2>& position, const std::vector<Real>& radius, Real lx,
                                      Real ly, Real strain, const std::function<std::string(int)>& describe);

// The line of particle i in a configuration file: the format allows no blank or comment lines
// among the particles (ConfigurationFile.hpp), so it is fixed.
inline std::size_t configurationLine(std::size_t i) { return 6 + i; }

}  // namespace shearjam::app
