#pragma once
// Checkpoints: where the protocol is (stage, time, full ODE state and the running stage's
// bookkeeping), the springs by pair, the finished stages, the work counters, the recorder's and
// the Z_min sampler's positions, written atomically to DIR/checkpoint.json every output.checkpoint_steps steps and at
// the end. Each checkpoint is also a restart of the uninterrupted run (RunCommand.cpp), so that
// `shearjam run --resume DIR` continues to bitwise the result of a run that never stopped.
//
// Reading is checked (README "Outputs", docs/reliability.md): the format version, the checkpoint's
// own checksum (its last member, over the whole text), the hash of the run (resolved case and
// initial configuration) against run.json, every value against what a run can hold (integers
// integral, counts not negative, times in order, the state's length, springs on listed pairs and
// one on every contact), and the files it vouches for (the time series' first rows and every
// snapshot written so far, by length and checksum). Anything else is an InputError (exit status 2)
// naming the file and why.
#include <cstddef>
#include <cstdint>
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
// 5: a checksum of its own text and records of the files it vouches for.
constexpr int kCheckpointVersion = 5;

// A file the checkpoint vouches for: its name (relative to the run folder), length and checksum.
struct FileDigest {
  std::string name;
  std::uintmax_t bytes = 0;
  std::string checksum;  // io::checksumOf of its content
};

// Where the recorder is: rows of timeseries.tsv and snapshots written, the next snapshot strain,
// and what was written: the checksum of timeseries.tsv's header and first rows, and each snapshot
// file (two per snapshot: the frame and its contacts) in the order written.
struct RecorderPosition {
  std::size_t timeseriesRows = 0;
  int snapshots = 0;
  Real nextSnapshotStrain = 0;
  std::string timeseriesChecksum;
  std::vector<FileDigest> snapshotFiles;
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
// The structure of every value and what it can be on its own (finite, integral, not negative, in
// order); `sourceName` names the file in errors.
Checkpoint checkpointFromJson(const io::Json& c, std::string_view sourceName);
// The file's text: checkpointJson on one line, ending with its checksum member.
std::string checkpointText(const Checkpoint& k);
// Any checkpoint object (a test's edited one) signed as checkpointText signs: an existing
// "checksum" member is replaced.
std::string signedCheckpointText(io::Json c);
// JSON syntax, format and version, the checksum, then checkpointFromJson.
Checkpoint checkpointFromText(std::string_view text, std::string_view sourceName);
Checkpoint readCheckpoint(const std::filesystem::path& file);
// That the checkpoint belongs to this run and fits it: same run hash, stage index in [0, stages],
// one finished stage (and one finished Z_min sample set) per stage before it, 3 N particle values, springs between listed particles.
void checkCheckpointFits(const Checkpoint& k, std::string_view sourceName, const std::string& runHash,
                         std::size_t stages, std::size_t particles);
// That the springs fit the configuration: without friction none; with it at most one per pair,
// none on a pair the pair list cannot hold, and one on every pair in contact (a spring removed
// or moved off a contact would otherwise restart it from zero unnoticed). Builds `model`'s state.
void checkSpringsFitContacts(const Checkpoint& k, std::string_view sourceName, StressControlledModel& model);
// That the files the checkpoint vouches for in run folder `dir` are as it recorded them: the time
// series' header and first rows (returned, for the recorder to go on from) and every snapshot
// file. A file that differs is named, with what differs.
std::string checkVouchedFiles(const Checkpoint& k, std::string_view sourceName, const std::filesystem::path& dir);

// The model set up at the checkpoint: state laid out afresh (pair list, spring slots), springs put
// back. Returns the position to resume from. A fresh run starts from the checkpoint of its
// initial state and goes through here too, so every run starts the same way.
ProtocolPosition restoreModel(StressControlledModel& model, const Checkpoint& k);

// The case-file keys this component owns (see docs/case-file.md).
std::vector<ParameterDecl> checkpointParameters();

}  // namespace shearjam::app
