#pragma once
// Progress on stderr: stage, strain, shear rate, steps, the stage's contact events and steps per
// event, wall time and an estimate of the time to the stage's strain limit. Redrawn in place on a terminal, one line every few seconds otherwise.
#include <chrono>

#include "shearjam/protocol/ShearProtocol.hpp"
#include "shearjam/protocol/ZminSampler.hpp"

namespace shearjam::app {

class ProgressReporter final : public ProtocolObserver {
 public:
  ProgressReporter(Real maxStageStrain, int stages);
  ~ProgressReporter() override;

  void onStep(int stage, Real time, Real stageStrain, Real shearRate, long steps, const StageWork& work) override;
  void onStageEnd(const Sample& s, const StageResult& r) override;
  // The run's Z_min sampler (observing before this reporter, so that a stage's end is in it).
  void setZminSampler(const ZminSampler* z) { zmin_ = z; }

 private:
  using Clock = std::chrono::steady_clock;
  Real maxStageStrain_;
  int stages_;
  bool terminal_;
  bool lineOpen_ = false;
  const ZminSampler* zmin_ = nullptr;
  Clock::time_point start_, stageStart_, lastPrint_;
};

}  // namespace shearjam::app
