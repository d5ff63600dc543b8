#pragma once
// Checkpoints: where the protocol is (stage, time, full ODE state), the springs by pair and the
// finished stages, written atomically to DIR/checkpoint.json every output.checkpoint_seconds and
// at the end of every stage; `shearjam run --resume DIR` continues from it.
#include "shearjam/core/ParameterDecl.hpp"
#include <chrono>
#include <filesystem>

#include "shearjam/app/RunRecorder.hpp"
#include "shearjam/io/Json.hpp"
#include "shearjam/protocol/ShearProtocol.hpp"

namespace shearjam::app {

struct Checkpoint {
  ProtocolPosition position;
  std::vector<StressControlledModel::SpringRecord> springs;
  std::vector<StageResult> finished;
};

io::Json checkpointJson(const ShearProtocol& protocol, const StressControlledModel& model);
Checkpoint readCheckpoint(const std::filesystem::path& file);

// Writes checkpoints while the protocol runs.
class CheckpointWriter final : public ProtocolObserver {
 public:
  CheckpointWriter(std::filesystem::path dir, const ShearProtocol& protocol, const StressControlledModel& model,
                   const RunRecorder& recorder, double intervalSeconds, long abortAfterSteps);
  void onStep(int stage, Real time, Real stageStrain, Real shearRate, long steps) override;
  void write() const;

 private:
  std::filesystem::path dir_;
  const ShearProtocol& protocol_;
  const StressControlledModel& model_;
  const RunRecorder& recorder_;
  double interval_;
  long abortAfterSteps_, steps_ = 0;
  std::chrono::steady_clock::time_point last_;
};

// The case-file keys this component owns (see docs/case-file.md).
std::vector<ParameterDecl> checkpointParameters();

}  // namespace shearjam::app
