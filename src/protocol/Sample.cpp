#include "shearjam/protocol/Sample.hpp"

#include <algorithm>

#include "shearjam/dynamics/StressControlledModel.hpp"

namespace shearjam {

Sample makeSample(const StressControlledModel& model, const Evaluation& e, Real time, int stage, Real stageStrain) {
  Sample s;
  s.time = time;
  s.stage = stage;
  s.stageStrain = stageStrain;
  s.evaluation = &e;
  s.stress = computeStress(model, e);
  for (const PairGeometry& g : e.pairs) {
    if (g.gap >= 0) continue;
    s.contacts.push_back({g.i, g.j});
    s.contactNormals.push_back(g.n);
    s.maxOverlap = std::max(s.maxOverlap, -g.gap);
  }
  s.count = countContacts(static_cast<int>(e.position.size()), s.contacts, kRattlerMinContacts);
  s.factorizations = model.factorizations();
  return s;
}

ContactCount contactNumber(const StressControlledModel&, const Evaluation& e) {  // one rattler rule for every model
  std::vector<PairIndex> contacts;
  for (const PairGeometry& g : e.pairs)
    if (g.gap < 0) contacts.push_back({g.i, g.j});
  return countContacts(static_cast<int>(e.position.size()), contacts, kRattlerMinContacts);
}

}  // namespace shearjam
