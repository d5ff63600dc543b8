#include "shearjam/analysis/StressedNetwork.hpp"

#include <cmath>
#include <numeric>

namespace shearjam {

StressedNetwork findStressedNetwork(const std::vector<Real>& pressure, const std::vector<PairIndex>& contacts,
                                    const std::vector<Vec2>& normals) {
  StressedNetwork out;
  const std::size_t n = pressure.size();
  out.stressed.assign(n, false);
  if (n == 0) return out;
  const Real mean = std::accumulate(pressure.begin(), pressure.end(), Real(0)) / static_cast<Real>(n);
  for (std::size_t i = 0; i < n; ++i) {
    out.stressed[i] = pressure[i] > mean;
    out.stressedParticles += out.stressed[i];
  }
  for (std::size_t k = 0; k < contacts.size(); ++k) {
    if (!out.stressed[contacts[k].i] || !out.stressed[contacts[k].j]) continue;
    ++out.stressedContacts;
    Real angle = std::atan2(normals[k].y, normals[k].x);
    if (angle < 0) angle += M_PI;  // n and -n are the same contact direction
    int bin = static_cast<int>(angle / M_PI * 36);
    if (bin >= 36) bin = 35;
    ++out.orientationHistogram[bin];
  }
  return out;
}

}  // namespace shearjam
