#pragma once
// Drives the stress programme through the integrator: one stage per imposed stress, each ended by
// a root (jammed, strain limit) and followed by a restart, since a stress change is a
// discontinuity (numerics.md "Friction and switches"). Stick/slip roots restart too.
#include <functional>
#include <optional>
#include <vector>

#include "shearjam/dynamics/StressControlledModel.hpp"
#include "shearjam/integrate/IntegratorSettings.hpp"
#include "shearjam/protocol/JamConfirmation.hpp"
#include "shearjam/protocol/RecentStrain.hpp"
#include "shearjam/protocol/Sample.hpp"
#include "shearjam/protocol/StagePlan.hpp"
#include "shearjam/protocol/StageWork.hpp"

namespace shearjam {

namespace integrate {
class Stepper;
struct StepResult;
}

struct StageResult {
  Real stress = 0;
  StageEnd end = StageEnd::StrainLimit;
  Real strain = 0;    // accumulated in this stage (signed)
  Real time = 0;      // at the end of the stage
  Real duration = 0;  // of the stage
  // A jammed stage: from its start to the jam that was confirmed (where both thresholds first held).
  // The stage itself ends at the confirmation, at least three steps later, and at rest those steps
  // grow to 1e6 t0, so duration overstates the time to jam (measured: 9.5e5 t0 against 5.1e4).
  std::optional<Real> timeToJam;
  Real Z = 0;         // non-rattler contact number at the end
  Real Zmin = 0;      // its minimum during the stage
  Real sigmaXYoverP = 0;
  int rattlers = 0;
  Real maxOverlap = 0;
  long steps = 0;
  long unconfirmedJams = 0;  // located jams that did not hold over the confirmation window
  StageWork work;            // what the stage cost, with the events that set its step
  bool jammed() const { return end == StageEnd::Jammed; }
};

class ProtocolObserver {
 public:
  virtual ~ProtocolObserver() = default;
  // A time-series point (every few steps or strain increments, and at each stage end).
  virtual void onSample(const Sample&) {}
  // After every accepted step: cheap progress information.
  virtual void onStep(int /*stage*/, Real /*time*/, Real /*stageStrain*/, Real /*shearRate*/, long /*steps*/,
                      const StageWork& /*stageWork*/) {}
  virtual void onStageEnd(const Sample&, const StageResult&) {}
};

// How ShearProtocol::resume returned.
enum class ProtocolStatus {
  Finished,  // every stage ran
  Paused,    // at a pause point (every pauseEverySteps steps): the caller checkpoints and goes on
  Stopped    // the stop request was seen after a step: the caller ends the run
};

struct ProtocolResult {
  ProtocolStatus status = ProtocolStatus::Finished;
  std::vector<StageResult> stages;  // finished ones; for Stopped, then the running one (Interrupted)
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
  // The running stage's bookkeeping, so that a run continued from here samples and counts exactly
  // as one that never stopped.
  bool stageStarted = false;  // its first sample is written (and its integrator started)
  long stageSteps = 0;
  long steps = 0;  // protocol steps of the whole run: pause points are multiples of the interval
  Real lastSampleStrain = 0;
  int stepsSinceSample = 0;
  JamConfirmation jam;  // the running stage's jam confirmation
  // Work done before this position was reached by earlier runs (a resumed run's first part), so
  // that the counters of a resumed run are those of the whole run.
  integrate::SolverCounters priorCounters;
  long priorFactorizations = 0;
  long priorPairListBuilds = 0;
  long priorResistanceFactorizations = 0;
  ContactEventCounts priorContactEvents;
  long priorSlipSwitches = 0;
  // The run's work (the totals of work()) when the running stage started.
  StageWork stageStartWork;
};

class ShearProtocol {
 public:
  ShearProtocol(StressControlledModel& model, integrate::IntegratorSettings settings, StagePlan plan);

  void addObserver(ProtocolObserver& o) { observers_.push_back(&o); }
  // Return Paused after every `everySteps` steps of the whole run (0: never), and Stopped after the
  // first step at which `stopRequested()` is true. Both are step boundaries: position() is then
  // an accepted state with every sample of that step delivered.
  void setPauses(long everySteps, std::function<bool()> stopRequested);

  ProtocolResult run(std::vector<Real> y0);
  // Continue from a position (a checkpoint); finished stages are given by `done`. The integrator
  // starts afresh at `from` (CVODE keeps no history across a checkpoint).
  ProtocolResult resume(const ProtocolPosition& from, std::vector<StageResult> done);

  // The last accepted position (for checkpoints and for diagnostics after a failure).
  const ProtocolPosition& position() const { return position_; }
  // The stages finished so far (for checkpoints).
  const std::vector<StageResult>& finishedStages() const { return finished_; }
  // Work so far, including the earlier runs of a resumed one.
  integrate::SolverCounters counters() const;
  long factorizations() const;
  long pairListBuilds() const;
  // The whole run's work with its events, including the earlier runs of a resumed one.
  StageWork work() const;
  // What limits the running integrator's step (integrate::Stepper::largestLocalError); empty
  // outside resume().
  std::string largestLocalError() const;

 private:
  // nullopt when the stage pauses or stops before its end (status_ says which).
  std::optional<StageResult> runStage(integrate::Stepper& integrator, bool fresh);
  // The steps of runStage: set the stage's stress and roots, (re)start the stepper, first sample;
  StageResult startStage(integrate::Stepper& integrator, bool fresh);
  // one accepted step with its bookkeeping;
  integrate::StepResult takeStep(integrate::Stepper& integrator, Real tStop, StageResult& r);
  // its roots, stop time, jam confirmation and state resize (true: the stage ended);
  bool handleStepEvents(integrate::Stepper& integrator, const integrate::StepResult& step, StageResult& r);
  // Z_min and the samples that are due;
  void recordStep(StageResult& r, bool ended);
  // a stop request or a pause point after the step (status_ says which).
  bool stopsOrPauses(const StageResult& r);
  void fillStageResult(StageResult& r, const Sample& s) const;
  Sample sampleAt(const Real* y, Real t);

  StressControlledModel& model_;
  integrate::IntegratorSettings settings_;
  StagePlan plan_;
  std::vector<ProtocolObserver*> observers_;
  ProtocolPosition position_;
  std::vector<StageResult> finished_;
  const integrate::Stepper* integrator_ = nullptr;  // the one running, for counters
  std::vector<Real> trajectoryRate_;  // the stepper's trajectory rate after a step (scratch)
  // The strain of the stage's last accepted steps (RecentStrain.hpp). Not in the checkpoint: a run
  // builds a new protocol at every pause, a resumed one too, so both start it empty there.
  RecentStrain recentStrain_;
  long pauseEvery_ = 0;
  std::function<bool()> stopRequested_;
  ProtocolStatus status_ = ProtocolStatus::Finished;
  StageResult interrupted_;  // the running stage when the stop request was seen
  long buildsAtStart_ = 0;  // the model's pair-list builds when resume() began
};

}  // namespace shearjam
