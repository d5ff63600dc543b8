#include "shearjam/run/Checkpoint.hpp"

#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <set>

#include "shearjam/core/Errors.hpp"
#include "shearjam/io/Checksum.hpp"
#include "shearjam/io/TextFile.hpp"
#include "shearjam/physics/NormalContact.hpp"
#include "shearjam/physics/PairGeometry.hpp"
#include "shearjam/run/ResultJson.hpp"
#include "shearjam/run/RunRecorder.hpp"

namespace shearjam::app {
namespace {

namespace fs = std::filesystem;

constexpr const char* kFormat = "shearjam checkpoint";

[[noreturn]] void refuse(std::string_view source, const std::string& why) {
  throw InputError(std::string(source) + ": " + why);
}

// A value as an error message quotes it: at most 80 characters.
std::string quote(const io::Json& v) {
  std::string text = v.dump();
  if (text.size() > 80) text = text.substr(0, 77) + "...";
  return text;
}

double finite(const io::Json& c, const char* key, std::string_view source) {
  const double v = c.at(key).get<double>();
  if (!std::isfinite(v)) refuse(source, std::string("\"") + key + "\" is not a finite number");
  return v;
}

// A JSON integer: nlohmann's get<long>() would truncate 3.5 to 3 without a word.
long integral(const io::Json& v, const std::string& what, std::string_view source) {
  if (!v.is_number_integer()) refuse(source, what + " is " + quote(v) + ", not a whole number");
  return v.get<long>();
}

long count(const io::Json& c, const char* key, std::string_view source) {
  const long v = integral(c.at(key), std::string("\"") + key + "\"", source);
  if (v < 0) refuse(source, std::string("\"") + key + "\" is negative");
  return v;
}

// A snapshot file's name as the recorder writes it: snapshots/NNNN_label.xyz or .contacts.tsv,
// the label of letters, digits and '_' only (so that it cannot point out of the run folder).
bool isSnapshotName(const std::string& name, int number, const char* suffix) {
  char prefix[32];
  std::snprintf(prefix, sizeof prefix, "snapshots/%04d_", number);
  const std::string end(suffix);
  if (name.rfind(prefix, 0) != 0 || name.size() <= std::strlen(prefix) + end.size() ||
      name.compare(name.size() - end.size(), end.size(), end) != 0)
    return false;
  for (std::size_t k = std::strlen(prefix); k < name.size() - end.size(); ++k)
    if (!std::isalnum(static_cast<unsigned char>(name[k])) && name[k] != '_') return false;
  return true;
}

// A shearjam checkpoint of the version this build reads, or a refusal that says which it is.
void checkFormatAndVersion(const io::Json& c, std::string_view source) {
    if (!c.is_object() || !c.contains("format") || c.at("format") != kFormat)
      refuse(source, "not a shearjam checkpoint (no \"format\": \"shearjam checkpoint\")");
    const long version = integral(c.at("version"), "\"version\"", source);
    if (version != kCheckpointVersion)
      refuse(source, "checkpoint format version " + std::to_string(version) + ", this shearjam reads version " +
                         std::to_string(kCheckpointVersion) + " only: rerun the case");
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
  io::Json files = io::Json::array();
  for (const FileDigest& f : k.recorder.snapshotFiles) files.push_back(io::Json::array({f.name, f.bytes, f.checksum}));
  c["recorder"] = {{"timeseries_rows", k.recorder.timeseriesRows},
                   {"timeseries_checksum", k.recorder.timeseriesChecksum},
                   {"snapshots", k.recorder.snapshots},
                   {"snapshot_files", std::move(files)},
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
    checkFormatAndVersion(c, source);
    Checkpoint k;
    k.runHash = c.at("run_hash").get<std::string>();
    ProtocolPosition& p = k.position;
    p.stage = static_cast<int>(integral(c.at("stage"), "\"stage\"", source));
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
      if (!s.is_array() || s.size() != 4) refuse(source, "a spring is " + quote(s) + ", not [i, j, value, mode]");
      const long i = integral(s.at(0), "a spring's first particle", source);
      const long j = integral(s.at(1), "a spring's second particle", source);
      const long mode = integral(s.at(3), "a spring's mode", source);
      const double value = s.at(2).get<double>();
      if (!std::isfinite(value) || (mode != 0 && mode != 1))
        refuse(source, "a spring is " + quote(s) + ", not [i, j, finite value, 0 (stick) or 1 (slide)]");
      if (i < 0 || j <= i || j > 1000000000L)
        refuse(source, "a spring between particles " + std::to_string(i) + " and " + std::to_string(j) +
                           ", which are not a pair i < j");
      k.springs.push_back({{static_cast<int>(i), static_cast<int>(j)}, value,
                           mode != 0 ? SpringMode::Slide : SpringMode::Stick});
    }
    for (const io::Json& s : c.at("finished_stages")) {
      for (const char* key : {"rattlers", "steps", "unconfirmed_jams"}) count(s, key, source);
      k.finished.push_back(stageResultFromJson(s));
    }
    const io::Json& solver = c.at("solver");
    if (!solver.is_object()) refuse(source, "\"solver\" is not an object");
    for (const auto& [key, value] : solver.items()) {
      if (integral(value, "the solver counter \"" + key + "\"", source) < 0)
        refuse(source, "the solver counter \"" + key + "\" is negative");
    }
    p.priorCounters = countersFromJson(solver);
    p.priorFactorizations = count(solver, "factorizations", source);
    p.priorPairListBuilds = count(c, "pair_list_builds", source);
    const StageWork workBefore = stageWorkFromJson(c.at("events_before"));
    p.priorResistanceFactorizations = workBefore.resistanceFactorizations;
    p.priorContactEvents = workBefore.contacts;
    p.priorSlipSwitches = workBefore.slipSwitches;
    p.stageStartWork = stageWorkFromJson(c.at("stage_start_work"));
    k.wallSeconds = finite(c, "wall_seconds", source);
    const io::Json& r = c.at("recorder");
    k.recorder.timeseriesRows = static_cast<std::size_t>(count(r, "timeseries_rows", source));
    k.recorder.timeseriesChecksum = r.at("timeseries_checksum").get<std::string>();
    k.recorder.snapshots = static_cast<int>(count(r, "snapshots", source));
    for (const io::Json& f : r.at("snapshot_files")) {
      if (!f.is_array() || f.size() != 3) refuse(source, "a snapshot file is " + quote(f) + ", not [name, bytes, checksum]");
      k.recorder.snapshotFiles.push_back(
          {f.at(0).get<std::string>(),
           static_cast<std::uintmax_t>(integral(f.at(1), "a snapshot file's length", source)),
           f.at(2).get<std::string>()});
    }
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

    // What a run can hold, value against value: times and counters only grow.
    if (p.time < 0 || p.stageStartTime < 0 || p.stageStartTime > p.time)
      refuse(source, "times out of order: stage_start_time " + quote(c.at("stage_start_time")) + ", time " +
                         quote(c.at("time")) + " (expected 0 <= stage_start_time <= time)");
    double before = 0;
    for (std::size_t s = 0; s < k.finished.size(); ++s) {
      if (!(k.finished[s].time >= before) || k.finished[s].time > p.stageStartTime)
        refuse(source, "finished stage " + std::to_string(s) + " ends at time " + std::to_string(k.finished[s].time) +
                           ", out of order with the stages around it (the running one started at " +
                           std::to_string(p.stageStartTime) + ")");
      before = k.finished[s].time;
    }
    if (p.stageSteps > p.steps)
      refuse(source, "stage_steps " + std::to_string(p.stageSteps) + " exceeds the run's steps " + std::to_string(p.steps));
    if (p.Zmin < 0) refuse(source, "\"Z_min\" is negative");
    if (k.wallSeconds < 0) refuse(source, "\"wall_seconds\" is negative");
    if (k.recorder.snapshotFiles.size() != 2 * static_cast<std::size_t>(k.recorder.snapshots))
      refuse(source, std::to_string(k.recorder.snapshots) + " snapshots but " +
                         std::to_string(k.recorder.snapshotFiles.size()) + " snapshot files (expected two each)");
    for (std::size_t f = 0; f < k.recorder.snapshotFiles.size(); ++f) {
      const int number = static_cast<int>(f / 2);
      const std::string& name = k.recorder.snapshotFiles[f].name;
      if (!isSnapshotName(name, number, f % 2 == 0 ? ".xyz" : ".contacts.tsv") ||
          (f % 2 == 1 && name.substr(0, name.size() - 13) != k.recorder.snapshotFiles[f - 1].name.substr(
                                                                 0, k.recorder.snapshotFiles[f - 1].name.size() - 4)))
        refuse(source, "snapshot file " + std::to_string(f) + " is named " + quote(io::Json(name)) +
                           ", not snapshot " + std::to_string(number) + "'s " + (f % 2 == 0 ? "frame" : "contacts"));
    }
    return k;
  });
}

