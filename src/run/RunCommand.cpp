// shearjam run: validate the case, build the initial configuration, run the stress programme and
// write run.json, timeseries.tsv, snapshots and summary.json. What survives which fault is in
// README "Outputs"; in short:
//  - the run goes in segments of output.checkpoint_steps steps; after each one it writes a
//    checkpoint and goes on *from that checkpoint*, through the same code as --resume, so that a
//    run killed at any moment and resumed gives bitwise the files of one that never stopped;
//  - SIGINT, SIGTERM, SIGHUP and SIGXCPU stop it after the current step with a summary (exit
//    128 + the signal; StopSignals.hpp); a closed stdout or stderr does not stop it;
//  - a numerical failure writes failure.json and the last good configuration (exit 3).
#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <thread>

#include "shearjam/casefile/CaseParser.hpp"
#include "shearjam/core/Errors.hpp"
#include "shearjam/io/AtomicFile.hpp"
#include "shearjam/io/ConfigurationFile.hpp"
#include "shearjam/io/TextFile.hpp"
#include "shearjam/protocol/ShearProtocol.hpp"
#include "shearjam/protocol/ZminSampler.hpp"
#include "shearjam/run/CaseSchema.hpp"
#include "shearjam/run/Checkpoint.hpp"
#include "shearjam/run/CommandLine.hpp"
#include "shearjam/run/MemoryEstimate.hpp"
#include "shearjam/run/ProgressReporter.hpp"
#include "shearjam/run/ResultJson.hpp"
#include "shearjam/run/RunCommand.hpp"
#include "shearjam/run/RunFolder.hpp"
#include "shearjam/run/RunFolderLock.hpp"
#include "shearjam/run/RunMetadata.hpp"
#include "shearjam/run/RunRecorder.hpp"
#include "shearjam/run/RunSetup.hpp"
#include "shearjam/run/StageAnalysis.hpp"
#include "shearjam/run/StallWatch.hpp"
#include "shearjam/run/StopSignals.hpp"
#include "shearjam/run/TimeSeriesColumns.hpp"

namespace shearjam::app {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

const char* const kRunHelp =
    "usage: shearjam run [CASE.ini] [--set section.key=value ...] [--out DIR] [--overwrite] [--quiet]\n"
    "       shearjam run --resume DIR [--quiet]\n"
    "Runs CASE.ini (or the embedded default case) and writes its results into DIR (default: out).\n"
    "A folder that holds a run is refused unless --overwrite (which removes that run's files);\n"
    "--resume continues the run in DIR from DIR/checkpoint.json. Ctrl-C (SIGINT), SIGTERM, SIGHUP or\n"
    "SIGXCPU stop the run after the current step with a summary (a repeat within a second counts as\n"
    "the same request); a second SIGINT or SIGTERM later stops it at once. A closed stdout or stderr\n"
    "does not stop it.\n"
    "(--raise-after-steps N:SIGNAL, for tests: raise SIGNAL (INT, INTlate, TERM, TERMx2, HUP, XCPU, PIPE, KILL)\n"
    "after N steps.)\n";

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

// A run ready to integrate: fresh from a case, or resumed from a checkpoint.
struct PreparedRun {
  std::unique_ptr<io::Case> theCase;
  RunSetup setup;
  Checkpoint checkpoint;
  io::TsvTable rows{timeSeriesColumnNames()};
  io::Json run;  // run.json as written
  StallBounds stall;
  bool finished = false;
  std::unique_ptr<RunFolderLock> lock;  // held from before the folder is read or written to the end
};

// One line on stderr at the start and the end of a set-up phase that takes long (N from
// kSetupProgressParticles on), so that a large run does not look hung before its first step;
// nothing with --quiet.
constexpr long long kSetupProgressParticles = 2000;
class SetupProgress {
 public:
  SetupProgress(bool quiet, long long particles) : shown_(!quiet && particles >= kSetupProgressParticles), n_(particles) {}
  void begin(const char* what) const {
    if (!shown_) return;
    start_ = Clock::now();
    std::fprintf(stderr, "shearjam: %lld particles: %s ...\n", n_, what);
  }
  void end() const {
    if (shown_)
      std::fprintf(stderr, "shearjam: ... done in %.1f s\n", std::chrono::duration<double>(Clock::now() - start_).count());
  }

