#pragma once
// Stressed particles and the orientation of the contacts between them (model.md §6; paper Sec. 3,
// "Stress-bearing structure", Fig. 4): a particle is stressed when its pressure
// P^(i) = -tr S_i / 2 exceeds the mean <P> over all particles.
#include <array>
#include <vector>

#include "shearjam/geometry/NeighbourList.hpp"

namespace shearjam {

inline constexpr int kOrientationBins = 36;  // 5 degrees each over [0, pi), as in Fig. 4c

struct StressedNetwork {
  std::vector<bool> stressed;
  int stressedParticles = 0;
  int stressedContacts = 0;
  // Counts of contacts between two stressed particles by the angle of n in [0, pi).
  std::array<int, kOrientationBins> orientationHistogram{};
};

// The bin of a contact direction: n and -n are the same direction, so the angle is taken modulo
// pi; bin k holds angles in [k pi / 36, (k + 1) pi / 36).
int orientationBin(Vec2 normal);

StressedNetwork findStressedNetwork(const std::vector<Real>& particlePressure,
                                    const std::vector<PairIndex>& contacts, const std::vector<Vec2>& normals);

}  // namespace shearjam
