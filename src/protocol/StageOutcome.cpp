#include "shearjam/protocol/StageOutcome.hpp"

namespace shearjam {

StageOutcome stageOutcome(const StageResult& r) {
  switch (r.end) {
    // The stress of a stage is the case file's value, so "zero" is exactly 0: any nonzero stress
    // that the suspension holds without flowing is a jammed state.
    case StageEnd::Jammed: return r.stress == 0 ? StageOutcome::AtRest : StageOutcome::Jammed;
    case StageEnd::StrainLimit: return StageOutcome::StrainLimit;
    case StageEnd::TimeLimit: return StageOutcome::TimeLimit;
    case StageEnd::Interrupted: return StageOutcome::Interrupted;
  }
  return StageOutcome::Interrupted;
}

const char* outcomeName(StageOutcome o) {
  switch (o) {
    case StageOutcome::Jammed: return "jammed";
    case StageOutcome::AtRest: return "at_rest";
    case StageOutcome::StrainLimit: return "strain_limit";
    case StageOutcome::TimeLimit: return "time_limit";
    case StageOutcome::Interrupted: return "interrupted";
  }
  return "?";
}

}  // namespace shearjam
