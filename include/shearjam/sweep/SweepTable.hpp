#pragma once
// sweep.tsv: every summary of a sweep folder in one table, one row per run and stage (tab
// separated, header line of names; a run without results has one row with status failed,
// interrupted or missing and empty stage cells). Loads with pandas.read_csv(path, sep="\t").
#include <filesystem>
#include <vector>

#include "shearjam/sweep/SweepPlan.hpp"

namespace shearjam::app {

struct SweepTableCounts {
  int done = 0, failed = 0, interrupted = 0, missing = 0;
};

// Where one run of a sweep stands. A run stopped by a signal (Ctrl-C, a kill, a wall-time limit)
// has a summary.json marked "interrupted" and a checkpoint: it is not finished, it is resumed.
enum class RunState { Done, Failed, Interrupted, Missing };
RunState runState(const std::filesystem::path& run);

SweepTableCounts writeSweepTable(const std::filesystem::path& dir, const std::vector<SweepTask>& tasks);

}  // namespace shearjam::app
