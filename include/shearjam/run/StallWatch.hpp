#pragma once
// Stall detection: a run whose integrator takes steps but makes no progress (a step size that has
// collapsed, or a strain that no longer moves) would otherwise go on until a wall-time limit. The
// watch sees every accepted step (a ProtocolObserver) and throws a StallError, which the run
// reports as a numerical failure (exit 3, failure.json with the time, the strain, the step size
// and the bound that was crossed; the last periodic checkpoint stays, so --resume retries from it).
// The bounds are [integrator] keys (see docs/case-file.md), off unless set. One watch sees all the
// segments of a process; its window starts afresh at every stage and in a resumed process, so a
// resumed run detects a stall at most one window later than one that never stopped.
#include <functional>
#include <string>
#include <vector>

#include "shearjam/casefile/Case.hpp"
#include "shearjam/core/Errors.hpp"
#include "shearjam/core/ParameterDecl.hpp"
#include "shearjam/protocol/ShearProtocol.hpp"

namespace shearjam::app {

// The case-file keys this component owns (see docs/case-file.md).
std::vector<ParameterDecl> stallParameters();

struct StallBounds {
  // No strain progress of stallStrain over stallSteps steps of one stage is a stall.
  long stallSteps = static_cast<long>(declaredDefault(stallParameters(), "integrator", "stall_steps"));
  Real stallStrain = declaredDefault(stallParameters(), "integrator", "stall_strain");
  // A step shorter than this (in t0) is a stall; 0: no floor.
  Real minStep = declaredDefault(stallParameters(), "integrator", "min_step");
};

StallBounds stallBoundsFromCase(const io::Case& c);

// What a stall report needs beyond the message.
class StallError : public NumericalError {
 public:
  StallError(const std::string& what, Real stepSize, std::string limitedBy)
      : NumericalError(what), stepSize_(stepSize), limitedBy_(std::move(limitedBy)) {}
  Real stepSize() const { return stepSize_; }
  // The component whose local error estimate limits the step (empty when unknown).
  const std::string& limitedBy() const { return limitedBy_; }

 private:
  Real stepSize_;
  std::string limitedBy_;
};

class StallWatch final : public ProtocolObserver {
 public:
  // `from`: the position the segment starts at (its time is the first step's start).
  StallWatch(StallBounds bounds, const ProtocolPosition& from);
  // Where the report finds what limits the step (the running protocol's largestLocalError).
  void describeLimitWith(std::function<std::string()> limit) { limit_ = std::move(limit); }
  void onStep(int stage, Real time, Real stageStrain, Real shearRate, long steps, const StageWork& work) override;

 private:
  StallBounds bounds_;
  int stage_;
  Real lastTime_;
  long windowSteps_ = 0;
  Real windowStrain_ = 0;
  bool windowStarted_ = false;
  StallError stall(const std::string& what, Real stepSize) const;
  std::function<std::string()> limit_;
};

}  // namespace shearjam::app
