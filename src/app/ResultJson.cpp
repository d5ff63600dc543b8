#include "shearjam/app/ResultJson.hpp"

#include "shearjam/core/Errors.hpp"

namespace shearjam::app {
namespace {

const char* endName(StageEnd e) {
  switch (e) {
    case StageEnd::Jammed: return "jammed";
    case StageEnd::StrainLimit: return "strain_limit";
    case StageEnd::TimeLimit: return "time_limit";
  }
  return "?";
}

StageEnd endFromName(const std::string& name) {
  for (StageEnd e : {StageEnd::Jammed, StageEnd::StrainLimit, StageEnd::TimeLimit})
    if (name == endName(e)) return e;
  throw InputError("unknown stage end '" + name + "'");
}

}  // namespace

io::JsonValue stageResultJson(const StageResult& r) {
  io::JsonValue s = io::JsonValue::object();
  s.set("stress", r.stress);
  s.set("jammed", r.jammed());
  s.set("end", endName(r.end));
  s.set("strain", r.strain);
  s.set("time", r.time);
  s.set("duration", r.duration);
  s.set("Z", r.Z);
  s.set("Z_min", r.Zmin);
  s.set("sigma_xy_over_P", r.sigmaXYoverP);
  s.set("rattlers", r.rattlers);
  s.set("max_overlap", r.maxOverlap);
  s.set("steps", r.steps);
  s.set("unconfirmed_jams", r.unconfirmedJams);
  return s;
}

StageResult stageResultFromJson(const io::JsonValue& s) {
  StageResult r;
  r.stress = s.at("stress").asNumber();
  r.end = endFromName(s.at("end").asString());
  r.strain = s.at("strain").asNumber();
  r.time = s.at("time").asNumber();
  r.duration = s.at("duration").asNumber();
  r.Z = s.at("Z").asNumber();
  r.Zmin = s.at("Z_min").asNumber();
  r.sigmaXYoverP = s.at("sigma_xy_over_P").asNumber();
  r.rattlers = static_cast<int>(s.at("rattlers").asNumber());
  r.maxOverlap = s.at("max_overlap").asNumber();
  r.steps = static_cast<long>(s.at("steps").asNumber());
  r.unconfirmedJams = static_cast<long>(s.at("unconfirmed_jams").asNumber());
  return r;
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
};

}  // namespace

integrate::SolverCounters countersFromJson(const io::JsonValue& s) {
  integrate::SolverCounters c;
  for (const CounterField& f : kCounterFields) c.*f.member = static_cast<long>(s.at(f.key).asNumber());
  return c;
}

io::JsonValue countersJson(const integrate::SolverCounters& c, long factorizations) {
  io::JsonValue s = io::JsonValue::object();
  for (const CounterField& f : kCounterFields) {
    s.set(f.key, c.*f.member);
    if (f.member == &integrate::SolverCounters::linear_setups) s.set("factorizations", factorizations);
  }
  return s;
}

}  // namespace shearjam::app
