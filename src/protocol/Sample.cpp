#include "shearjam/protocol/Sample.hpp"

#include <algorithm>

#include "shearjam/physics/NormalContact.hpp"

namespace shearjam {

Sample makeSample(const ModelView& model, const Evaluation& e, Real time, int stage, Real stageStrain) {
  Sample s;
  s.time = time;
  s.stage = stage;
  s.stageStrain = stageStrain;
  s.evaluation = &e;
  s.stress = computeStress(model, e);
  for (const PairGeometry& g : e.pairs) {
    if (!NormalContact::inContact(g)) continue;
    s.contacts.push_back({g.i, g.j});
    s.contactNormals.push_back(g.n);
    s.maxOverlap = std::max(s.maxOverlap, -g.gap);
  }
  s.count = countContacts(static_cast<int>(e.position.size()), s.contacts, kRattlerMinContacts);
  return s;
}

ContactCount contactNumber(const Evaluation& e) {
  std::vector<PairIndex> contacts;
  for (const PairGeometry& g : e.pairs)
    if (NormalContact::inContact(g)) contacts.push_back({g.i, g.j});
  return countContacts(static_cast<int>(e.position.size()), contacts, kRattlerMinContacts);
}

}  // namespace shearjam
