#include "shearjam/analysis/StressedNetwork.hpp"

#include <cmath>
#include <numeric>
#include <stdexcept>

namespace shearjam {

int orientationBin(Vec2 n) {
  Real angle = std::atan2(n.y, n.x);  // in [-pi, pi]
  if (angle < 0) angle += M_PI;
  if (angle >= M_PI) angle -= M_PI;  // n = (-1, +0) gives exactly pi: the same direction as (1, 0)
  const int bin = static_cast<int>(angle / M_PI * kOrientationBins);
  return bin < kOrientationBins ? bin : kOrientationBins - 1;  // rounding just below pi
}

StressedNetwork findStressedNetwork(const std::vector<Real>& pressure, const std::vector<PairIndex>& contacts,
                                    const std::vector<Vec2>& normals) {
  if (normals.size() != contacts.size()) throw std::invalid_argument("findStressedNetwork: one normal per contact");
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
    ++out.orientationHistogram[orientationBin(normals[k])];
  }
  return out;
}

}  // namespace shearjam
