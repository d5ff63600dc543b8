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
  return r;
}

integrate::SolverCounters countersFromJson(const io::JsonValue& s) {
  auto count = [&](const char* key) { return static_cast<long>(s.at(key).asNumber()); };
  integrate::SolverCounters c;
  c.steps = count("steps");
  c.rhs_evals = count("rhs_evals");
  c.linear_setups = count("linear_setups");
  c.nonlinear_iterations = count("nonlinear_iterations");
  c.nonlinear_failures = count("nonlinear_failures");
  c.error_test_failures = count("error_test_failures");
  c.root_evals = count("root_evals");
  c.restarts = count("restarts");
  c.jacobian_evals = count("jacobian_evals");
  return c;
}

io::JsonValue countersJson(const integrate::SolverCounters& c, long factorizations) {
  io::JsonValue s = io::JsonValue::object();
  s.set("steps", c.steps);
  s.set("rhs_evals", c.rhs_evals);
  s.set("linear_setups", c.linear_setups);
  s.set("factorizations", factorizations);
  s.set("nonlinear_iterations", c.nonlinear_iterations);
  s.set("nonlinear_failures", c.nonlinear_failures);
  s.set("error_test_failures", c.error_test_failures);
  s.set("root_evals", c.root_evals);
  s.set("restarts", c.restarts);
  s.set("jacobian_evals", c.jacobian_evals);
  return s;
}

}  // namespace shearjam::app
