#pragma once
// Writes a run's results into its output folder as they happen: timeseries.tsv, snapshots in
// extended XYZ with a contacts file each, and summary.json at the end. Every file is written
// atomically (temporary, then rename), so a finished result is never lost or half written.
#include "shearjam/core/ParameterDecl.hpp"
#include <filesystem>
#include <vector>

#include "shearjam/io/TsvTable.hpp"
#include "shearjam/protocol/ShearProtocol.hpp"
#include "shearjam/run/Checkpoint.hpp"

namespace shearjam::app {

class RunRecorder final : public ProtocolObserver {
 public:
  // `from`: where the run's recorder was at its checkpoint (snapshot numbering and spacing go on
  // from there); a fresh run's has next_snapshot_strain = snapshotStrain.
  RunRecorder(std::filesystem::path dir, const StressControlledModel& model, Real snapshotStrain,
              RecorderPosition from);

  void onSample(const Sample& s) override;
  void onStageEnd(const Sample& s, const StageResult& r) override;

  // Rewrite timeseries.tsv (called at stage ends, checkpoints and the end of the run).
  void flush() const;
  const io::TsvTable& table() const { return table_; }
  void restoreTable(io::TsvTable t) { table_ = std::move(t); }
  // With the checksum of the table's text (what flush() writes) and every snapshot file so far.
  RecorderPosition position() const;

 private:
  void writeSnapshot(const Sample& s, const std::string& label);
  // Writes one file of a snapshot (atomically) and records its digest for the checkpoints.
  void writeSnapshotFile(const std::string& name, const std::string& text);

  std::filesystem::path dir_;
  const StressControlledModel& model_;
  Real snapshotStrain_;
  Real nextSnapshotStrain_;
  int snapshots_ = 0;
  std::vector<FileDigest> snapshotFiles_;
  io::TsvTable table_;
};

// The case-file keys this component owns (see docs/case-file.md).
std::vector<ParameterDecl> recorderParameters();

}  // namespace shearjam::app
