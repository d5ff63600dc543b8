// shearjam run: validate the case, build the initial configuration, run the stress programme and
// write run.json, timeseries.tsv, snapshots and summary.json. A numerical failure writes
// failure.json and the last good configuration, and exits with status 3.
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>

#include "shearjam/app/CaseSchema.hpp"
#include "shearjam/app/Checkpoint.hpp"
#include "shearjam/app/CommandLine.hpp"
#include "shearjam/app/Commands.hpp"
#include "shearjam/app/ProgressReporter.hpp"
#include "shearjam/app/ResultJson.hpp"
#include "shearjam/app/RunMetadata.hpp"
#include "shearjam/app/RunRecorder.hpp"
#include "shearjam/app/RunSetup.hpp"
#include "shearjam/core/Errors.hpp"
#include "shearjam/io/AtomicFile.hpp"
#include "shearjam/io/CaseParser.hpp"
#include "shearjam/io/ConfigurationFile.hpp"
#include "shearjam/protocol/ShearProtocol.hpp"

namespace shearjam::app {
namespace {

const char* const kRunHelp =
    "usage: shearjam run [CASE.ini] [--set section.key=value ...] [--out DIR] [--quiet]\n"
    "       shearjam run --resume DIR [--quiet]\n"
    "Runs CASE.ini (or the embedded default case) and writes its results into DIR (default: out);\n"
    "--resume continues an interrupted run from DIR/checkpoint.json.\n"
    "(--abort-after-steps N: for tests, exit like a killed process after N steps.)\n";

io::Json stagesJson(const std::vector<StageResult>& stages) {
  io::Json a = io::Json::array();
  for (const StageResult& r : stages) a.push_back(stageResultJson(r));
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


// A run being prepared: fresh from a case, or resumed from a checkpoint.
struct PreparedRun {
  std::unique_ptr<io::Case> theCase;
  RunSetup setup;
  std::unique_ptr<StressControlledModel> model;
  ProtocolPosition start;
  std::vector<StageResult> finished;
  io::TsvTable rows{RunRecorder::timeSeriesColumns()};
};

PreparedRun prepareFresh(const CommandLine& cl, const std::filesystem::path& dir) {
  PreparedRun p;
  p.theCase = std::make_unique<io::Case>(loadCase(cl));  // every input error is raised here
  p.setup = setupFromCase(*p.theCase);
  p.setup.initial = makeInitialConfiguration(*p.theCase, p.setup.scene);  // reads a configuration file
  std::filesystem::create_directories(dir);
  p.model = std::make_unique<StressControlledModel>(p.setup.scene);
  p.start.state = p.model->makeState(p.setup.initial.position, p.setup.initial.angle, p.setup.initial.strain);
  p.start.stageStartStrain = p.setup.initial.strain;
  io::writeConfiguration(dir / "initial.conf", configurationOf(*p.model, p.start.state));
  return p;
}

PreparedRun prepareResume(const std::filesystem::path& dir) {
  PreparedRun p;
  if (!std::filesystem::exists(dir / "run.json"))
    throw InputError((dir / "run.json").string() + ": not a shearjam run folder (no run.json)");
  const io::Json run = io::readJsonFile(dir / "run.json", "run record");
  const std::string caseText =
      io::readJsonFields((dir / "run.json").string(), [&] { return run.at("case").get<std::string>(); });
  p.theCase = std::make_unique<io::Case>(io::parseCaseText(caseText, (dir / "run.json").string(), caseSchema()));
  p.setup = setupFromCase(*p.theCase);
  const io::ConfigurationData initial = io::readConfiguration(dir / "initial.conf");
  p.setup.scene.lx = initial.Lx;
  p.setup.scene.ly = initial.Ly;
  p.setup.scene.radius = initial.radius;
  const Checkpoint k = readCheckpoint(dir / "checkpoint.json");
  p.model = std::make_unique<StressControlledModel>(p.setup.scene);
  const Index n = static_cast<Index>(initial.radius.size());
  if (static_cast<Index>(k.position.state.size()) != 3 * n + 1)
    throw InputError((dir / "checkpoint.json").string() + ": particle count does not match initial.conf");
  std::vector<Vec2> x(n);
  std::vector<Real> angle(n);
  for (Index i = 0; i < n; ++i) {
    x[i] = {k.position.state[3 * i], k.position.state[3 * i + 1]};
    angle[i] = k.position.state[3 * i + 2];
  }
  p.start = k.position;
  p.start.state = p.model->makeState(x, angle, k.position.state.back());
  p.model->restoreSprings(k.springs, p.start.state);
  p.finished = k.finished;
  // Keep the time-series rows up to the checkpoint; later ones are recomputed.
  const io::TsvData old = io::readTsv(dir / "timeseries.tsv");
  const std::size_t timeColumn = old.columnIndex("time").value_or(0);
  for (const auto& row : old.rows)
    if (row[timeColumn] <= k.position.time) p.rows.addRow(row);
  return p;
}

}  // namespace

int runCommand(const std::vector<std::string>& args) {
  const CommandLine cl = parseCommandLine(args, {"--set", "--out", "--quiet", "--resume", "--abort-after-steps"});
  if (cl.help) {
    std::fputs(kRunHelp, stdout);
    return 0;
  }
  if (!cl.positional.empty()) throw InputError("run: unexpected argument '" + cl.positional[0] + "'");
  if (cl.resume && (cl.caseFile || !cl.overrides.empty() || cl.out))
    throw InputError("--resume DIR continues the run in DIR with its own case: give no case file, --set or --out");
  const auto wallStart = std::chrono::steady_clock::now();
  const std::filesystem::path dir = cl.resume ? *cl.resume : cl.out.value_or("out");
  PreparedRun p = cl.resume ? prepareResume(dir) : prepareFresh(cl, dir);
  RunSetup& setup = p.setup;
  StressControlledModel& model = *p.model;
  if (setup.positionTolerance > 0) model.tolerances().position = model.tolerances().angle = setup.positionTolerance;

  io::Json run = io::Json::object();
  run["case"] = p.theCase->toIni();
  run["case_source"] = std::filesystem::absolute(p.theCase->sourceName()).string();
  run["versions"] = versionsJson();
  run["seed"] = p.theCase->integer("system", "seed");
  run["host"] = hostName();
  run["particles"] = setup.scene.radius.size();
  run["box"] = io::Json::array({setup.scene.lx, setup.scene.ly});
  run["initial_max_overlap"] = setup.initial.maxOverlap;
  if (cl.resume) run["resumed_from_time"] = p.start.time;
  io::writeFileAtomically(dir / "run.json", io::dumpJson(run, 1));

  ShearProtocol protocol(model, setup.integrator, setup.plan);
  RunRecorder recorder(dir, model, setup.output.snapshotStrain);
  recorder.restoreTable(p.rows);
  protocol.addObserver(recorder);
  CheckpointWriter checkpoints(dir, protocol, model, recorder, setup.output.checkpointSeconds,
                               cl.abortAfterSteps.value_or(0));
  protocol.addObserver(checkpoints);
  ProgressReporter progress(setup.plan.maxStageStrain, static_cast<int>(setup.plan.stresses.size()));
  if (!cl.quiet) protocol.addObserver(progress);

  ProtocolResult result;
  try {
    result = protocol.resume(p.start, p.finished);
  } catch (const NumericalError& e) {    const ProtocolPosition& at = protocol.position();
    recorder.flush();
    io::writeConfiguration(dir / "last_good.conf", configurationOf(model, at.state));
    io::Json f = io::Json::object();
    f["error"] = e.what();
    f["time"] = at.time;
    f["strain"] = at.state[model.layout().strain()];
    f["stage"] = at.stage;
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
    f["worst_particle"] = worstParticle;
    f["worst_particle_speed"] = worst;
    f["last_good_configuration"] = "last_good.conf";
    // The stages finished before the failure are results: keep them (and a checkpoint to resume).
    f["finished_stages"] = stagesJson(protocol.finishedStages());
    checkpoints.write();
    io::writeFileAtomically(dir / "failure.json", io::dumpJson(f, 1));
    std::fprintf(stderr, "shearjam: numerical failure in stage %d at t = %g, strain %g: %s\n"
                         "  diagnostic in %s, last good state in %s\n",
                 at.stage, at.time, at.state[model.layout().strain()], e.what(), (dir / "failure.json").c_str(),
                 (dir / "last_good.conf").c_str());
    return 3;
  }
  checkpoints.write();
  io::writeConfiguration(dir / "final.conf", configurationOf(model, result.finalState));
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wallStart).count();
  io::Json summary = io::Json::object();
  summary["stages"] = stagesJson(result.stages);
  summary["solver"] = countersJson(result.counters, result.factorizations);
  summary["pair_list_builds"] = result.pairListBuilds;
  summary["wall_seconds"] = wall;
  summary["peak_rss_mb"] = peakRssMegabytes();
  io::writeFileAtomically(dir / "summary.json", io::dumpJson(summary, 1));
  run["wall_seconds"] = wall;
  run["solver"] = countersJson(result.counters, result.factorizations);
  io::writeFileAtomically(dir / "run.json", io::dumpJson(run, 1));
  if (!cl.quiet) std::fprintf(stderr, "results in %s (summary.json, timeseries.tsv, snapshots/)\n", dir.c_str());
  return 0;
}

}  // namespace shearjam::app
