#include "shearjam/app/Checkpoint.hpp"

#include "shearjam/app/ResultJson.hpp"

#include <cstdlib>

#include "shearjam/core/Errors.hpp"
#include "shearjam/io/AtomicFile.hpp"

namespace shearjam::app {
io::Json checkpointJson(const ShearProtocol& protocol, const StressControlledModel& model) {
  const ProtocolPosition& p = protocol.position();
  io::Json c = io::Json::object();
  c["stage"] = p.stage;
  c["time"] = p.time;
  c["stage_start_strain"] = p.stageStartStrain;
  c["stage_start_time"] = p.stageStartTime;
  c["Z_min"] = p.Zmin;
  const StateLayout& L = model.layout();
  c["particles"] = std::vector<Real>(p.state.begin(), p.state.begin() + 3 * L.particles);
  c["strain"] = p.state[L.strain()];
  io::Json springs = io::Json::array();
  for (const auto& r : model.springRecords(p.state.data()))
    springs.push_back(io::Json::array({r.pair.i, r.pair.j, r.value, r.mode == SpringMode::Slide ? 1 : 0}));
  c["springs"] = std::move(springs);
  io::Json stages = io::Json::array();
  for (const StageResult& r : protocol.finishedStages()) stages.push_back(stageResultJson(r));
  c["finished_stages"] = std::move(stages);
  c["solver"] = countersJson(protocol.counters(), protocol.factorizations());
  return c;
}

Checkpoint readCheckpoint(const std::filesystem::path& file) {
  const io::Json c = io::readJsonFile(file, "checkpoint");
  return io::readJsonFields(file.string(), [&] {
    Checkpoint k;
    k.position.stage = c.at("stage").get<int>();
    k.position.time = c.at("time").get<double>();
    k.position.stageStartStrain = c.at("stage_start_strain").get<double>();
    k.position.stageStartTime = c.at("stage_start_time").get<double>();
    k.position.Zmin = c.at("Z_min").get<double>();
    k.position.state = c.at("particles").get<std::vector<Real>>();
    k.position.state.push_back(c.at("strain").get<double>());  // the caller re-lays the state out
    for (const io::Json& s : c.at("springs"))
      k.springs.push_back({{s.at(0).get<int>(), s.at(1).get<int>()},
                           s.at(2).get<double>(),
                           s.at(3).get<int>() != 0 ? SpringMode::Slide : SpringMode::Stick});
    for (const io::Json& s : c.at("finished_stages")) k.finished.push_back(stageResultFromJson(s));
    const io::Json& solver = c.at("solver");
    k.position.priorCounters = countersFromJson(solver);
    k.position.priorFactorizations = solver.at("factorizations").get<long>();
    return k;
  });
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
  io::writeFileAtomically(dir_ / "checkpoint.json", io::dumpJson(checkpointJson(protocol_, model_)));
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
