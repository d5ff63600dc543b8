#pragma once
// What a finished stage means, as the outputs report it (summary.json "end" and "jammed", the
// console, sweep.tsv). The protocol stops a stage on the jamming thresholds whatever its stress
// (StageEnd::Jammed); that only means shear jamming when a nonzero stress is imposed and the
// suspension holds it. Under zero stress the same thresholds mean that the motion stopped, often
// with no contacts left (Z = 0, every particle a rattler): the stage is at rest, not jammed.
#include "shearjam/protocol/ShearProtocol.hpp"

namespace shearjam {

enum class StageOutcome {
  Jammed,       // nonzero imposed stress, jamming thresholds held: shear-jammed
  AtRest,       // zero imposed stress, motion stopped
  StrainLimit,  // not jammed within gamma_max
  TimeLimit,    // not jammed within protocol.max_stage_time
  Interrupted   // the run was stopped while the stage ran
};

StageOutcome stageOutcome(const StageResult& r);
// "jammed", "at_rest", "strain_limit", "time_limit", "interrupted" (summary.json "end").
const char* outcomeName(StageOutcome o);

}  // namespace shearjam
