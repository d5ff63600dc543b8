// shearjam analyse DIR: recompute the analysis of a run from its files (the snapshots' contact
// lists): non-rattler contact numbers and stressed-contact orientation histograms.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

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
  const CommandLine cl = parseCommandLine(args, {});
  if (cl.help || cl.positional.size() != 1) {
    std::fputs("usage: shearjam analyse DIR\nRecomputes Z (rattlers removed) for every snapshot of a run and writes DIR/analysis.json.\n",
               cl.help ? stdout : stderr);
    return cl.help ? 0 : 2;
  }
  const std::filesystem::path dir = cl.positional[0];
  const std::filesystem::path runJson = dir / "run.json";
  if (!std::filesystem::exists(runJson)) throw InputError(dir.string() + ": not a shearjam run (no run.json)");
  std::ifstream in(runJson);
  std::stringstream ss;
  ss << in.rdbuf();
  const io::JsonValue run = io::parseJson(ss.str(), runJson.string());
  const int particles = static_cast<int>(run.at("particles").asNumber());
  const io::Case c = io::parseCaseText(run.at("case").asString(), runJson.string(), caseSchema());
  const bool frictional = c.offOrRealOrInfinity("effects", "friction").has_value();
  if (!std::filesystem::is_directory(dir / "snapshots"))
    throw InputError(dir.string() + ": the run has no snapshots/ folder to analyse");
  std::vector<std::filesystem::path> files;
  for (const auto& e : std::filesystem::directory_iterator(dir / "snapshots"))
    if (e.path().string().size() > 13 && e.path().string().rfind(".contacts.tsv") == e.path().string().size() - 13)
      files.push_back(e.path());
  std::sort(files.begin(), files.end());
  io::JsonValue out = io::JsonValue::array();
  for (const auto& f : files) {
    const io::TsvData t = io::readTsv(f);
    std::vector<PairIndex> contacts;
    const auto ci = t.column("i"), cj = t.column("j");
    for (std::size_t k = 0; k < ci.size(); ++k) contacts.push_back({static_cast<int>(ci[k]), static_cast<int>(cj[k])});
    const ContactCount count = countContacts(particles, contacts, rattlerThreshold(frictional));
    io::JsonValue s = io::JsonValue::object();
    s.set("snapshot", f.filename().string());
    s.set("contacts", static_cast<double>(contacts.size()));
    s.set("Z", count.Z);
    s.set("rattlers", count.rattlers);
    out.append(s);
    std::printf("%s\tZ %.4f\trattlers %d\n", f.filename().c_str(), count.Z, count.rattlers);
  }
  io::writeFileAtomically(dir / "analysis.json", out.dump(1));
  return 0;
}

}  // namespace shearjam::app
