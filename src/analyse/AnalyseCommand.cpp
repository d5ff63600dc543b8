// shearjam analyse DIR [--min-contacts K]: recompute the analysis of a run from its files, so that
// runs already on disk (and runs of older versions) get what a new run writes:
//  - for every snapshot's contact list, the non-rattler contact number (rattlers: fewer than K
//    contacts among non-rattlers, K = 2 by default, the rule the runs use; model.md §6);
//  - for every stage, the time averages of Z, sigma_xy/P and gdot, the stressed particles of the
//    stage-end state and the orientation histogram of the contacts between them.
// Writes DIR/analysis.json and adds the stage fields to DIR/summary.json when there is one.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <utility>

#include "shearjam/analyse/AnalyseCommand.hpp"
#include "shearjam/analysis/Rattlers.hpp"
#include "shearjam/core/Errors.hpp"
#include "shearjam/io/AtomicFile.hpp"
#include "shearjam/io/Json.hpp"
#include "shearjam/io/NumberText.hpp"
#include "shearjam/io/TextFile.hpp"
#include "shearjam/io/TsvTable.hpp"
#include "shearjam/run/CommandLine.hpp"
#include "shearjam/run/StageAnalysis.hpp"

namespace shearjam::app {
namespace fs = std::filesystem;

namespace {

const char* const kAnalyseHelp =
    "usage: shearjam analyse DIR [--min-contacts K]\n"
    "Recomputes the analysis of the run in DIR from its files: Z with rattlers removed for every\n"
    "snapshot (rattlers: fewer than K contacts among non-rattlers; default 2, the runs' rule), and\n"
    "for every stage the time averages of Z, sigma_xy/P and the shear rate, the stressed particles\n"
    "and the contact-orientation histogram of the stage-end state. Writes DIR/analysis.json and adds\n"
    "the stage fields to DIR/summary.json.\n";

io::Json snapshotCounts(const fs::path& snapshots, int particles, int minContacts) {
  std::vector<fs::path> files;
  const std::string tail = ".contacts.tsv";
  for (const auto& e : fs::directory_iterator(snapshots)) {
    const std::string name = e.path().filename().string();
    if (name.size() > tail.size() && name.compare(name.size() - tail.size(), tail.size(), tail) == 0)
      files.push_back(e.path());
  }
  std::sort(files.begin(), files.end());
  io::Json out = io::Json::array();
  for (const auto& f : files) {
    const io::TsvData t = io::readTsv(f);
    std::vector<PairIndex> contacts;
    const auto ci = t.column("i"), cj = t.column("j");
    for (std::size_t k = 0; k < ci.size(); ++k) {
      if (!(ci[k] >= 0 && ci[k] < particles && cj[k] >= 0 && cj[k] < particles))
        throw InputError(f.string() + ": row " + std::to_string(k + 2) + ": particle index out of range");
      contacts.push_back({static_cast<int>(ci[k]), static_cast<int>(cj[k])});
    }
    const ContactCount count = countContacts(particles, contacts, minContacts);
    io::Json s = io::Json::object();
    s["snapshot"] = f.filename().string();
    s["contacts"] = contacts.size();
    s["Z"] = count.Z;
    s["rattlers"] = count.rattlers;
    out.push_back(std::move(s));
    std::printf("%s\tZ %.4f\trattlers %d\n", f.filename().c_str(), count.Z, count.rattlers);
  }
  return out;
}

// The number of stages: summary.json's, or else the time series'.
int stageCount(const fs::path& dir) {
  if (fs::exists(dir / "summary.json")) return static_cast<int>(io::readJsonFields((dir / "summary.json").string(), [&] { return io::readJsonFile(dir / "summary.json", "summary").at("stages").size(); }));
  if (!fs::exists(dir / "timeseries.tsv")) return 0;
  int n = 0;
  for (double s : io::readTsv(dir / "timeseries.tsv").column("stage")) n = std::max(n, static_cast<int>(s) + 1);
  return n;
}

}  // namespace

int analyseCommand(const std::vector<std::string>& args) {
  CommandLine cl = parseCommandLine(args, {"--min-contacts"});
  // analyse takes a folder; a name ending in .ini is not a case here.
  if (cl.caseFile) cl.positional.insert(cl.positional.begin(), *cl.caseFile);
  // parseCommandLine hands flags it does not know itself back as positionals, value included.
  std::vector<std::string> positional;
  int minContacts = kRattlerMinContacts;
  for (std::size_t k = 0; k < cl.positional.size(); ++k) {
    if (cl.positional[k] != "--min-contacts") {
      positional.push_back(cl.positional[k]);
      continue;
    }
    const auto v = k + 1 < cl.positional.size() ? io::parseReal(cl.positional[k + 1]) : std::nullopt;
    if (!v || *v != std::floor(*v) || *v < 1 || *v > 12)
      throw InputError("analyse: --min-contacts needs a whole number from 1 to 12");
    minContacts = static_cast<int>(*v);
    ++k;
  }
  if (cl.help || positional.size() != 1) {
    std::fputs(kAnalyseHelp, cl.help ? stdout : stderr);
    return cl.help ? 0 : 2;
  }
  const fs::path dir = positional[0];
  if (fs::exists(dir) && !fs::is_directory(dir))
    throw InputError(dir.string() + ": a file, not a run folder: shearjam analyse DIR takes the folder of a run");
  const fs::path runJson = dir / "run.json";
  if (!fs::exists(runJson)) throw InputError(dir.string() + ": not a shearjam run (no run.json)");
  const int particles = io::readJsonFields(runJson.string(), [&] { return io::readJsonFile(runJson, "run record").at("particles").get<int>(); });
  if (!fs::is_directory(dir / "snapshots"))
    throw InputError(dir.string() + ": the run has no snapshots/ folder to analyse");

  io::Json out = io::Json::object();
  out["min_contacts"] = minContacts;
  out["snapshots"] = snapshotCounts(dir / "snapshots", particles, minContacts);

  const int stages = stageCount(dir);
  const std::vector<StageAnalysis> analysis = analyseStages(dir, stages);
  io::Json stagesOut = io::Json::array();
  for (int s = 0; s < stages; ++s) {
    io::Json j = io::Json::object();
    j["stage"] = s;
    addStageAnalysis(j, analysis[s]);
    stagesOut.push_back(std::move(j));
    const StageAnalysis& a = analysis[s];
    if (a.averages)
      std::printf("stage %d\t<Z> %.4f\t<sigma_xy>/<P> %.4f\t<gdot> %.4g", s, a.averages->Z, a.averages->sigmaXYoverP,
                  a.averages->shearRate);
    else
      std::printf("stage %d\t(no time series)", s);
    if (a.network) std::printf("\tstressed %d (%d contacts)", a.network->stressedParticles, a.network->stressedContacts);
    std::printf("\n");
  }
  out["stages"] = std::move(stagesOut);
  io::writeFileAtomically(dir / "analysis.json", io::dumpJson(out, 1));

  if (fs::exists(dir / "summary.json")) {
    io::Json summary = io::readJsonFile(dir / "summary.json", "summary");
    io::readJsonFields((dir / "summary.json").string(), [&] {
      io::Json& old = summary.at("stages");
      for (std::size_t s = 0; s < old.size() && s < analysis.size(); ++s) addStageAnalysis(old[s], analysis[s]);
    });
    io::writeFileAtomically(dir / "summary.json", io::dumpJson(summary, 1));
  }
  return 0;
}

}  // namespace shearjam::app
