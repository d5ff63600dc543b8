#pragma once
// Rattler removal and the contact number Z (model.md §6): particles with fewer than minContacts
// contacts among the remaining ones are removed, repeatedly, until none is left to remove (the
// k-core of the contact graph with k = minContacts); Z = 2 N_c / N over what remains.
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

ContactCount countContacts(int particles, const std::vector<PairIndex>& contacts, int minContacts);

// The rule used for every friction coefficient, mu = 0 included: a rattler has fewer than two
// contacts with non-rattlers (paper Sec. 3, "Shear reversal test"). The d + 1 = 3 rule of
// frictionless packings empties the whole network in about half of the flowing states at mu = 0
// (model.md §6 gives the measurement and the reasons); `shearjam analyse --min-contacts 3`
// recomputes a run with it.
inline constexpr int kRattlerMinContacts = 2;

}  // namespace shearjam
