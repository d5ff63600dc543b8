#include "shearjam/app/Checkpoint.hpp"

#include <cmath>

#include "shearjam/app/ResultJson.hpp"
#include "shearjam/app/RunRecorder.hpp"
#include "shearjam/core/Errors.hpp"

namespace shearjam::app {
namespace {

constexpr const char* kFormat = "shearjam checkpoint";

[[noreturn]] void refuse(std::string_view source, const std::string& why) {
  throw InputError(std::string(source) + ": " + why);
}

double finite(const io::Json& c, const char* key, std::string_view source) {
  const double v = c.at(key).get<double>();
  if (!std::isfinite(v)) refuse(source, std::string("\"") + key + "\" is not a finite number");
  return v;
}

long count(const io::Json& c, const char* key, std::string_view source) {
  const long v = c.at(key).get<long>();
  if (v < 0) refuse(source, std::string("\"") + key + "\" is negative");
  return v;
}

}  // namespace

Checkpoint captureCheckpoint(const ShearProtocol& protocol, const StressControlledModel& model,
                             const RunRecorder& recorder, const ZminSampler& zmin, double wallSeconds,
                             std::string runHash) {
  Checkpoint k;
  k.position = protocol.position();
  k.position.priorCounters = protocol.counters();
  k.position.priorFactorizations = protocol.factorizations();
  k.position.priorPairListBuilds = protocol.pairListBuilds();
  const StageWork work = protocol.work();
  k.position.priorResistanceFactorizations = work.resistanceFactorizations;
  k.position.priorContactEvents = work.contacts;
  k.position.priorSlipSwitches = work.slipSwitches;
  const StateLayout& L = model.layout();
  k.springs = model.springRecords(k.position.state.data());
  // Only the particles and the strain: the spring block is re-laid out on restore.
  const Real strain = k.position.state[L.strain()];
  k.position.state.resize(3 * L.particles);
  k.position.state.push_back(strain);
  k.finished = protocol.finishedStages();
  k.recorder = recorder.position();
  k.zmin = zmin.position();
  k.wallSeconds = wallSeconds;
  k.runHash = std::move(runHash);
  return k;
}

io::Json checkpointJson(const Checkpoint& k) {
  const ProtocolPosition& p = k.position;
  io::Json c = io::Json::object();
  c["format"] = kFormat;
  c["version"] = kCheckpointVersion;
  c["run_hash"] = k.runHash;
  c["stage"] = p.stage;
  c["time"] = p.time;
  c["stage_start_strain"] = p.stageStartStrain;
  c["stage_start_time"] = p.stageStartTime;
  c["Z_min"] = p.Zmin;
  c["stage_started"] = p.stageStarted;
  c["stage_steps"] = p.stageSteps;
  c["steps"] = p.steps;
  c["last_sample_strain"] = p.lastSampleStrain;
  c["steps_since_sample"] = p.stepsSinceSample;
  c["jam_confirmation"] = {{"pending", p.jam.pending}, {"start", p.jam.start}, {"steps", p.jam.steps},
                           {"unconfirmed", p.jam.unconfirmed}};
  c["particles"] = std::vector<Real>(p.state.begin(), p.state.end() - 1);
  c["strain"] = p.state.back();
  io::Json springs = io::Json::array();
  for (const auto& r : k.springs)
    springs.push_back(io::Json::array({r.pair.i, r.pair.j, r.value, r.mode == SpringMode::Slide ? 1 : 0}));
  c["springs"] = std::move(springs);
  io::Json stages = io::Json::array();
  for (const StageResult& r : k.finished) stages.push_back(stageResultJson(r));
  c["finished_stages"] = std::move(stages);
  c["solver"] = countersJson(p.priorCounters, p.priorFactorizations);
  c["pair_list_builds"] = p.priorPairListBuilds;
  StageWork before;
  before.resistanceFactorizations = p.priorResistanceFactorizations;
  before.contacts = p.priorContactEvents;
  before.slipSwitches = p.priorSlipSwitches;
  c["events_before"] = stageWorkJson(before);
  c["stage_start_work"] = stageWorkJson(p.stageStartWork);
  c["wall_seconds"] = k.wallSeconds;
  c["recorder"] = {{"timeseries_rows", k.recorder.timeseriesRows},
                   {"snapshots", k.recorder.snapshots},
                   {"next_snapshot_strain", k.recorder.nextSnapshotStrain}};
  const auto stageJson = [](const ZminStage& z) { return io::Json::array({z.Zmin, z.samples}); };
  io::Json zFinished = io::Json::array();
  for (const ZminStage& z : k.zmin.finished) zFinished.push_back(stageJson(z));
  c["zmin_sampler"] = {{"stage", k.zmin.stage},
                       {"next_multiple", k.zmin.nextMultiple},
                       {"running", stageJson(k.zmin.running)},
                       {"finished", std::move(zFinished)}};
  return c;
}

Checkpoint checkpointFromJson(const io::Json& c, std::string_view source) {
  return io::readJsonFields(source, [&] {
    if (!c.is_object() || !c.contains("format") || c.at("format") != kFormat)
      refuse(source, "not a shearjam checkpoint (no \"format\": \"shearjam checkpoint\")");
    const int version = c.at("version").get<int>();
    if (version != kCheckpointVersion)
      refuse(source, "checkpoint format version " + std::to_string(version) + ", this shearjam reads version " +
                         std::to_string(kCheckpointVersion) + " only: rerun the case");
    Checkpoint k;
    k.runHash = c.at("run_hash").get<std::string>();
    ProtocolPosition& p = k.position;
    p.stage = c.at("stage").get<int>();
    p.time = finite(c, "time", source);
    p.stageStartStrain = finite(c, "stage_start_strain", source);
    p.stageStartTime = finite(c, "stage_start_time", source);
    p.Zmin = finite(c, "Z_min", source);
    p.stageStarted = c.at("stage_started").get<bool>();
    p.stageSteps = count(c, "stage_steps", source);
    p.steps = count(c, "steps", source);
    p.lastSampleStrain = finite(c, "last_sample_strain", source);
    p.stepsSinceSample = static_cast<int>(count(c, "steps_since_sample", source));
    const io::Json& jam = c.at("jam_confirmation");
    p.jam.pending = jam.at("pending").get<bool>();
    p.jam.start = finite(jam, "start", source);
    p.jam.steps = static_cast<int>(count(jam, "steps", source));
    p.jam.unconfirmed = count(jam, "unconfirmed", source);
    p.state = c.at("particles").get<std::vector<Real>>();
    p.state.push_back(c.at("strain").get<double>());
    for (Real v : p.state)
      if (!std::isfinite(v)) refuse(source, "the state holds a value that is not finite");
    for (const io::Json& s : c.at("springs")) {
      const int mode = s.at(3).get<int>();
      k.springs.push_back({{s.at(0).get<int>(), s.at(1).get<int>()},
                           s.at(2).get<double>(),
                           mode != 0 ? SpringMode::Slide : SpringMode::Stick});
      if (!std::isfinite(k.springs.back().value) || (mode != 0 && mode != 1))
        refuse(source, "a spring is not [i, j, finite value, 0 or 1]");
    }
    for (const io::Json& s : c.at("finished_stages")) k.finished.push_back(stageResultFromJson(s));
    const io::Json& solver = c.at("solver");
    p.priorCounters = countersFromJson(solver);
    p.priorFactorizations = count(solver, "factorizations", source);
    p.priorPairListBuilds = count(c, "pair_list_builds", source);
    const StageWork before = stageWorkFromJson(c.at("events_before"));
    p.priorResistanceFactorizations = before.resistanceFactorizations;
    p.priorContactEvents = before.contacts;
    p.priorSlipSwitches = before.slipSwitches;
    p.stageStartWork = stageWorkFromJson(c.at("stage_start_work"));
    k.wallSeconds = finite(c, "wall_seconds", source);
    const io::Json& r = c.at("recorder");
    k.recorder.timeseriesRows = static_cast<std::size_t>(count(r, "timeseries_rows", source));
    k.recorder.snapshots = static_cast<int>(count(r, "snapshots", source));
    k.recorder.nextSnapshotStrain = finite(r, "next_snapshot_strain", source);
    const io::Json& z = c.at("zmin_sampler");
    const auto stageFrom = [&](const io::Json& a) {
      const ZminStage s{a.at(0).get<double>(), a.at(1).get<long>()};
      if (!std::isfinite(s.Zmin) || s.samples < 0)
        refuse(source, "a Z_min sample set is not [finite Z_min, samples >= 0]");
      return s;
    };
    k.zmin.stage = z.at("stage").get<int>();
    k.zmin.nextMultiple = count(z, "next_multiple", source);
    if (k.zmin.nextMultiple > 1'000'000'000'000'000L) refuse(source, "\"next_multiple\" is out of range");
    k.zmin.running = stageFrom(z.at("running"));
    for (const io::Json& a : z.at("finished")) k.zmin.finished.push_back(stageFrom(a));
    return k;
  });
}

Checkpoint readCheckpoint(const std::filesystem::path& file) {
  return checkpointFromJson(io::readJsonFile(file, "checkpoint"), file.string());
}

void checkCheckpointFits(const Checkpoint& k, std::string_view source, const std::string& runHash,
                         std::size_t stages, std::size_t particles) {
  if (k.runHash != runHash)
    refuse(source, "belongs to another run: its run hash " + k.runHash + " is not " + runHash +
                       " of run.json's case and initial.conf");
  if (k.position.stage < 0 || static_cast<std::size_t>(k.position.stage) > stages)
    refuse(source, "stage " + std::to_string(k.position.stage) + " is not in [0, " + std::to_string(stages) + "]");
  if (k.finished.size() != static_cast<std::size_t>(k.position.stage))
    refuse(source, std::to_string(k.finished.size()) + " finished stages before stage " +
                       std::to_string(k.position.stage));
  if (k.zmin.finished.size() != k.finished.size())
    refuse(source, std::to_string(k.zmin.finished.size()) + " finished Z_min sample sets for " +
                       std::to_string(k.finished.size()) + " finished stages");
  if (k.position.state.size() != 3 * particles + 1)
    refuse(source, std::to_string(k.position.state.size() - 1) + " particle values, expected 3 N = " +
                       std::to_string(3 * particles) + " (x, y, angle of the " + std::to_string(particles) +
                       " particles of initial.conf)");
  for (const auto& s : k.springs)
    if (s.pair.i < 0 || s.pair.j <= s.pair.i || static_cast<std::size_t>(s.pair.j) >= particles)
      refuse(source, "a spring between particles " + std::to_string(s.pair.i) + " and " + std::to_string(s.pair.j) +
                         " that are not a pair of the " + std::to_string(particles) + " particles");
}

ProtocolPosition restoreModel(StressControlledModel& model, const Checkpoint& k) {
  const std::size_t n = (k.position.state.size() - 1) / 3;
  std::vector<Vec2> x(n);
  std::vector<Real> angle(n);
  for (std::size_t i = 0; i < n; ++i) {
    x[i] = {k.position.state[3 * i], k.position.state[3 * i + 1]};
    angle[i] = k.position.state[3 * i + 2];
  }
  ProtocolPosition p = k.position;
  p.state = model.makeState(x, angle, k.position.state.back());
  model.restoreSprings(k.springs, p.state);
  return p;
}

std::vector<ParameterDecl> checkpointParameters() {
  return {integerParameter("output", "checkpoint_steps", "1000", 1, 1e15,
                           "write a checkpoint every this many steps (and at the end), where the integrator also "
                           "restarts, so that shearjam run --resume DIR continues to the uninterrupted result")};
}

}  // namespace shearjam::app
