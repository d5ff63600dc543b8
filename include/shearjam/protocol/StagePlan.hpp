#pragma once
// The stress programme (model.md §7): a sequence of imposed shear stresses, each held until the
// suspension jams or the stage's strain reaches its limit.
#include "shearjam/core/ParameterDecl.hpp"
#include <string_view>
#include <vector>

#include "shearjam/core/Types.hpp"

namespace shearjam {

// The case-file keys this component owns (see docs/case-file.md); the defaults below come from them.
std::vector<ParameterDecl> stagePlanParameters();

inline double stagePlanDefault(std::string_view section, std::string_view key) {
  return declaredDefault(stagePlanParameters(), section, key);
}

struct StagePlan {
  // sigma_xy of each stage, in sigma0. A repeated key cannot declare a list as its default, so the
  // reversal programme lives here, and a case without [protocol] stage keys gets it (RunSetup);
  // the declaration's help text names it.
  std::vector<Real> stresses{1, -1, 0};
  Real maxStageStrain = stagePlanDefault("protocol", "max_strain");  // gamma_max
  // safety stop for a stage that neither jams nor strains
  Real maxStageTime = stagePlanDefault("protocol", "max_stage_time");
  // jammed: max_i |V_i| below this (a gdot0) ...
  Real velocityThreshold = stagePlanDefault("protocol", "velocity_threshold");
  Real rateThreshold = stagePlanDefault("protocol", "rate_threshold");  // ... and |gdot| below this (gdot0)
  // ... after every step for this long (t0), JamConfirmation.hpp
  Real jamConfirmationTime = stagePlanDefault("protocol", "jam_confirmation_time");
  // a time-series row at least every this much strain
  Real sampleStrain = stagePlanDefault("output", "sample_strain");
  // ... or every this many steps (log-spaced near jamming)
  int sampleSteps = static_cast<int>(stagePlanDefault("output", "sample_steps"));
  // integrator steps allowed in the whole run: more is a failure
  long maxSteps = static_cast<long>(stagePlanDefault("protocol", "max_steps"));
};

// How a stage ended.
// Interrupted: the run was stopped (a signal) while the stage ran; only in an interrupted summary.
enum class StageEnd { Jammed, StrainLimit, TimeLimit, Interrupted };

}  // namespace shearjam
