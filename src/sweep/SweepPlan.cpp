#include "shearjam/sweep/SweepPlan.hpp"

#include <map>
#include <sstream>

#include "shearjam/casefile/CaseParser.hpp"
#include "shearjam/casefile/ParameterValue.hpp"
#include "shearjam/core/Errors.hpp"
#include "shearjam/io/AtomicFile.hpp"
#include "shearjam/io/NumberText.hpp"
#include "shearjam/io/TextFile.hpp"
#include "shearjam/run/CaseSchema.hpp"

namespace shearjam::app {
namespace fs = std::filesystem;

namespace {

const io::Schema& sweepSchema() {
  static const io::Schema schema = [] {
    io::Schema s;
    s.addSection({"sweep", "The lists a sweep expands into one run each.", "", {}});
    const auto text = [&](const char* key, ParamType type, const char* help, bool repeated = false) {
      ParameterDecl d;
      d.section = "sweep";
      d.key = key;
      d.type = type;
      d.defaultValue = "";
      d.repeated = repeated;
      d.help = help;
      s.add(d);
    };
    text("case", ParamType::Path, "the base case file, relative to the sweep file (empty: the embedded default case)");
    text("particles", ParamType::String, "values of system.particles, separated by blanks");
    text("area_fraction", ParamType::String, "values of system.area_fraction");
    text("friction", ParamType::String, "values of effects.friction (off, a number, inf)");
    text("seed", ParamType::String, "values of system.seed");
    text("set", ParamType::String, "section.key=value applied to every run (repeated)", true);
    return s;
  }();
  return schema;
}

std::vector<std::string> words(const std::string& s) {
  std::istringstream in(s);
  std::vector<std::string> out;
  for (std::string w; in >> w;) out.push_back(w);
  return out;
}

// A value as the case reads it: "off", "inf" (any spelling the parser takes) or the number, so
// that 0.78 and 0.780, or inf, INF and infinity, are seen to be one value.
std::string canonicalValue(const std::string& word) {
  if (io::isOffWord(word)) return "off";
  if (io::isInfinityWord(word)) return "inf";
  if (const auto v = io::parseReal(word)) return io::formatReal(*v, 17);
  return word;
}

// Two values of one list that resolve to the same run would run it twice into one folder.
void refuseRepeatedValues(const std::vector<std::string>& values, const std::string& where) {
  std::map<std::string, std::string> seen;
  for (const std::string& v : values) {
    const auto [it, fresh] = seen.emplace(canonicalValue(v), v);
    if (!fresh)
      throw InputError(where + ": " + io::quotedExcerpt(it->second) + " and " + io::quotedExcerpt(v) +
                       " are the same value (one run); give each value once");
  }
}

}  // namespace

std::vector<SweepTask> expandSweep(const fs::path& sweepFile) {
  const io::Case sweep = io::parseCaseFile(sweepFile.string(), sweepSchema());
  const std::string where = sweepFile.string() + ": [sweep] ";
  const fs::path caseFile = sweep.path("sweep", "case");
  const fs::path base = caseFile.empty() ? fs::path() : (caseFile.is_absolute() ? caseFile : sweepFile.parent_path() / caseFile);
  if (!base.empty() && !fs::exists(base)) throw InputError(where + "case: no such file " + base.string());
  std::vector<std::string> fixed;
  for (const std::string& s : sweep.strings("sweep", "set"))
    if (!s.empty()) fixed.push_back(s);
  const auto load = [&](const std::vector<std::string>& overrides) {
    return base.empty() ? io::parseCaseText(kDefaultCase, "default case", caseSchema(), overrides)
                        : io::parseCaseFile(base.string(), caseSchema(), overrides);
  };
  io::Case reference = [&] {
    try {
      return load(fixed);
    } catch (const InputError& e) {
      throw InputError(where + "set: " + e.what());
    }
  }();
  // A key not listed keeps the base case's value (one element).
  const auto list = [&](const char* key, const char* section, const char* caseKey) {
    std::vector<std::string> v = words(sweep.string("sweep", key));
    if (v.empty()) v.push_back(reference.string(section, caseKey));
    refuseRepeatedValues(v, where + key);
    return v;
  };
  const auto particles = list("particles", "system", "particles"), phis = list("area_fraction", "system", "area_fraction"),
             frictions = list("friction", "effects", "friction"), seeds = list("seed", "system", "seed");
  std::vector<SweepTask> tasks;
  for (const auto& n : particles)
    for (const auto& phi : phis)
      for (const auto& mu : frictions)
        for (const auto& seed : seeds) {
          SweepTask t;
          t.index = static_cast<int>(tasks.size());
          t.particles = n;
          t.areaFraction = phi;
          t.friction = mu;
          t.seed = seed;
          t.name = "N" + n + "_phi" + phi + "_mu" + mu + "_seed" + seed;
          std::vector<std::string> o = fixed;
          o.insert(o.end(), {"system.particles=" + n, "system.area_fraction=" + phi, "effects.friction=" + mu,
                             "system.seed=" + seed});
          try {
            t.caseText = load(o).toIni();
          } catch (const InputError& e) {
            throw InputError(where + "the run " + t.name + " is not a valid case: " + e.what());
          }
          tasks.push_back(std::move(t));
        }
  return tasks;
}

void writeManifest(const fs::path& dir, const std::vector<SweepTask>& tasks) {
  fs::create_directories(dir / "cases");
  fs::create_directories(dir / "runs");
  fs::create_directories(dir / "logs");
  std::string text = "task\tname\tparticles\tarea_fraction\tfriction\tseed\n";
  for (const SweepTask& t : tasks) {
    io::writeFileAtomically(taskCase(dir, t), "# " + t.name + ", written by shearjam sweep\n" + t.caseText);
    text += std::to_string(t.index) + "\t" + t.name + "\t" + t.particles + "\t" + t.areaFraction + "\t" + t.friction +
            "\t" + t.seed + "\n";
  }
  io::writeFileAtomically(dir / "manifest.tsv", text);
}

std::vector<SweepTask> readManifest(const fs::path& dir) {
  const fs::path file = dir / "manifest.tsv";
  if (!fs::exists(file)) throw InputError(dir.string() + ": no manifest.tsv (not a sweep folder)");
  const std::string text = io::readTextFile(file, "sweep manifest");
  std::vector<SweepTask> tasks;
  bool header = true;
  int line = 0;
  for (std::string_view l : io::splitLines(text)) {
    ++line;
    if (header) {
      header = false;
      continue;
    }
    if (l.empty()) continue;
    std::vector<std::string> f;
    std::string cell;
    std::istringstream in{std::string(l)};
    while (std::getline(in, cell, '\t')) f.push_back(cell);
    if (f.size() != 6 || f[0] != std::to_string(tasks.size()))
      throw InputError(file.string() + ": line " + std::to_string(line) + ": expected task " +
                       std::to_string(tasks.size()) + " with 6 columns");
    SweepTask t;
    t.index = static_cast<int>(tasks.size());
    t.name = f[1];
    t.particles = f[2];
    t.areaFraction = f[3];
    t.friction = f[4];
    t.seed = f[5];
    tasks.push_back(std::move(t));
  }
  return tasks;
}

}  // namespace shearjam::app
