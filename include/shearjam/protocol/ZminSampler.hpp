#pragma once
// Z_min of each stage as the minimum over states taken at a fixed strain interval (model.md §6).
// The protocol's own minimum looks at every accepted step, so it depends on how densely the
// integrator steps (tolerances, method, restarts): a brief dip of Z is seen or missed with the
// step size. Here Z (rattler-free, model.md §6) is sampled at the stage's start, at the first
// accepted state at or past each multiple k * interval of the stage's |strain| (one sample when a
// step jumps over several), and at the stage's end. The number of samples is fixed by the strain,
// and a different step density moves each sample by less than one step's strain.
//
// It observes the protocol (ProtocolObserver) and asks for Z of the state after a step only when
// a multiple is reached, so the protocol's event and restart logic is untouched. What it has seen
// is part of a checkpoint (position()), so that a resumed run reports the same Z_min as one that
// never stopped.
#include <functional>
#include <vector>

#include "shearjam/core/ParameterDecl.hpp"
#include "shearjam/protocol/ShearProtocol.hpp"

namespace shearjam {

// The case-file keys this component owns (see docs/case-file.md).
std::vector<ParameterDecl> zminSamplerParameters();

struct ZminStage {
  Real Zmin = 0;
  long samples = 0;  // 0: no sample yet (the stage has not started)
};

// Where the sampler is: the finished stages and the running one.
struct ZminSamplerPosition {
  std::vector<ZminStage> finished;
  int stage = -1;         // the running stage; -1 before the first stage's first sample
  ZminStage running;
  long nextMultiple = 1;  // the next multiple of the interval to sample at
};

// Z of the state after the latest accepted step (called from onStep).
using CurrentZ = std::function<Real()>;
// The protocol's: the rattler-free Z of protocol.position().state (evaluated just before onStep,
// so the model's memo answers).
CurrentZ currentZOf(StressControlledModel& model, const ShearProtocol& protocol);

class ZminSampler final : public ProtocolObserver {
 public:
  // interval > 0 (std::invalid_argument otherwise).
  ZminSampler(CurrentZ currentZ, Real interval, ZminSamplerPosition from = {});

  void onSample(const Sample& s) override;
  void onStep(int stage, Real time, Real stageStrain, Real shearRate, long steps, const StageWork& work) override;
  void onStageEnd(const Sample& s, const StageResult& r) override;

  Real interval() const { return interval_; }
  const ZminSamplerPosition& position() const { return position_; }
  // Stage s: finished, or the running one (an interrupted run's last stage).
  ZminStage stage(int s) const;

 private:
  void add(Real Z);

  CurrentZ currentZ_;
  Real interval_;
  ZminSamplerPosition position_;
  bool sampledThisStep_ = false;  // the stage-end state is that step's state: not sampled twice
};

}  // namespace shearjam
