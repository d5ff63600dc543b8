#pragma once
// Checkpoints: where the protocol is (stage, time, full ODE state and the running stage's
// bookkeeping), the springs by pair, the finished stages, the work counters, the recorder's and
// the Z_min sampler's positions, written atomically to DIR/checkpoint.json every output.checkpoint_steps steps and at
// the end. Each checkpoint is also a restart of the uninterrupted run (RunCommand.cpp), so that
// `shearjam run --resume DIR` continues to bitwise the result of a run that never stopped.
//
// Reading is checked (README "Outputs"): the format version, the hash of the run (resolved case
// and initial configuration) against run.json, the stage index, the state's length and every
// value's finiteness. Anything else is an InputError (exit status 2) naming the file and why.
#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "shearjam/core/ParameterDecl.hpp"
#include "shearjam/io/Json.hpp"
#include "shearjam/protocol/ShearProtocol.hpp"
#include "shearjam/protocol/ZminSampler.hpp"

namespace shearjam::app {

class RunRecorder;

// 3: the Z_min sampler's position ("zmin_sampler") and "Z_min_every_step" in the finished stages.
// 4: each stage's work and the run's events before this position ("events_before", "stage_start_work").
constexpr int kCheckpointVersion = 4;

// Where the recorder is: rows of timeseries.tsv and snapshots written, the next snapshot strain.
struct RecorderPosition {
  std::size_t timeseriesRows = 0;
  int snapshots = 0;
  Real nextSnapshotStrain = 0;
};

struct Checkpoint {
  ProtocolPosition position;  // state: x, y, angle of each particle, then the strain
  std::vector<StressControlledModel::SpringRecord> springs;
  std::vector<StageResult> finished;
  RecorderPosition recorder;
  ZminSamplerPosition zmin;
  double wallSeconds = 0;  // of the whole run so far
  std::string runHash;     // runHash() of the run's case and initial configuration
};

// The checkpoint of a run paused at a step boundary (or finished).
Checkpoint captureCheckpoint(const ShearProtocol& protocol, const StressControlledModel& model,
                             const RunRecorder& recorder, const ZminSampler& zmin, double wallSeconds,
                             std::string runHash);

io::Json checkpointJson(const Checkpoint& k);
// The structure and finiteness of every value; `sourceName` names the file in errors.
Checkpoint checkpointFromJson(const io::Json& c, std::string_view sourceName);
Checkpoint readCheckpoint(const std::filesystem::path& file);
// That the checkpoint belongs to this run and fits it: same run hash, stage index in [0, stages],
// one finished stage (and one finished Z_min sample set) per stage before it, 3 N particle values, springs between listed particles.
void checkCheckpointFits(const Checkpoint& k, std::string_view sourceName, const std::string& runHash,
                         std::size_t stages, std::size_t particles);

// The model set up at the checkpoint: state laid out afresh (pair list, spring slots), springs put
// back. Returns the position to resume from. A fresh run starts from the checkpoint of its
// initial state and goes through here too, so every run starts the same way.
ProtocolPosition restoreModel(StressControlledModel& model, const Checkpoint& k);

// The case-file keys this component owns (see docs/case-file.md).
std::vector<ParameterDecl> checkpointParameters();

}  // namespace shearjam::app
