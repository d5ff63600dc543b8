#include "shearjam/analysis/Rattlers.hpp"

namespace shearjam {

ContactCount countContacts(int particles, const std::vector<PairIndex>& contacts, int minContacts) {
  ContactCount out;
  out.rattler.assign(particles, false);
  out.contactRemoved.assign(contacts.size(), false);
  std::vector<int> degree(particles, 0);
  std::vector<std::vector<int>> incident(particles);
  for (std::size_t k = 0; k < contacts.size(); ++k) {
    ++degree[contacts[k].i];
    ++degree[contacts[k].j];
    incident[contacts[k].i].push_back(static_cast<int>(k));
    incident[contacts[k].j].push_back(static_cast<int>(k));
  }
  // Removing a rattler can make its neighbours rattlers: work through a queue to the fixed point.
  std::vector<int> queue;
  for (int i = 0; i < particles; ++i)
    if (degree[i] < minContacts) {
      out.rattler[i] = true;
      queue.push_back(i);
    }
  while (!queue.empty()) {
    const int i = queue.back();
    queue.pop_back();
    for (int k : incident[i]) {
      if (out.contactRemoved[k]) continue;
      out.contactRemoved[k] = true;
      const int other = contacts[k].i == i ? contacts[k].j : contacts[k].i;
      --degree[i];
      if (--degree[other] < minContacts && !out.rattler[other]) {
        out.rattler[other] = true;
        queue.push_back(other);
      }
    }
  }
  for (bool r : out.rattler) out.rattlers += r;
  for (bool removed : out.contactRemoved) out.contacts += !removed;
  const int remaining = particles - out.rattlers;
  out.Z = remaining > 0 ? 2.0 * out.contacts / remaining : 0;
  return out;
}

}  // namespace shearjam
