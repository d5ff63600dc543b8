#pragma once
// The stress programme (model.md §7): a sequence of imposed shear stresses, each held until the
// suspension jams or the stage's strain reaches its limit.
#include "shearjam/core/ParameterDecl.hpp"
#include <vector>

#include "shearjam/core/Types.hpp"

namespace shearjam {

struct StagePlan {
  std::vector<Real> stresses{1, -1, 0};  // sigma_xy of each stage, in sigma0
  Real maxStageStrain = 5;               // gamma_max
  Real maxStageTime = 1e7;               // safety stop for a stage that neither jams nor strains
  Real velocityThreshold = 1e-3;         // jammed: max_i |V_i| below this (a gdot0) ...
  Real rateThreshold = 1e-8;             // ... and |gdot| below this (gdot0)
  Real jamConfirmationTime = 1;          // ... after every step for this long (t0), JamConfirmation.hpp
  Real sampleStrain = 0.01;              // a time-series row at least every this much strain
  int sampleSteps = 20;                  // ... or every this many steps (log-spaced near jamming)
  long maxSteps = 100'000'000;           // integrator steps allowed in the whole run: more is a failure
};

// How a stage ended.
// Interrupted: the run was stopped (a signal) while the stage ran; only in an interrupted summary.
enum class StageEnd { Jammed, StrainLimit, TimeLimit, Interrupted };

// The case-file keys this component owns (see docs/case-file.md).
std::vector<ParameterDecl> stagePlanParameters();

}  // namespace shearjam
