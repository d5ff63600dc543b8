#include "shearjam/protocol/StagePlan.hpp"

namespace shearjam {

std::vector<ParameterDecl> stagePlanParameters() {
  ParameterDecl stage = realParameter("protocol", "stage", "sigma0", "", -1e6, 1e6,
                                      "imposed shear stress of each stage, one key per stage, in order "
                                      "(none given: the reversal protocol 1, -1, 0)");
  stage.repeated = true;
  // The protocol counts the steps over the whole run (restarts and resumes included) and stops it;
  // CVODE's own per-call limit is a different thing, so the key is the protocol's.
  ParameterDecl maxSteps = integerParameter("protocol", "max_steps", "100000000", 1, 1e15,
                                            "integrator steps allowed in the whole run; running out is a failure (diagnostic, exit 3)");
  maxSteps.formerNames = {"integrator.max_steps"};
  return {stage,
          realParameter("protocol", "max_strain", "", "5", 0, 1e6, "gamma_max: a stage ends unjammed at this strain", true),
          realParameter("protocol", "max_stage_time", "t0", "1e7", 0, 1e15, "a stage also ends after this time", true),
          realParameter("protocol", "velocity_threshold", "a gdot0", "1e-3", 0, 1, "jammed: max |V_i| below this ...", true),
          realParameter("protocol", "rate_threshold", "gdot0", "1e-8", 0, 1, "... and |gdot| below this", true),
          realParameter("protocol", "jam_confirmation_time", "t0", "1", 0, 1e6,
                        "... after every step over this window (and at least 3 steps): a crossing that does not hold is counted in unconfirmed_jams"),
          maxSteps,
          realParameter("output", "sample_strain", "", "0.01", 0, 10, "a time-series row at least every this much strain", true),
          integerParameter("output", "sample_steps", "20", 1, 1e9, "... or every this many steps")};
}

}  // namespace shearjam