 private:
  bool shown_;
  long long n_;
  mutable Clock::time_point start_;
};

// What a checkpoint's text reads back as: the run goes on from exactly what --resume would see.
Checkpoint throughText(const std::string& text, const fs::path& file) { return checkpointFromText(text, file.string()); }

PreparedRun prepareFresh(const CommandLine& cl, const fs::path& dir) {
  PreparedRun p;
  p.theCase = std::make_unique<io::Case>(loadCase(cl));  // every case error is raised here
  // A run too large for this machine is refused before anything of its size is allocated (with a
  // configuration file, N is the file's: checked once it is read).
  const bool fromFile = !p.theCase->path("system", "configuration").empty();
  if (!fromFile) refuseBeyondMemory(p.theCase->integer("system", "particles"), "[system] particles");
  p.setup = setupFromCase(*p.theCase);
  p.stall = stallBoundsFromCase(*p.theCase);
  if (!cl.overwrite) refuseFolderWithARun(dir);
  const SetupProgress progress(cl.quiet, fromFile ? 0 : p.theCase->integer("system", "particles"));
  progress.begin(fromFile ? "reading the configuration file" : "placing the discs at random and relaxing them (FIRE)");
  p.setup.initial = makeInitialConfiguration(*p.theCase, p.setup.scene, !cl.caseFile);
  const InitialConfiguration& init = p.setup.initial;
  progress.end();
  refuseUnreachableTolerance(*p.theCase, p.setup);
  if (fromFile) refuseBeyondMemory(static_cast<long long>(init.position.size()), "[system] configuration");
  // Set the model up once here, so that a box too small for the pair list is refused before the
  // folder is touched.
  std::unique_ptr<StressControlledModel> model;
  std::vector<Real> y;
  const SetupProgress modelProgress(cl.quiet, static_cast<long long>(init.position.size()));
  modelProgress.begin("building the pair list and the resistance matrix's ordering");
  explainBoxTooSmall(*p.theCase, [&] {
    model = std::make_unique<StressControlledModel>(p.setup.scene);
    y = model->makeState(init.position, init.angle, init.strain);
  });
  modelProgress.end();
  for (const std::string& w : init.warnings) std::fprintf(stderr, "shearjam: warning: %s\n", w.c_str());

  // The input is accepted: only now the folder is made (or cleared), under its lock; whether it
  // holds a run is asked again under the lock, since another process may have started one.
  fs::create_directories(dir);
  p.lock = std::make_unique<RunFolderLock>(dir);
  if (!cl.overwrite) refuseFolderWithARun(dir);
  // --overwrite: the old run's files; otherwise what a start cut short left (files but no run.json).
  clearRunFiles(dir);
  const std::string initialText = io::formatConfiguration(configurationOf(*model, y));
  io::writeFileAtomically(dir / "initial.conf", initialText);
  const std::string caseText = p.theCase->toIni();
  const std::string hash = runHash(caseText, initialText);

  io::Json& run = p.run;
  run = io::Json::object();
  run["case"] = caseText;
  run["case_source"] = cl.caseFile ? fs::absolute(*cl.caseFile).string() : p.theCase->sourceName();
  run["run_hash"] = hash;
  run["versions"] = versionsJson();
  run["host"] = hostName();
  // What the run used, which with a configuration file is the file's, not the case's.
  run["particles"] = p.setup.scene.radius.size();
  run["area_fraction"] = init.areaFraction;
  run["size_ratio"] = init.sizeRatio;
  run["box"] = io::Json::array({p.setup.scene.lx, p.setup.scene.ly});
  run["initial_max_overlap"] = init.maxOverlap;
  run["initial_state"] = init.state;
  run["initial_min_gap"] = init.minGap;
  if (init.file.empty())
    run["seed"] = p.theCase->integer("system", "seed");
  else
    run["configuration_file"] = fs::absolute(init.file).string();

  // The checkpoint of the initial state: a run killed before its first periodic checkpoint resumes too.
  Checkpoint& k = p.checkpoint;
  k.position.state.assign(y.begin(), y.begin() + 3 * model->layout().particles);
  k.position.state.push_back(y[model->layout().strain()]);
  k.position.stageStartStrain = init.strain;
  k.recorder.nextSnapshotStrain = p.setup.output.snapshotStrain;
  k.runHash = hash;
  const std::string text = checkpointText(k);
  io::writeFileAtomically(dir / "checkpoint.json", text);
  k = throughText(text, dir / "checkpoint.json");
  // Last of the first files: a folder with run.json has everything a resume needs, one without it
  // holds no run yet (a kill or a full disk before this point) and `run` starts it afresh.
  io::writeFileAtomically(dir / "run.json", io::dumpJson(run, 1));
  return p;
}

PreparedRun prepareResume(const fs::path& dir) {
  PreparedRun p;
  const fs::path runFile = dir / "run.json";
  if (!fs::exists(runFile)) {
    if (!runFilesIn(dir).empty())
      throw InputError(dir.string() + ": not a shearjam run folder (no run.json): the files of a run whose start was "
                       "cut short; start it again with shearjam run (no --overwrite needed)");
    throw InputError(runFile.string() + ": not a shearjam run folder (no run.json)");
  }
  p.lock = std::make_unique<RunFolderLock>(dir);
  removeStaleTemporaries(dir);  // of writes cut short by a kill; no other process writes here now
  p.run = io::readJsonFile(runFile, "run record");
  const auto [caseText, recordedHash] = io::readJsonFields(runFile.string(), [&] {
    return std::pair{p.run.at("case").get<std::string>(), p.run.at("run_hash").get<std::string>()};
  });
  p.theCase = std::make_unique<io::Case>(io::parseCaseText(caseText, runFile.string(), caseSchema()));
  p.setup = setupFromCase(*p.theCase);
  p.stall = stallBoundsFromCase(*p.theCase);
  const std::string initialText = io::readTextFile(dir / "initial.conf", "initial configuration");
  const io::ConfigurationData initial = io::parseConfiguration(initialText, (dir / "initial.conf").string());
  p.setup.scene.lx = initial.Lx;
  p.setup.scene.ly = initial.Ly;
  p.setup.scene.radius = initial.radius;
  const std::string hash = runHash(caseText, initialText);
  if (hash != recordedHash)
    throw InputError(runFile.string() + ": its case or initial.conf changed since the run started (run hash " + hash +
                     ", recorded " + recordedHash + ")");
  const fs::path checkpointFile = dir / "checkpoint.json";
  p.checkpoint = readCheckpoint(checkpointFile);
  checkCheckpointFits(p.checkpoint, checkpointFile.string(), hash, p.setup.plan.stresses.size(),
                      initial.radius.size());
  // Everything the run goes on from is checked before any work: the springs against the
  // contacts of the checkpoint's configuration, and the files the checkpoint vouches for.
  {
    StressControlledModel model(p.setup.scene);
    checkSpringsFitContacts(p.checkpoint, checkpointFile.string(), model);
  }
  const std::string rows = checkVouchedFiles(p.checkpoint, checkpointFile.string(), dir);
  p.finished = p.checkpoint.position.stage == static_cast<int>(p.setup.plan.stresses.size());
  if (p.finished) return p;
  // The time series up to the checkpoint; later rows are written again. A run killed before its
  // first periodic checkpoint may have written none.
  if (p.checkpoint.recorder.timeseriesRows == 0) return p;
  const io::TsvData old = io::parseTsv(rows, (dir / "timeseries.tsv").string());
  if (old.names != timeSeriesColumnNames())
    throw InputError((dir / "timeseries.tsv").string() + ": not the columns this shearjam writes");
  for (const auto& row : old.rows) p.rows.addRow(row);
  return p;
}

// For the fault tests: raise a signal after a given number of steps of the whole run.
class RaiseAfterSteps final : public ProtocolObserver {
 public:
  RaiseAfterSteps(const ShearProtocol& protocol, const std::string& spec) : protocol_(protocol) {
    const std::size_t colon = spec.find(':');
    const std::string name = colon == std::string::npos ? "KILL" : spec.substr(colon + 1);
    try {
      steps_ = std::stol(spec.substr(0, colon));
    } catch (const std::exception&) {
      throw InputError("--raise-after-steps: expected N:SIGNAL, got '" + spec + "'");
    }
    const std::pair<const char*, int> names[] = {{"INT", SIGINT},   {"TERM", SIGTERM}, {"KILL", SIGKILL},
                                                 {"HUP", SIGHUP},   {"XCPU", SIGXCPU}, {"PIPE", SIGPIPE},
                                                 {"TERMx2", SIGTERM}, {"INTlate", SIGINT}};
    for (const auto& [n, s] : names)
      if (name == n) signal_ = s;
    twice_ = name == "TERMx2";
    late_ = name == "INTlate";
    if (signal_ == 0 || steps_ <= 0)
      throw InputError("--raise-after-steps: expected N:INT|INTlate|TERM|TERMx2|HUP|XCPU|PIPE|KILL, got '" + spec + "'");
  }
  void onStep(int, Real, Real, Real, long, const StageWork&) override {
    if (protocol_.position().steps != steps_) return;
    std::raise(signal_);
    if (twice_) std::raise(signal_);  // a repeat at once, as GNU timeout sends one to the group too
    if (late_) {  // a second Ctrl-C after the repeat window (StopSignals.hpp): it must end the run at once
      std::this_thread::sleep_for(std::chrono::milliseconds(1200));
      std::raise(signal_);
    }
  }

