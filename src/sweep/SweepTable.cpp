#include "shearjam/sweep/SweepTable.hpp"

#include "shearjam/io/AtomicFile.hpp"
#include "shearjam/io/Json.hpp"
#include "shearjam/io/NumberText.hpp"
#include "shearjam/io/TextFile.hpp"

namespace shearjam::app {
namespace fs = std::filesystem;

namespace {

// The stage fields of summary.json that go into the table, in this order. Columns added later go
// at the end, so that tables of older versions keep their column positions. A table without
// "Z_min_strain_interval" is an older version's: its "Z_min" is the every-step minimum (today's
// "Z_min_every_step") and its "jammed" is 1 for a zero-stress stage that came to rest.
const char* const kStageColumns[] = {"stress", "jammed", "end", "strain", "time", "duration", "Z", "Z_min",
                                     "sigma_xy_over_P", "rattlers", "max_overlap", "steps", "Z_time_average",
                                     "sigma_xy_over_P_time_average", "shear_rate_time_average", "Z_min_sampled",
                                     "stressed_particles", "stressed_contacts", "at_rest", "Z_min_every_step",
                                     "Z_min_strain_interval", "Z_min_samples", "orientation_histogram", "time_to_jam"};

// One stage member as a table cell; absent and null members are empty.
std::string cell(const io::Json& stage, const char* key) {
  if (!stage.is_object() || !stage.contains(key)) return "";
  const io::Json& v = stage.at(key);
  if (v.is_boolean()) return v.get<bool>() ? "1" : "0";
  if (v.is_number()) return io::formatReal(v.get<double>(), 10);
  if (v.is_string()) return v.get<std::string>();
  // An array of numbers (the orientation histogram) as its numbers separated by blanks, so that a
  // sweep table alone gives the pooled histograms (scripts/validation_tables.py).
  if (v.is_array()) {
    std::string text;
    for (const io::Json& x : v) {
      if (!x.is_number()) return "";
      if (!text.empty()) text += ' ';
      text += io::formatReal(x.get<double>(), 10);
    }
    return text;
  }
  return "";
}

// Counts a run that has no stage rows, and gives its status word.
const char* countUnfinished(RunState state, SweepTableCounts& counts) {
  switch (state) {
    case RunState::Failed: ++counts.failed; return "failed";
    case RunState::Interrupted: ++counts.interrupted; return "interrupted";
    default: ++counts.missing; return "missing";
  }
}

}  // namespace

RunState runState(const fs::path& run) {
  if (fs::exists(run / "failure.json")) return RunState::Failed;
  if (!fs::exists(run / "summary.json")) return RunState::Missing;
  const io::Json summary = io::readJsonFile(run / "summary.json", "summary");
  return summary.value("interrupted", false) ? RunState::Interrupted : RunState::Done;
}

SweepTableCounts writeSweepTable(const fs::path& dir, const std::vector<SweepTask>& tasks) {
  std::string text = "task\tname\tparticles\tarea_fraction\tfriction\tseed\tstatus\tstage";
  for (const char* c : kStageColumns) text += std::string("\t") + c;
  text += "\n";
  SweepTableCounts counts;
  for (const SweepTask& t : tasks) {
    const std::string lead = std::to_string(t.index) + "\t" + t.name + "\t" + t.particles + "\t" + t.areaFraction +
                             "\t" + t.friction + "\t" + t.seed + "\t";
    const fs::path run = taskRun(dir, t);
    const RunState state = runState(run);
    if (state == RunState::Done) {
      ++counts.done;
      const io::Json summary = io::readJsonFile(run / "summary.json", "summary");
      const io::Json stages = io::readJsonFields((run / "summary.json").string(), [&] { return summary.at("stages"); });
      for (std::size_t s = 0; s < stages.size(); ++s) {
        text.append(lead).append("done\t").append(std::to_string(s));
        for (const char* c : kStageColumns) text.append("\t").append(cell(stages[s], c));
        text.append("\n");
      }
      continue;
    }
    text += lead + countUnfinished(state, counts) + "\t";
    for (std::size_t k = 0; k < std::size(kStageColumns); ++k) text += "\t";
    text += "\n";
  }
  io::writeFileAtomically(dir / "sweep.tsv", text);
  return counts;
}

}  // namespace shearjam::app
