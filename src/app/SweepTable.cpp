#include "shearjam/app/SweepTable.hpp"

#include "shearjam/io/AtomicFile.hpp"
#include "shearjam/io/Json.hpp"
#include "shearjam/io/NumberText.hpp"
#include "shearjam/io/TextFile.hpp"

namespace shearjam::app {
namespace fs = std::filesystem;

namespace {

// The stage fields of summary.json that go into the table, in this order.
const char* const kStageColumns[] = {"stress", "jammed", "end", "strain", "time", "duration", "Z", "Z_min",
                                     "sigma_xy_over_P", "rattlers", "max_overlap", "steps", "Z_time_average",
                                     "sigma_xy_over_P_time_average", "shear_rate_time_average", "Z_min_sampled",
                                     "stressed_particles", "stressed_contacts"};

std::string cell(const io::JsonValue* v) {
  if (!v || v->isNull()) return "";
  if (v->isBoolean()) return v->asBoolean() ? "1" : "0";
  if (v->isNumber()) return io::formatReal(v->asNumber(), 10);
  if (v->isString()) return v->asString();
  return "";
}

}  // namespace

SweepTableCounts writeSweepTable(const fs::path& dir, const std::vector<SweepTask>& tasks) {
  std::string text = "task\tname\tparticles\tarea_fraction\tfriction\tseed\tstatus\tstage";
  for (const char* c : kStageColumns) text += std::string("\t") + c;
  text += "\n";
  SweepTableCounts counts;
  for (const SweepTask& t : tasks) {
    const std::string lead = std::to_string(t.index) + "\t" + t.name + "\t" + t.particles + "\t" + t.areaFraction +
                             "\t" + t.friction + "\t" + t.seed + "\t";
    const fs::path run = taskRun(dir, t);
    if (fs::exists(run / "summary.json")) {
      ++counts.done;
      const io::JsonValue summary = io::parseJson(io::readTextFile(run / "summary.json", "summary"), (run / "summary.json").string());
      const io::JsonValue& stages = summary.at("stages");
      for (std::size_t s = 0; s < stages.size(); ++s) {
        text.append(lead).append("done\t").append(std::to_string(s));
        for (const char* c : kStageColumns) text.append("\t").append(cell(stages[s].find(c)));
        text.append("\n");
      }
      continue;
    }
    const bool failed = fs::exists(run / "failure.json");
    ++(failed ? counts.failed : counts.missing);
    text += lead + (failed ? "failed" : "missing") + "\t";
    for (std::size_t k = 0; k < std::size(kStageColumns); ++k) text += "\t";
    text += "\n";
  }
  io::writeFileAtomically(dir / "sweep.tsv", text);
  return counts;
}

}  // namespace shearjam::app
