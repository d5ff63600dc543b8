#include "shearjam/protocol/ShearProtocol.hpp"

#include <algorithm>
#include <cmath>

#include "shearjam/core/Errors.hpp"
#include "shearjam/integrate/Stepper.hpp"
#include "shearjam/protocol/JamConfirmation.hpp"

namespace shearjam {

ShearProtocol::ShearProtocol(StressControlledModel& model, integrate::IntegratorSettings settings, StagePlan plan)
    : model_(model), settings_(settings), plan_(std::move(plan)) {}

Sample ShearProtocol::sampleAt(const Real* y, Real t) {
  const Evaluation& e = model_.evaluate(y);
  Sample s = makeSample(model_.view(), e, t, position_.stage, e.strain - position_.stageStartStrain);
  s.counters = counters();
  s.factorizations = factorizations();
  return s;
}

integrate::SolverCounters ShearProtocol::counters() const {
  return integrator_ ? position_.priorCounters + integrator_->counters() : position_.priorCounters;
}

long ShearProtocol::factorizations() const { return position_.priorFactorizations + model_.factorizations(); }

long ShearProtocol::pairListBuilds() const {
  return position_.priorPairListBuilds + model_.pairListBuilds() - buildsAtStart_;
}

StageWork ShearProtocol::work() const {
  StageWork w;
  w.solver = counters();
  w.resistanceFactorizations = position_.priorResistanceFactorizations + model_.resistance().factorizations();
  w.contacts = position_.priorContactEvents + model_.contactEvents();
  w.slipSwitches = position_.priorSlipSwitches + model_.slipSwitches();
  return w;
}

std::string ShearProtocol::largestLocalError() const {
  return integrator_ ? integrator_->largestLocalError() : std::string();
}

void ShearProtocol::setPauses(long everySteps, std::function<bool()> stopRequested) {
  pauseEvery_ = everySteps;
  stopRequested_ = std::move(stopRequested);
}

ProtocolResult ShearProtocol::run(std::vector<Real> y0) {
  ProtocolPosition start;
  start.state = std::move(y0);
  start.stageStartStrain = start.state[model_.layout().strain()];
  return resume(start, {});
}

ProtocolResult ShearProtocol::resume(const ProtocolPosition& from, std::vector<StageResult> done) {
  position_ = from;
  // The builds of the model's set-up (makeState) belong to whoever built it, not to this run.
  buildsAtStart_ = model_.pairListBuilds();
  const std::unique_ptr<integrate::Stepper> stepper = integrate::makeStepper(model_, settings_);
  integrate::Stepper& integrator = *stepper;
  integrator_ = &integrator;
  // However this ends (a numerical failure throws), the integrator's work goes into the position
  // and the pointer to it does not outlive it: a checkpoint after a failure reads both.
  struct Detach {
    ShearProtocol& p;
    ~Detach() {
      p.position_.priorCounters = p.counters();
      p.position_.priorPairListBuilds = p.pairListBuilds();
      p.buildsAtStart_ = p.model_.pairListBuilds();
      p.integrator_ = nullptr;
    }
  } detach{*this};
  finished_ = std::move(done);
  status_ = ProtocolStatus::Finished;
  bool fresh = true;
  while (position_.stage < static_cast<int>(plan_.stresses.size())) {
    const std::optional<StageResult> r = runStage(integrator, fresh);
    fresh = false;
    if (!r) break;  // paused or stopped inside the stage
    finished_.push_back(*r);
    ++position_.stage;
    position_.stageStartStrain = position_.state[model_.layout().strain()];
    position_.stageStartTime = position_.time;
    position_.Zmin = 1e300;
    position_.stageStarted = false;
    position_.jam = JamConfirmation{};
    position_.stageSteps = 0;
    position_.lastSampleStrain = 0;
    position_.stepsSinceSample = 0;
    position_.stageStartWork = work();
  }
  ProtocolResult result;
  result.status = status_;
  result.stages = finished_;
  if (status_ == ProtocolStatus::Stopped) result.stages.push_back(interrupted_);
  result.counters = counters();
  result.factorizations = factorizations();
  result.pairListBuilds = pairListBuilds();
  result.finalState = position_.state;
  result.finalTime = position_.time;
  return result;
}

void ShearProtocol::fillStageResult(StageResult& r, const Sample& s) const {
  r.strain = position_.state[model_.layout().strain()] - position_.stageStartStrain;
  r.time = position_.time;
  r.duration = position_.time - position_.stageStartTime;
  r.Z = s.count.Z;
  r.Zmin = position_.Zmin;
  const Real P = s.stress.pressure();
  r.sigmaXYoverP = P != 0 ? s.stress.total.xy / P : 0;
  r.rattlers = s.count.rattlers;
  r.maxOverlap = s.maxOverlap;
  r.unconfirmedJams = position_.jam.unconfirmed;
  r.work = workSince(work(), position_.stageStartWork);
}

StageResult ShearProtocol::startStage(integrate::Stepper& integrator, bool fresh) {
  const Real stress = plan_.stresses[position_.stage];
  model_.setImposedStress(stress);
  RootSettings& roots = model_.rootSettings();
  roots.stageStartStrain = position_.stageStartStrain;
  roots.maxStageStrain = plan_.maxStageStrain;
  roots.velocityThreshold = plan_.velocityThreshold;
  roots.rateThreshold = plan_.rateThreshold;
  recentStrain_.clear();
  // A stress change is a discontinuity of the right-hand side: start CVODE afresh at this point.
  if (fresh)
    integrator.initialize(position_.time, position_.state.data());
  else
    integrator.restart(position_.time, position_.state.data());

  StageResult r;
  r.stress = stress;
  r.steps = position_.stageSteps;
  if (!position_.stageStarted) {
    const Sample first = sampleAt(position_.state.data(), position_.time);
    position_.Zmin = std::min(position_.Zmin, first.count.Z);
    for (auto* o : observers_) o->onSample(first);
    position_.stageStarted = true;
  }
  return r;
}

integrate::StepResult ShearProtocol::takeStep(integrate::Stepper& integrator, Real tStop, StageResult& r) {
  if (counters().steps >= plan_.maxSteps)
    throw NumericalError("the step budget of " + std::to_string(plan_.maxSteps) +
                         " integrator steps (protocol.max_steps) is used up at t = " +
                         std::to_string(position_.time));
  const integrate::StepResult step = integrator.step(tStop);
  ++r.steps;
  ++position_.steps;
  position_.stageSteps = r.steps;
  position_.time = step.t;
  position_.state.assign(integrator.state(), integrator.state() + model_.size());
  const Evaluation& e = model_.evaluate(position_.state.data());
  const Real stageStrain = e.strain - position_.stageStartStrain;
  if (!observers_.empty()) {
    const StageWork stageWork = workSince(work(), position_.stageStartWork);
    for (auto* o : observers_) o->onStep(position_.stage, step.t, stageStrain, e.shearRate, r.steps, stageWork);
  }
  return step;
}

bool ShearProtocol::handleStepEvents(integrate::Stepper& integrator, const integrate::StepResult& step,
                                     StageResult& r) {
  bool ended = false;
  bool candidate = false;
  if (step.status == integrate::StepStatus::Root) {
    const auto& found = step.rootsFound;
    if (found[RootIndex::jammed] != 0) {
      candidate = true;
    } else if (found[RootIndex::strainLimit] != 0) {
      r.end = StageEnd::StrainLimit;
      ended = true;
    } else {
      std::vector<Real> edited = position_.state;
      if (model_.applySpringRoots(found, edited, settings_.rtol)) {
        position_.state = edited;
        integrator.restart(step.t, edited.data());
      }
    }
  } else if (step.status == integrate::StepStatus::StopTime) {
    r.end = StageEnd::TimeLimit;
    ended = true;
  }
  // A located jam, or a stage that starts in (or slips into) a jammed state without a sign change
  // of the root, is confirmed over a window before the stage ends (JamConfirmation.hpp).
  if (!ended) {
    const Evaluation& e = model_.evaluate(position_.state.data());
    // The trajectory's own strain rate where the stepper has one, as in the root function.
    trajectoryRate_.resize(static_cast<std::size_t>(model_.size()));
    Real shearRate = integrator.trajectoryRate(trajectoryRate_.data())
                         ? trajectoryRate_[static_cast<std::size_t>(model_.layout().strain())]
                         : e.shearRate;
    // ... or the secant over the last two steps where it is smaller (RecentStrain.hpp).
    recentStrain_.push(step.t, e.strain);
    if (const auto twoStep = recentStrain_.twoStepRate()) shearRate = std::min(std::abs(shearRate), *twoStep);
    const bool jammedNow = jammed(e, shearRate, model_.rootSettings());
    if (position_.jam.observe(plan_.jamConfirmationTime, step.t, jammedNow, candidate || jammedNow) ==
        JamConfirmation::Verdict::Confirmed) {
      r.end = StageEnd::Jammed;
      r.timeToJam = position_.jam.start - position_.stageStartTime;
      ended = true;
    }
  }
  if (!ended && model_.needsResize()) {
    position_.state = model_.resizeState(position_.state);
    integrator.initialize(position_.time, position_.state.data());
  }
  return ended;
}

void ShearProtocol::recordStep(StageResult& r, bool ended) {
  // Z_min needs the contact number after every step; the full sample (stresses) only when it is
  // written out.
  position_.Zmin = std::min(position_.Zmin, contactNumber(model_.evaluate(position_.state.data())).Z);
  const Real strainNow = position_.state[model_.layout().strain()] - position_.stageStartStrain;
  const bool due = std::abs(strainNow - position_.lastSampleStrain) >= plan_.sampleStrain ||
                   ++position_.stepsSinceSample >= plan_.sampleSteps;
  if (!due && !ended) return;
  const Sample s = sampleAt(position_.state.data(), position_.time);
  position_.lastSampleStrain = strainNow;
  position_.stepsSinceSample = 0;
  if (ended) fillStageResult(r, s);
  for (auto* o : observers_) {
    o->onSample(s);
    if (ended) o->onStageEnd(s, r);
  }
}

bool ShearProtocol::stopsOrPauses(const StageResult& r) {
  if (stopRequested_ && stopRequested_()) {
    interrupted_ = r;
    interrupted_.end = StageEnd::Interrupted;
    fillStageResult(interrupted_, sampleAt(position_.state.data(), position_.time));
    status_ = ProtocolStatus::Stopped;
    return true;
  }
  if (pauseEvery_ > 0 && position_.steps % pauseEvery_ == 0) {
    status_ = ProtocolStatus::Paused;
    return true;
  }
  return false;
}

std::optional<StageResult> ShearProtocol::runStage(integrate::Stepper& integrator, bool fresh) {
  StageResult r = startStage(integrator, fresh);
  const Real tStop = position_.stageStartTime + plan_.maxStageTime;
  while (true) {
    const integrate::StepResult step = takeStep(integrator, tStop, r);
    const bool ended = handleStepEvents(integrator, step, r);
    recordStep(r, ended);
    if (ended) return r;
    // Stop and pause points are step boundaries: every sample of this step is delivered.
    if (stopsOrPauses(r)) return std::nullopt;
  }
}

}  // namespace shearjam
