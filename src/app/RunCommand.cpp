// shearjam run: validate the case, build the initial configuration, run the stress programme and
// write run.json, timeseries.tsv, snapshots and summary.json. A numerical failure writes
// failure.json and the last good configuration, and exits with status 3.
#include <chrono>
#include <cstdio>
#include <filesystem>

#include "shearjam/app/CommandLine.hpp"
#include "shearjam/app/Commands.hpp"
#include "shearjam/app/ProgressReporter.hpp"
#include "shearjam/app/RunMetadata.hpp"
#include "shearjam/app/RunRecorder.hpp"
#include "shearjam/app/RunSetup.hpp"
#include "shearjam/core/Errors.hpp"
#include "shearjam/io/AtomicFile.hpp"
#include "shearjam/io/ConfigurationFile.hpp"
#include "shearjam/protocol/ShearProtocol.hpp"

namespace shearjam::app {
namespace {

const char* const kRunHelp =
    "usage: shearjam run [CASE.ini] [--set section.key=value ...] [--out DIR] [--quiet]\n"
    "Runs CASE.ini (or the embedded default case) and writes its results into DIR (default: out).\n";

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

io::JsonValue stagesJson(const std::vector<StageResult>& stages) {
  io::JsonValue a = io::JsonValue::array();
  for (const StageResult& r : stages) {
    io::JsonValue s = io::JsonValue::object();
    s.set("stress", r.stress);
    s.set("jammed", r.jammed());
    s.set("end", r.jammed() ? "jammed" : (r.end == StageEnd::StrainLimit ? "strain_limit" : "time_limit"));
    s.set("strain", r.strain);
    s.set("time", r.time);
    s.set("duration", r.duration);
    s.set("Z", r.Z);
    s.set("Z_min", r.Zmin);
    s.set("sigma_xy_over_P", r.sigmaXYoverP);
    s.set("rattlers", r.rattlers);
    s.set("max_overlap", r.maxOverlap);
    s.set("steps", r.steps);
    a.append(s);
  }
  return a;
}

io::ConfigurationData configurationOf(const StressControlledModel& model, const std::vector<Real>& y) {
  io::ConfigurationData d;
  d.Lx = model.box().lx();
  d.Ly = model.box().ly();
  const StateLayout& L = model.layout();
  d.strain = y[L.strain()];
  d.radius = model.scene().radius;
  for (Index i = 0; i < L.particles; ++i) {
    d.position.push_back(model.box().wrap({y[L.x(i)], y[L.y(i)]}, d.strain));
    d.angle.push_back(y[L.angle(i)]);
  }
  return d;
}

}  // namespace

int runCommand(const std::vector<std::string>& args) {
  const CommandLine cl = parseCommandLine(args, {"--set", "--out", "--quiet", "--resume"});
  if (cl.help) {
    std::fputs(kRunHelp, stdout);
    return 0;
  }
  if (cl.resume) throw InputError("--resume: resuming from a checkpoint is not implemented yet");
  if (!cl.positional.empty()) throw InputError("run: unexpected argument '" + cl.positional[0] + "'");
  const auto wallStart = std::chrono::steady_clock::now();
  const io::Case theCase = loadCase(cl);  // every input error is raised here, before any work
  RunSetup setup = setupFromCase(theCase);
  const std::filesystem::path dir = cl.out.value_or("out");
  std::filesystem::create_directories(dir);

  setup.initial = makeInitialConfiguration(theCase, setup.scene);
  StressControlledModel model(setup.scene);
  if (setup.positionTolerance > 0) model.tolerances().position = model.tolerances().angle = setup.positionTolerance;
  const std::vector<Real> y0 = model.makeState(setup.initial.position, setup.initial.angle, setup.initial.strain);
  io::writeConfiguration(dir / "initial.conf", configurationOf(model, y0));

  io::JsonValue run = io::JsonValue::object();
  run.set("case", theCase.toIni());
  run.set("case_source", theCase.sourceName());
  run.set("versions", versionsJson());
  run.set("seed", static_cast<double>(theCase.integer("system", "seed")));
  run.set("host", hostName());
  run.set("particles", static_cast<double>(setup.scene.radius.size()));
  run.set("box", io::JsonValue::array());
  run.set("initial_max_overlap", setup.initial.maxOverlap);
  io::writeFileAtomically(dir / "run.json", run.dump(1));

  ShearProtocol protocol(model, setup.integrator, setup.plan);
  RunRecorder recorder(dir, model, setup.output.snapshotStrain);
  protocol.addObserver(recorder);
  ProgressReporter progress(setup.plan.maxStageStrain, static_cast<int>(setup.plan.stresses.size()));
  if (!cl.quiet) protocol.addObserver(progress);

  ProtocolResult result;
  try {
    result = protocol.run(y0);
  } catch (const NumericalError& e) {
    const ProtocolPosition& at = protocol.position();
    recorder.flush();
    io::writeConfiguration(dir / "last_good.conf", configurationOf(model, at.state));
    io::JsonValue f = io::JsonValue::object();
    f.set("error", e.what());
    f.set("time", at.time);
    f.set("strain", at.state[model.layout().strain()]);
    f.set("stage", at.stage);
    const Evaluation& ev = model.evaluate(at.state.data());
    Real worst = 0;
    Index worstParticle = 0;
    for (Index i = 0; i < model.layout().particles; ++i) {
      const Real v = std::hypot(ev.velocity(3 * i), ev.velocity(3 * i + 1));
      if (v > worst) {
        worst = v;
        worstParticle = i;
      }
    }
    f.set("worst_particle", static_cast<double>(worstParticle));
    f.set("worst_particle_speed", worst);
    f.set("last_good_configuration", "last_good.conf");
    io::writeFileAtomically(dir / "failure.json", f.dump(1));
    std::fprintf(stderr, "shearjam: numerical failure in stage %d at t = %g, strain %g: %s\n"
                         "  diagnostic in %s, last good state in %s\n",
                 at.stage, at.time, at.state[model.layout().strain()], e.what(), (dir / "failure.json").c_str(),
                 (dir / "last_good.conf").c_str());
    return 3;
  }
  recorder.flush();
  io::writeConfiguration(dir / "final.conf", configurationOf(model, result.finalState));
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wallStart).count();
  io::JsonValue summary = io::JsonValue::object();
  summary.set("stages", stagesJson(result.stages));
  summary.set("solver", countersJson(result.counters, result.factorizations));
  summary.set("pair_list_builds", result.pairListBuilds);
  summary.set("wall_seconds", wall);
  summary.set("peak_rss_mb", peakRssMegabytes());
  io::writeFileAtomically(dir / "summary.json", summary.dump(1));
  run.set("wall_seconds", wall);
  run.set("solver", countersJson(result.counters, result.factorizations));
  io::writeFileAtomically(dir / "run.json", run.dump(1));
  if (!cl.quiet) std::fprintf(stderr, "results in %s (summary.json, timeseries.tsv, snapshots/)\n", dir.c_str());
  return 0;
}

}  // namespace shearjam::app
