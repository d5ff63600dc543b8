#include "shearjam/protocol/StageWork.hpp"

namespace shearjam {

StageWork workSince(const StageWork& now, const StageWork& before) {
  StageWork d;
  d.solver = now.solver - before.solver;
  d.resistanceFactorizations = now.resistanceFactorizations - before.resistanceFactorizations;
  d.contacts = now.contacts - before.contacts;
  d.slipSwitches = now.slipSwitches - before.slipSwitches;
  return d;
}

}  // namespace shearjam
