#include "shearjam/app/Checkpoint.hpp"

#include "shearjam/app/ResultJson.hpp"

#include <cstdlib>
#include <fstream>
#include <sstream>

#include "shearjam/core/Errors.hpp"
#include "shearjam/io/AtomicFile.hpp"

namespace shearjam::app {
namespace {

io::JsonValue numbers(const std::vector<Real>& v) {
  io::JsonValue a = io::JsonValue::array();
  for (Real x : v) a.append(x);
  return a;
}

}  // namespace

io::JsonValue checkpointJson(const ShearProtocol& protocol, const StressControlledModel& model) {
  const ProtocolPosition& p = protocol.position();
  io::JsonValue c = io::JsonValue::object();
  c.set("stage", p.stage);
  c.set("time", p.time);
  c.set("stage_start_strain", p.stageStartStrain);
  c.set("stage_start_time", p.stageStartTime);
  c.set("Z_min", p.Zmin);
  const StateLayout& L = model.layout();
  std::vector<Real> particles(p.state.begin(), p.state.begin() + 3 * L.particles);
  c.set("particles", numbers(particles));
  c.set("strain", p.state[L.strain()]);
  io::JsonValue springs = io::JsonValue::array();
  for (const auto& r : model.springRecords(p.state.data())) {
    io::JsonValue s = io::JsonValue::array();
    s.append(r.pair.i);
    s.append(r.pair.j);
    s.append(r.value);
    s.append(r.mode == SpringMode::Slide ? 1 : 0);
    springs.append(s);
  }
  c.set("springs", springs);
  io::JsonValue stages = io::JsonValue::array();
  for (const StageResult& r : protocol.finishedStages()) stages.append(stageResultJson(r));
  c.set("finished_stages", stages);
  c.set("solver", countersJson(protocol.counters(), protocol.factorizations()));
  return c;
}

Checkpoint readCheckpoint(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw InputError(file.string() + ": no checkpoint to resume from");
  std::stringstream ss;
  ss << in.rdbuf();
  const io::JsonValue c = io::parseJson(ss.str(), file.string());
  Checkpoint k;
  k.position.stage = static_cast<int>(c.at("stage").asNumber());
  k.position.time = c.at("time").asNumber();
  k.position.stageStartStrain = c.at("stage_start_strain").asNumber();
  k.position.stageStartTime = c.at("stage_start_time").asNumber();
  k.position.Zmin = c.at("Z_min").asNumber();
  const io::JsonValue& particles = c.at("particles");
  for (std::size_t i = 0; i < particles.size(); ++i) k.position.state.push_back(particles[i].asNumber());
  k.position.state.push_back(c.at("strain").asNumber());  // the caller re-lays the state out
  const io::JsonValue& springs = c.at("springs");
  for (std::size_t s = 0; s < springs.size(); ++s)
    k.springs.push_back({{static_cast<int>(springs[s][0].asNumber()), static_cast<int>(springs[s][1].asNumber())},
                         springs[s][2].asNumber(),
                         springs[s][3].asNumber() != 0 ? SpringMode::Slide : SpringMode::Stick});
  const io::JsonValue& stages = c.at("finished_stages");
  for (std::size_t s = 0; s < stages.size(); ++s) k.finished.push_back(stageResultFromJson(stages[s]));
  if (const io::JsonValue* solver = c.find("solver")) {  // absent in checkpoints of older versions
    k.position.priorCounters = countersFromJson(*solver);
    k.position.priorFactorizations = static_cast<long>(solver->at("factorizations").asNumber());
  }
  return k;
}

CheckpointWriter::CheckpointWriter(std::filesystem::path dir, const ShearProtocol& protocol,
                                   const StressControlledModel& model, const RunRecorder& recorder,
                                   double intervalSeconds, long abortAfterSteps)
    : dir_(std::move(dir)),
      protocol_(protocol),
      model_(model),
      recorder_(recorder),
      interval_(intervalSeconds),
      abortAfterSteps_(abortAfterSteps),
      last_(std::chrono::steady_clock::now()) {}

void CheckpointWriter::write() const {
  recorder_.flush();
  io::writeFileAtomically(dir_ / "checkpoint.json", checkpointJson(protocol_, model_).dump());
}

void CheckpointWriter::onStep(int, Real, Real, Real, long) {
  ++steps_;
  const auto now = std::chrono::steady_clock::now();
  if (std::chrono::duration<double>(now - last_).count() >= interval_) {
    write();
    last_ = now;
  }
  // For the resume test: die like a killed process, without unwinding or flushing.
  if (abortAfterSteps_ > 0 && steps_ >= abortAfterSteps_) std::_Exit(137);
}

std::vector<ParameterDecl> checkpointParameters() {
  return {realParameter("output", "checkpoint_seconds", "s", "300", 0, 1e9,
                        "write a checkpoint every this many seconds (and at the end); shearjam run --resume DIR continues",
                        true)};
}

}  // namespace shearjam::app
