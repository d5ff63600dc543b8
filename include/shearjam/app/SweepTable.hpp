#pragma once
// sweep.tsv: every summary of a sweep folder in one table, one row per run and stage (tab
// separated, header line of names; a run without results has one row with status failed or
// missing and empty stage cells). Loads with pandas.read_csv(path, sep="\t").
#include <filesystem>
#include <vector>

#include "shearjam/app/SweepPlan.hpp"

namespace shearjam::app {

struct SweepTableCounts {
  int done = 0, failed = 0, missing = 0;
};

SweepTableCounts writeSweepTable(const std::filesystem::path& dir, const std::vector<SweepTask>& tasks);

}  // namespace shearjam::app
