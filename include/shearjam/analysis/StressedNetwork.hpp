#pragma once
// Stressed particles and the orientation of the contacts between them (model.md §6; paper Sec. 4):
// a particle is stressed when its pressure P^(i) = -tr S_i / 2 exceeds the mean.
#include <array>
#include <vector>

#include "shearjam/geometry/NeighbourList.hpp"

namespace shearjam {

struct StressedNetwork {
  std::vector<bool> stressed;
  int stressedParticles = 0;
  int stressedContacts = 0;
  // Angle of n in [0, pi), 36 bins of 5 degrees, counts of contacts between stressed particles.
  std::array<int, 36> orientationHistogram{};
};

StressedNetwork findStressedNetwork(const std::vector<Real>& particlePressure,
                                    const std::vector<PairIndex>& contacts, const std::vector<Vec2>& normals);

}  // namespace shearjam
