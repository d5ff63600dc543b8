#pragma once
// Rattler removal and the contact number Z (model.md §6): particles with fewer than minContacts
// contacts among the remaining ones are removed, repeatedly, until none is left to remove.
#include <vector>

#include "shearjam/geometry/NeighbourList.hpp"

namespace shearjam {

struct ContactCount {
  std::vector<bool> rattler;         // per particle
  std::vector<bool> contactRemoved;  // per contact: touches a rattler
  int rattlers = 0;
  int contacts = 0;  // among non-rattlers
  Real Z = 0;        // 2 N_c / (N - rattlers); 0 when everything rattles
};

// minContacts: d = 2 for frictional discs, d + 1 = 3 without friction.
ContactCount countContacts(int particles, const std::vector<PairIndex>& contacts, int minContacts);

inline int rattlerThreshold(bool frictional) { return frictional ? 2 : 3; }

}  // namespace shearjam
