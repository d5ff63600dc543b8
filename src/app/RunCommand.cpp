// shearjam run: validate the case, build the initial configuration, run the stress programme and
// write run.json, timeseries.tsv, snapshots and summary.json. A numerical failure writes
// failure.json and the last good configuration, and exits with status 3.
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>

#include "shearjam/app/CaseSchema.hpp"
#include "shearjam/app/Checkpoint.hpp"
#include "shearjam/app/CommandLine.hpp"
#include "shearjam/app/Commands.hpp"
#include "shearjam/app/ProgressReporter.hpp"
#include "shearjam/app/ResultJson.hpp"
#include "shearjam/app/RunMetadata.hpp"
#include "shearjam/app/RunRecorder.hpp"
#include "shearjam/app/RunSetup.hpp"
#include "shearjam/app/StageAnalysis.hpp"
#include "shearjam/core/Errors.hpp"
#include "shearjam/io/AtomicFile.hpp"
#include "shearjam/io/CaseParser.hpp"
#include "shearjam/io/ConfigurationFile.hpp"
#include "shearjam/io/TextFile.hpp"
#include "shearjam/protocol/ShearProtocol.hpp"

namespace shearjam::app {
namespace {

const char* const kRunHelp =
    "usage: shearjam run [CASE.ini] [--set section.key=value ...] [--out DIR] [--quiet]\n"
    "       shearjam run --resume DIR [--quiet]\n"
    "Runs CASE.ini (or the embedded default case) and writes its results into DIR (default: out);\n"
    "--resume continues an interrupted run from DIR/checkpoint.json.\n"
    "(--abort-after-steps N: for tests, exit like a killed process after N steps.)\n";

io::JsonValue stagesJson(const std::vector<StageResult>& stages) {
  io::JsonValue a = io::JsonValue::array();
  for (const StageResult& r : stages) a.append(stageResultJson(r));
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
  std::ifstream in(dir / "run.json");
  if (!in) throw InputError((dir / "run.json").string() + ": not a shearjam run folder (no run.json)");
  std::stringstream ss;
  ss << in.rdbuf();
  const io::JsonValue run = io::parseJson(ss.str(), (dir / "run.json").string());
  p.theCase = std::make_unique<io::Case>(
      io::parseCaseText(run.at("case").asString(), (dir / "run.json").string(), caseSchema()));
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
  model.toleranceScales() = setup.tolerances;

  io::JsonValue run = io::JsonValue::object();
  run.set("case", p.theCase->toIni());
  // A case file by its absolute path; the embedded default case by its name alone.
  const std::string source = p.theCase->sourceName();
  run.set("case_source", std::filesystem::exists(source) ? std::filesystem::absolute(source).string() : source);
  run.set("versions", versionsJson());
  run.set("seed", static_cast<double>(p.theCase->integer("system", "seed")));
  run.set("host", hostName());
  run.set("particles", static_cast<double>(setup.scene.radius.size()));
  io::JsonValue box = io::JsonValue::array();
  box.append(setup.scene.lx);
  box.append(setup.scene.ly);
  run.set("box", box);
  run.set("initial_max_overlap", setup.initial.maxOverlap);
  run.set("initial_state", setup.initial.state);
  run.set("initial_min_gap", setup.initial.minGap);
  if (cl.resume) {  // the initial state is the one the interrupted run recorded
    const io::JsonValue before = io::parseJson(io::readTextFile(dir / "run.json", "run record"), (dir / "run.json").string());
    for (const char* key : {"initial_max_overlap", "initial_state", "initial_min_gap"})
      if (const io::JsonValue* v = before.find(key)) run.set(key, *v);
  }
  if (cl.resume) run.set("resumed_from_time", p.start.time);
  io::writeFileAtomically(dir / "run.json", run.dump(1));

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
    // The stages finished before the failure are results: keep them (and a checkpoint to resume).
    f.set("finished_stages", stagesJson(protocol.finishedStages()));
    checkpoints.write();
    io::writeFileAtomically(dir / "failure.json", f.dump(1));
    std::fprintf(stderr, "shearjam: numerical failure in stage %d at t = %g, strain %g: %s\n"
                         "  diagnostic in %s, last good state in %s\n",
                 at.stage, at.time, at.state[model.layout().strain()], e.what(), (dir / "failure.json").c_str(),
                 (dir / "last_good.conf").c_str());
    return 3;
  }
  checkpoints.write();
  io::writeConfiguration(dir / "final.conf", configurationOf(model, result.finalState));
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wallStart).count();
  io::JsonValue summary = io::JsonValue::object();
  summary.set("stages", summaryStagesJson(result.stages, dir));  // with the stage analysis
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
