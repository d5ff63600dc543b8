#include "shearjam/run/ResultJson.hpp"

#include <algorithm>
#include <iterator>
#include <string_view>

#include "shearjam/core/Errors.hpp"
#include "shearjam/protocol/StageOutcome.hpp"

namespace shearjam::app {
namespace {

// "end" names the outcome (StageOutcome.hpp); reading it back gives the protocol's StageEnd, which
// for "at_rest" is the jamming thresholds' stop (the stress, 0, is read with it).
StageEnd endFromName(const std::string& name) {
  if (name == "jammed" || name == "at_rest") return StageEnd::Jammed;
  if (name == "strain_limit") return StageEnd::StrainLimit;
  if (name == "time_limit") return StageEnd::TimeLimit;
  if (name == "interrupted") return StageEnd::Interrupted;
  throw InputError("unknown stage end '" + name + "'");
}

}  // namespace

io::Json stageResultJson(const StageResult& r) {
  io::Json s = io::Json::object();
  const StageOutcome outcome = stageOutcome(r);
  s["stress"] = r.stress;
  s["jammed"] = outcome == StageOutcome::Jammed;
  s["at_rest"] = outcome == StageOutcome::AtRest;
  s["end"] = outcomeName(outcome);
  s["strain"] = r.strain;
  s["time"] = r.time;
  s["duration"] = r.duration;
  if (r.timeToJam) s["time_to_jam"] = *r.timeToJam;
  s["Z"] = r.Z;
  s["Z_min_every_step"] = r.Zmin;  // "Z_min" itself is the fixed-strain-interval one (addZminSamples)
  s["sigma_xy_over_P"] = r.sigmaXYoverP;
  s["rattlers"] = r.rattlers;
  s["max_overlap"] = r.maxOverlap;
  s["steps"] = r.steps;
  s["unconfirmed_jams"] = r.unconfirmedJams;
  s["work"] = stageWorkJson(r.work);
  return s;
}

StageResult stageResultFromJson(const io::Json& s) {
  StageResult r;
  r.stress = s.at("stress").get<double>();
  r.end = endFromName(s.at("end").get<std::string>());
  r.strain = s.at("strain").get<double>();
  r.time = s.at("time").get<double>();
  r.duration = s.at("duration").get<double>();
  if (s.contains("time_to_jam")) r.timeToJam = s.at("time_to_jam").get<double>();
  r.Z = s.at("Z").get<double>();
  r.Zmin = s.at("Z_min_every_step").get<double>();
  r.sigmaXYoverP = s.at("sigma_xy_over_P").get<double>();
  r.rattlers = s.at("rattlers").get<int>();
  r.maxOverlap = s.at("max_overlap").get<double>();
  r.steps = s.at("steps").get<long>();
  r.unconfirmedJams = s.at("unconfirmed_jams").get<long>();
  r.work = stageWorkFromJson(s.at("work"));
  return r;
}

void addZminSamples(io::Json& stage, const ZminStage& z, Real interval) {
  // A stage without samples (none can be: the first one is the stage's start) gets none of these.
  if (z.samples == 0) return;
  stage["Z_min"] = z.Zmin;
  stage["Z_min_strain_interval"] = interval;
  stage["Z_min_samples"] = z.samples;
}

namespace {

// The counters as they are named in summary.json and checkpoints, in their output order; the
// writer puts the model's "factorizations" after linear_setups.
struct CounterField {
  const char* key;
  long integrate::SolverCounters::*member;
};
constexpr CounterField kCounterFields[] = {
    {"steps", &integrate::SolverCounters::steps},
    {"rhs_evals", &integrate::SolverCounters::rhs_evals},
    {"linear_setups", &integrate::SolverCounters::linear_setups},
    {"nonlinear_iterations", &integrate::SolverCounters::nonlinear_iterations},
    {"nonlinear_failures", &integrate::SolverCounters::nonlinear_failures},
    {"error_test_failures", &integrate::SolverCounters::error_test_failures},
    {"root_evals", &integrate::SolverCounters::root_evals},
    {"restarts", &integrate::SolverCounters::restarts},
    {"jacobian_evals", &integrate::SolverCounters::jacobian_evals},
    {"located_events", &integrate::SolverCounters::located_events},
    {"newton_cycles", &integrate::SolverCounters::newton_cycles},
};
// Counted since a later version: a checkpoint or summary from before reads 0.
constexpr const char* kLaterCounters[] = {"newton_cycles"};

}  // namespace

integrate::SolverCounters countersFromJson(const io::Json& s) {
  integrate::SolverCounters c;
  for (const CounterField& f : kCounterFields) {
    const bool later = std::find(std::begin(kLaterCounters), std::end(kLaterCounters),
                                 std::string_view(f.key)) != std::end(kLaterCounters);
    if (later && !s.contains(f.key)) continue;
    c.*f.member = s.at(f.key).get<long>();
  }
  return c;
}

io::Json countersJson(const integrate::SolverCounters& c, long factorizations) {
  io::Json s = io::Json::object();
  for (const CounterField& f : kCounterFields) {
    s[f.key] = c.*f.member;
    if (f.member == &integrate::SolverCounters::linear_setups) s["factorizations"] = factorizations;
  }
  return s;
}

// A stage's work: the solver's counters (as in "solver"), the factorisations of R, the events and
// steps per event.
io::Json stageWorkJson(const StageWork& w) {
  io::Json s = countersJson(w.solver, w.resistanceFactorizations);
  s["contact_onsets"] = w.contacts.onsets;
  s["contact_openings"] = w.contacts.openings;
  s["ramp_crossings"] = w.contacts.rampCrossings;
  s["slip_switches"] = w.slipSwitches;
  s["events"] = w.events();
  s["steps_per_event"] = w.stepsPerEvent();
  return s;
}

StageWork stageWorkFromJson(const io::Json& s) {
  StageWork w;
  w.solver = countersFromJson(s);
  w.resistanceFactorizations = s.at("factorizations").get<long>();
  w.contacts.onsets = s.at("contact_onsets").get<long>();
  w.contacts.openings = s.at("contact_openings").get<long>();
  w.contacts.rampCrossings = s.at("ramp_crossings").get<long>();
  w.slipSwitches = s.at("slip_switches").get<long>();
  return w;
}

}  // namespace shearjam::app