 private:
  const ShearProtocol& protocol_;
  long steps_ = 0;
  int signal_ = 0;
  bool twice_ = false;
  bool late_ = false;
};

// The stages with Z_min over the sampler's fixed strain interval.
io::Json withZmin(io::Json stages, const ZminSampler& zmin) {
  for (std::size_t s = 0; s < stages.size(); ++s)
    addZminSamples(stages[s], zmin.stage(static_cast<int>(s)), zmin.interval());
  return stages;
}

io::Json summaryJson(const ProtocolResult& result, const ZminSampler& zmin, double wall, const fs::path& dir) {
  io::Json summary = io::Json::object();
  if (result.status == ProtocolStatus::Stopped) summary["interrupted"] = true;
  summary["stages"] = summaryStagesJson(result.stages, dir, &zmin);  // with Z_min and the stage analysis
  summary["solver"] = countersJson(result.counters, result.factorizations);
  summary["pair_list_builds"] = result.pairListBuilds;
  summary["wall_seconds"] = wall;
  summary["peak_rss_mb"] = peakRssMegabytes();
  return summary;
}

int reportFailure(const fs::path& dir, const NumericalError& e, ShearProtocol& protocol,
                  StressControlledModel& model, RunRecorder& recorder, const ZminSampler& zmin) {
  const ProtocolPosition& at = protocol.position();
  recorder.flush();
  io::writeConfiguration(dir / "last_good.conf", configurationOf(model, at.state));
  io::Json f = io::Json::object();
  f["error"] = e.what();
  f["time"] = at.time;
  f["strain"] = at.state[model.layout().strain()];
  f["stage"] = at.stage;
  f["step"] = at.steps;
  if (const auto* stall = dynamic_cast<const StallError*>(&e)) {
    f["stalled"] = true;
    f["step_size"] = stall->stepSize();
    if (!stall->limitedBy().empty()) f["limited_by"] = stall->limitedBy();
  }
  try {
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
  } catch (const NumericalError& again) {
    // The last accepted state itself cannot be evaluated: say so instead of a fastest particle.
    f["evaluation_at_last_good_state"] = again.what();
  }
  f["last_good_configuration"] = "last_good.conf";
  // The stages finished before the failure are results; checkpoint.json (the last periodic one)
  // is left as it is, so --resume repeats the run from there.
  f["finished_stages"] = withZmin(stagesJson(protocol.finishedStages()), zmin);
  io::writeFileAtomically(dir / "failure.json", io::dumpJson(f, 1));
  std::fprintf(stderr, "shearjam: numerical failure in stage %d at t = %g, strain %g: %s\n"
                       "  diagnostic in %s, last good state in %s\n",
               at.stage, at.time, at.state[model.layout().strain()], e.what(), (dir / "failure.json").c_str(),
               (dir / "last_good.conf").c_str());
  return 3;
}

int execute(PreparedRun& p, const fs::path& dir, const CommandLine& cl) {
  const RunSetup& setup = p.setup;
  StopSignals signals;
  ProgressReporter progress(setup.plan.maxStageStrain, static_cast<int>(setup.plan.stresses.size()));
  Checkpoint k = p.checkpoint;
  io::TsvTable rows = p.rows;
  auto segmentStart = Clock::now();
  const auto elapsed = [&] { return k.wallSeconds + std::chrono::duration<double>(Clock::now() - segmentStart).count(); };
  // One watch for all segments: its window runs on across the checkpoint restarts.
  StallWatch stall(p.stall, k.position);
  while (true) {
    StressControlledModel model(setup.scene);
    model.toleranceScales() = setup.tolerances;
    const ProtocolPosition start = restoreModel(model, k);
    ShearProtocol protocol(model, setup.integrator, setup.plan);
    protocol.setPauses(setup.output.checkpointSteps, [] { return StopSignals::received() != 0; });
    RunRecorder recorder(dir, model, setup.output.snapshotStrain, k.recorder);
    recorder.restoreTable(rows);
    protocol.addObserver(recorder);
    ZminSampler zmin(currentZOf(model, protocol), setup.output.zminStrainInterval, k.zmin);
    protocol.addObserver(zmin);  // before the progress reporter, which prints its Z_min
    progress.setZminSampler(&zmin);
    protocol.addObserver(stall);
    stall.describeLimitWith([&protocol] { return protocol.largestLocalError(); });
    std::optional<RaiseAfterSteps> raise;
    if (cl.raiseAfterSteps) protocol.addObserver(raise.emplace(protocol, *cl.raiseAfterSteps));
    if (!cl.quiet) protocol.addObserver(progress);

    ProtocolResult result;
    try {
      result = protocol.resume(start, k.finished);
    } catch (const NumericalError& e) {
      return reportFailure(dir, e, protocol, model, recorder, zmin);
    }
    const double wall = elapsed();
    if (result.status == ProtocolStatus::Paused) {
      recorder.flush();  // first, so that the rows the checkpoint counts are on disk
      const std::string text = checkpointText(captureCheckpoint(protocol, model, recorder, zmin, wall, k.runHash));
      io::writeFileAtomically(dir / "checkpoint.json", text);
      k = throughText(text, dir / "checkpoint.json");
      rows = recorder.table();
      segmentStart = Clock::now();
      continue;
    }
    if (result.status == ProtocolStatus::Stopped) {
      // checkpoint.json stays the last periodic one: resuming from a point where the uninterrupted
      // run did not restart would not reproduce it.
      recorder.flush();
      io::writeFileAtomically(dir / "summary.json", io::dumpJson(summaryJson(result, zmin, wall, dir), 1));
      const int signal = StopSignals::received();
      const ProtocolPosition& at = protocol.position();
      std::fprintf(stderr,
                   "shearjam: stopped by %s in stage %d at t = %g (step %ld); summary.json marks it interrupted; "
                   "shearjam run --resume %s continues from step %ld\n",
                   stopSignalName(signal), at.stage, at.time, at.steps, dir.c_str(), k.position.steps);
      return exitStatusFor(signal);
    }
    io::writeConfiguration(dir / "final.conf", configurationOf(model, result.finalState));
    io::writeFileAtomically(dir / "summary.json", io::dumpJson(summaryJson(result, zmin, wall, dir), 1));
    p.run["wall_seconds"] = wall;
    p.run["solver"] = countersJson(result.counters, result.factorizations);
    io::writeFileAtomically(dir / "run.json", io::dumpJson(p.run, 1));
    // Last: a finished checkpoint means that every result above is written.
    io::writeFileAtomically(dir / "checkpoint.json",
                            checkpointText(captureCheckpoint(protocol, model, recorder, zmin, wall, k.runHash)));
    if (!cl.quiet) std::fprintf(stderr, "results in %s (summary.json, timeseries.tsv, snapshots/)\n", dir.c_str());
    return 0;
  }
}

}  // namespace

int runCommand(const std::vector<std::string>& args) {
  const CommandLine cl =
      parseCommandLine(args, {"--set", "--out", "--quiet", "--resume", "--overwrite", "--raise-after-steps"});
  if (cl.help) {
    std::fputs(kRunHelp, stdout);
    return 0;
  }
  if (!cl.positional.empty()) throw InputError("run: unexpected argument '" + cl.positional[0] + "'");
  if (cl.resume && (cl.caseFile || !cl.overrides.empty() || cl.out || cl.overwrite))
    throw InputError("--resume DIR continues the run in DIR with its own case: give no case file, --set, --out or --overwrite");
  const fs::path dir = cl.resume ? *cl.resume : cl.out.value_or("out");
  PreparedRun p = cl.resume ? prepareResume(dir) : prepareFresh(cl, dir);
  if (p.finished) {
    std::fprintf(stderr, "shearjam: the run in %s is finished (summary.json): nothing to resume, nothing changed\n",
                 dir.c_str());
    return 0;
  }
  return execute(p, dir, cl);
}

}  // namespace shearjam::app
