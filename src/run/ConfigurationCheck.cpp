#include "shearjam/run/ConfigurationCheck.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>

#include "shearjam/core/Errors.hpp"
#include "shearjam/geometry/LeesEdwardsBox.hpp"

namespace shearjam::app {

ConfigurationFacts checkConfiguration(const std::vector<Vec2>& position, const std::vector<Real>& radius, Real lx,
                                      Real ly, Real strain, const std::function<std::string(int)>& describe) {
  ConfigurationFacts facts;
  const int n = static_cast<int>(radius.size());
  if (n == 0) return facts;
  Real area = 0;
  for (Real a : radius) area += std::numbers::pi * a * a;
  facts.areaFraction = area / (lx * ly);
  const auto [smallest, largest] = std::minmax_element(radius.begin(), radius.end());
  facts.sizeRatio = *largest / *smallest;

  const LeesEdwardsBox box(lx, ly);
  int warnI = -1, warnJ = -1;
  Real warnRelative = 0;
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j) {
      const Real ai = radius[i], aj = radius[j];
      const Real distance = norm(box.separation(position[i], position[j], strain).r);
      const Real overlap = ai + aj - distance;
      if (overlap <= 0) continue;  // the common case: nothing more to do for this pair
      std::ostringstream why;
      why.precision(6);
      if (distance < kCoincidentDistance * 0.5 * (ai + aj)) {
        why << describe(i) << " and " << describe(j) << " have coincident centres (distance " << distance
            << "): remove one of them";
        throw InputError(why.str());
      }
      facts.maxOverlap = std::max(facts.maxOverlap, overlap);
      const Real relative = overlap / std::min(ai, aj);
      if (relative > kRefusedOverlap) {
        why << describe(i) << " and " << describe(j) << " overlap by " << overlap << " a, " << relative
            << " of the smaller radius: more than the " << kRefusedOverlap
            << " that a configuration may start with (relax it first, e.g. shearjam generate)";
        throw InputError(why.str());
      }
      if (relative > kWarnedOverlap && relative > warnRelative) {
        warnRelative = relative;
        warnI = i;
        warnJ = j;
      }
    }
  if (warnI >= 0) {
    std::ostringstream w;
    w.precision(3);
    w << "the configuration starts with overlaps up to " << warnRelative << " of the smaller radius ("
      << describe(warnI) << " and " << describe(warnJ) << "), more than " << kWarnedOverlap
      << ": the contacts push them apart in the first steps";
    facts.warnings.push_back(w.str());
  }
  return facts;
}

}  // namespace shearjam::app
