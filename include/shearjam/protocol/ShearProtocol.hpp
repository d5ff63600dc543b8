#pragma once
// Drives the stress programme through the integrator: one stage per imposed stress, each ended by
// a root (jammed, strain limit) and followed by a restart, since a stress change is a
// discontinuity (numerics.md "Friction and switches"). Stick/slip roots restart too.
#include <functional>
#include <vector>

#include "shearjam/dynamics/StressControlledModel.hpp"
#include "shearjam/integrate/IntegratorSettings.hpp"
#include "shearjam/protocol/Sample.hpp"
#include "shearjam/protocol/StagePlan.hpp"

namespace shearjam {

namespace integrate {
class CvodeIntegrator;
}

struct StageResult {
  Real stress = 0;
  StageEnd end = StageEnd::StrainLimit;
  Real strain = 0;    // accumulated in this stage (signed)
  Real time = 0;      // at the end of the stage
  Real duration = 0;  // of the stage
  Real Z = 0;         // non-rattler contact number at the end
  Real Zmin = 0;      // its minimum during the stage
  Real sigmaXYoverP = 0;
  int rattlers = 0;
  Real maxOverlap = 0;
  long steps = 0;
  long unconfirmedJams = 0;  // located jams that did not hold over the confirmation window
  bool jammed() const { return end == StageEnd::Jammed; }
};

class ProtocolObserver {
 public:
  virtual ~ProtocolObserver() = default;
  // A time-series point (every few steps or strain increments, and at each stage end).
  virtual void onSample(const Sample&) {}
  // After every accepted step: cheap progress information.
  virtual void onStep(int /*stage*/, Real /*time*/, Real /*stageStrain*/, Real /*shearRate*/, long /*steps*/) {}
  virtual void onStageEnd(const Sample&, const StageResult&) {}
};

struct ProtocolResult {
  std::vector<StageResult> stages;
  integrate::SolverCounters counters;
  long factorizations = 0;
  long pairListBuilds = 0;
  std::vector<Real> finalState;
  Real finalTime = 0;
};

// Where the run is: enough to resume it.
struct ProtocolPosition {
  int stage = 0;
  Real time = 0;
  Real stageStartStrain = 0;
  Real stageStartTime = 0;
  Real Zmin = 1e300;
  std::vector<Real> state;
  // Work done before this position was reached by earlier runs (a resumed run's first part), so
  // that the counters of a resumed run are those of the whole run.
  integrate::SolverCounters priorCounters;
  long priorFactorizations = 0;
};

class ShearProtocol {
 public:
  ShearProtocol(StressControlledModel& model, integrate::IntegratorSettings settings, StagePlan plan);

  void addObserver(ProtocolObserver& o) { observers_.push_back(&o); }

  ProtocolResult run(std::vector<Real> y0);
  // Continue from a position (a checkpoint); finished stages are given by `done`.
  ProtocolResult resume(const ProtocolPosition& from, std::vector<StageResult> done);

  // The last accepted position (for checkpoints and for diagnostics after a failure).
  const ProtocolPosition& position() const { return position_; }
  // The stages finished so far (for checkpoints).
  const std::vector<StageResult>& finishedStages() const { return finished_; }
  // Work so far, including the earlier runs of a resumed one.
  integrate::SolverCounters counters() const;
  long factorizations() const;

 private:
  StageResult runStage(integrate::CvodeIntegrator& integrator, bool fresh);
  Sample sampleAt(const Real* y, Real t);

  StressControlledModel& model_;
  integrate::IntegratorSettings settings_;
  StagePlan plan_;
  std::vector<ProtocolObserver*> observers_;
  ProtocolPosition position_;
  std::vector<StageResult> finished_;
  const integrate::CvodeIntegrator* integrator_ = nullptr;  // the one running, for counters
};

}  // namespace shearjam