std::string checkpointText(const Checkpoint& k) { return io::withChecksumMember(io::dumpJson(checkpointJson(k))); }

std::string signedCheckpointText(io::Json c) {
  c.erase("checksum");
  return io::withChecksumMember(io::dumpJson(c));
}

Checkpoint checkpointFromText(std::string_view text, std::string_view source) {
  const io::Json c = io::parseJson(text, source);
  // The format and version first, so that an older checkpoint is named as such.
  io::readJsonFields(source, [&] {
    checkFormatAndVersion(c, source);
  });
  const std::string problem = io::checksumMemberProblem(text);
  if (!problem.empty()) refuse(source, problem);
  return checkpointFromJson(c, source);
}

Checkpoint readCheckpoint(const std::filesystem::path& file) {
  return checkpointFromText(io::readTextFile(file, "checkpoint"), file.string());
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

namespace {

// The checkpoint's centres and angles (unwrapped, as in the state).
struct CheckpointCentres {
  std::vector<Vec2> x;
  std::vector<Real> angle;
};
CheckpointCentres centresOf(const Checkpoint& k) {
  const std::size_t n = (k.position.state.size() - 1) / 3;
  CheckpointCentres c{std::vector<Vec2>(n), std::vector<Real>(n)};
  for (std::size_t i = 0; i < n; ++i) {
    c.x[i] = {k.position.state[3 * i], k.position.state[3 * i + 1]};
    c.angle[i] = k.position.state[3 * i + 2];
  }
  return c;
}

}  // namespace

void checkSpringsFitContacts(const Checkpoint& k, std::string_view source, StressControlledModel& model) {
  const CheckpointCentres c = centresOf(k);
  const Real strain = k.position.state.back();
  model.makeState(c.x, c.angle, strain);
  if (model.layout().springCapacity == 0) {
    if (!k.springs.empty())
      refuse(source, std::to_string(k.springs.size()) + " springs, but the case has no friction (no springs)");
    return;
  }
  std::set<PairIndex> recorded;
  for (const auto& s : k.springs)
    if (!recorded.insert(s.pair).second)
      refuse(source, "two springs for particles " + std::to_string(s.pair.i) + " and " + std::to_string(s.pair.j));
  for (const PairIndex& pair : model.pairList().pairs()) {
    const PairGeometry g = makePairGeometry(model.box(), c.x, model.scene().radius, pair, strain);
    if (NormalContact::inContact(g) && recorded.count(pair) == 0) {
      char text[200];
      std::snprintf(text, sizeof text,
                    "particles %d and %d are in contact (gap %.3g) but it holds no spring for them "
                    "(every listed pair has one)",
                    pair.i, pair.j, g.gap);
      refuse(source, text);
    }
  }
}

std::string checkVouchedFiles(const Checkpoint& k, std::string_view source, const fs::path& dir) {
  const auto differs = [&](const std::string& name, const std::string& what) {
    refuse(source, "vouches for " + name + ", which " + what +
                       ": a file of the run was changed or lost since (continue from a copy of the folder, or rerun)");
  };
  std::string rows;
  if (k.recorder.timeseriesRows > 0) {
    const fs::path file = dir / "timeseries.tsv";
    if (!fs::exists(file)) differs("timeseries.tsv", "is missing");
    const std::string text = io::readTextFile(file, "time series");
    std::size_t end = 0, lines = 0;
    while (lines < k.recorder.timeseriesRows + 1) {
      const std::size_t nl = text.find('\n', end);
      if (nl == std::string::npos) break;
      end = nl + 1;
      ++lines;
    }
    if (lines < k.recorder.timeseriesRows + 1)
      differs("timeseries.tsv", "has " + std::to_string(lines == 0 ? 0 : lines - 1) + " rows, fewer than the " +
                                    std::to_string(k.recorder.timeseriesRows) + " of the checkpoint");
    rows = text.substr(0, end);
    const std::string actual = io::checksumOf(rows);
    if (actual != k.recorder.timeseriesChecksum)
      differs("timeseries.tsv", "has other first " + std::to_string(k.recorder.timeseriesRows) +
                                    " rows (checksum " + actual + ", recorded " + k.recorder.timeseriesChecksum + ")");
  }
  for (const FileDigest& f : k.recorder.snapshotFiles) {
    const fs::path file = dir / f.name;
    std::error_code error;
    if (!fs::is_regular_file(file, error)) differs(f.name, "is missing");
    const std::uintmax_t bytes = fs::file_size(file, error);
    if (error || bytes != f.bytes)
      differs(f.name, "is " + std::to_string(bytes) + " bytes long, not the " + std::to_string(f.bytes) + " recorded");
    const std::string actual = io::checksumOf(io::readTextFile(file, "snapshot"));
    if (actual != f.checksum) differs(f.name, "has another content (checksum " + actual + ", recorded " + f.checksum + ")");
  }
  return rows;
}

ProtocolPosition restoreModel(StressControlledModel& model, const Checkpoint& k) {
  const CheckpointCentres c = centresOf(k);
  ProtocolPosition p = k.position;
  p.state = model.makeState(c.x, c.angle, k.position.state.back());
  model.restoreSprings(k.springs, p.state);
  return p;
}

std::vector<ParameterDecl> checkpointParameters() {
  return {integerParameter("output", "checkpoint_steps", "1000", 1, 1e15,
                           "write a checkpoint every this many steps (and at the end), where the integrator also "
                           "restarts, so that shearjam run --resume DIR continues to the uninterrupted result")};
}

}  // namespace shearjam::app
