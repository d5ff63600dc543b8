// shearjam analyse DIR: recompute the analysis of a run from its files (the snapshots' contact
// lists): non-rattler contact numbers and stressed-contact orientation histograms.
#include <cstdio>
#include <filesystem>
#include <utility>

#include "shearjam/analysis/Rattlers.hpp"
#include "shearjam/app/CaseSchema.hpp"
#include "shearjam/app/CommandLine.hpp"
#include "shearjam/app/Commands.hpp"
#include "shearjam/core/Errors.hpp"
#include "shearjam/io/AtomicFile.hpp"
#include "shearjam/io/CaseParser.hpp"
#include "shearjam/io/Json.hpp"
#include "shearjam/io/TsvTable.hpp"

namespace shearjam::app {

int analyseCommand(const std::vector<std::string>& args) {
  CommandLine cl = parseCommandLine(args, {});
  // analyse takes a folder; a name ending in .ini is not a case here.
  if (cl.caseFile) cl.positional.insert(cl.positional.begin(), *cl.caseFile);
  if (cl.help || cl.positional.size() != 1) {
    std::fputs("usage: shearjam analyse DIR\nRecomputes Z (rattlers removed) for every snapshot of a run and writes DIR/analysis.json.\n",
               cl.help ? stdout : stderr);
    return cl.help ? 0 : 2;
  }
  const std::filesystem::path dir = cl.positional[0];
  if (std::filesystem::exists(dir) && !std::filesystem::is_directory(dir))
    throw InputError(dir.string() + ": a file, not a run folder: shearjam analyse DIR takes the folder of a run");
  const std::filesystem::path runJson = dir / "run.json";
  if (!std::filesystem::exists(runJson)) throw InputError(dir.string() + ": not a shearjam run (no run.json)");
  const io::Json run = io::readJsonFile(runJson, "run record");
  const auto [particles, caseText] = io::readJsonFields(runJson.string(), [&] {
    return std::pair{run.at("particles").get<int>(), run.at("case").get<std::string>()};
  });
  const io::Case c = io::parseCaseText(caseText, runJson.string(), caseSchema());
  const bool frictional = c.offOrRealOrInfinity("effects", "friction").has_value();
  if (!std::filesystem::is_directory(dir / "snapshots"))
    throw InputError(dir.string() + ": the run has no snapshots/ folder to analyse");
  std::vector<std::filesystem::path> files;
  for (const auto& e : std::filesystem::directory_iterator(dir / "snapshots"))
    if (e.path().string().size() > 13 && e.path().string().rfind(".contacts.tsv") == e.path().string().size() - 13)
      files.push_back(e.path());
  std::sort(files.begin(), files.end());
  io::Json out = io::Json::array();
  for (const auto& f : files) {
    const io::TsvData t = io::readTsv(f);
    std::vector<PairIndex> contacts;
    const auto ci = t.column("i"), cj = t.column("j");
    for (std::size_t k = 0; k < ci.size(); ++k) contacts.push_back({static_cast<int>(ci[k]), static_cast<int>(cj[k])});
    const ContactCount count = countContacts(particles, contacts, rattlerThreshold(frictional));
    io::Json s = io::Json::object();
    s["snapshot"] = f.filename().string();
    s["contacts"] = contacts.size();
    s["Z"] = count.Z;
    s["rattlers"] = count.rattlers;
    out.push_back(std::move(s));
    std::printf("%s\tZ %.4f\trattlers %d\n", f.filename().c_str(), count.Z, count.rattlers);
  }
  io::writeFileAtomically(dir / "analysis.json", io::dumpJson(out, 1));
  return 0;
}

}  // namespace shearjam::app
