#include "shearjam/run/StallWatch.hpp"

#include <cmath>
#include <cstdio>

namespace shearjam::app {

StallBounds stallBoundsFromCase(const io::Case& c) {
  StallBounds b;
  b.stallSteps = static_cast<long>(c.integer("integrator", "stall_steps"));
  b.stallStrain = c.real("integrator", "stall_strain");
  b.minStep = c.real("integrator", "min_step");
  return b;
}

StallWatch::StallWatch(StallBounds bounds, const ProtocolPosition& from)
    : bounds_(bounds), stage_(from.stage), lastTime_(from.time) {}

StallError StallWatch::stall(const std::string& what, Real stepSize) const {
  const std::string limit = limit_ ? limit_() : std::string();
  return StallError(limit.empty() ? what : what + "; " + limit, stepSize, limit);
}

void StallWatch::onStep(int stage, Real time, Real stageStrain, Real, long steps, const StageWork&) {
  const Real h = time - lastTime_;
  lastTime_ = time;
  char text[320];
  if (bounds_.minStep > 0 && h < bounds_.minStep) {
    std::snprintf(text, sizeof text,
                  "stalled: step %ld of stage %d was %.3g t0 long, below [integrator] min_step = %.3g", steps, stage, h,
                  bounds_.minStep);
    throw stall(text, h);
  }
  if (!windowStarted_ || stage != stage_) {
    stage_ = stage;
    windowStarted_ = true;
    windowSteps_ = steps;
    windowStrain_ = stageStrain;
    return;
  }
  if (steps - windowSteps_ < bounds_.stallSteps) return;
  if (std::abs(stageStrain - windowStrain_) < bounds_.stallStrain) {
    std::snprintf(text, sizeof text,
                  "stalled: the strain moved by %.3g over the last %ld steps of stage %d, less than "
                  "[integrator] stall_strain = %.3g over stall_steps = %ld (last step %.3g t0)",
                  std::abs(stageStrain - windowStrain_), steps - windowSteps_, stage, bounds_.stallStrain,
                  bounds_.stallSteps, h);
    throw stall(text, h);
  }
  windowSteps_ = steps;
  windowStrain_ = stageStrain;
}

std::vector<ParameterDecl> stallParameters() {
  return {integerParameter("integrator", "stall_steps", "10000", 1, 1e15,
                           "a run whose strain moves by less than stall_strain over this many steps of a stage has "
                           "stalled: it stops as a numerical failure (exit 3, failure.json)"),
          realParameter("integrator", "stall_strain", "", "0", 0, 1e6,
                        "the strain progress over stall_steps steps below which a run has stalled, e.g. 1e-9 (0: not checked)"),
          realParameter("integrator", "min_step", "t0", "0", 0, 1e300,
                        "a step shorter than this is a stall (exit 3, failure.json); 0: no floor")};
}

}  // namespace shearjam::app
