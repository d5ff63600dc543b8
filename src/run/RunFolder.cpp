#include "shearjam/run/RunFolder.hpp"

#include <algorithm>

#include "shearjam/core/Errors.hpp"

namespace shearjam::app {
namespace {

// Everything a run writes at the top of its folder (analyse adds analysis.json).
const std::vector<std::string>& runFileNames() {
  static const std::vector<std::string> names{"run.json",      "checkpoint.json", "summary.json", "timeseries.tsv",
                                              "initial.conf",  "final.conf",      "failure.json", "last_good.conf",
                                              "analysis.json", "snapshots"};
  return names;
}

// A temporary of io::writeFileAtomically: ".<name>.tmp.<pid>.<n>", left by a process killed
// while writing.
bool isTemporaryOfARunFile(const std::string& name) {
  for (const std::string& f : runFileNames())
    if (name.rfind("." + f + ".tmp.", 0) == 0) return true;
  return false;
}

}  // namespace

std::vector<std::string> runFilesIn(const std::filesystem::path& dir) {
  std::vector<std::string> found;
  std::error_code error;
  if (!std::filesystem::is_directory(dir, error)) return found;
  for (const auto& entry : std::filesystem::directory_iterator(dir, error)) {
    const std::string name = entry.path().filename().string();
    const auto& names = runFileNames();
    if (std::find(names.begin(), names.end(), name) != names.end() || isTemporaryOfARunFile(name))
      found.push_back(name);
  }
  std::sort(found.begin(), found.end());
  return found;
}

void refuseFolderWithARun(const std::filesystem::path& dir) {
  std::error_code error;
  if (!std::filesystem::exists(dir / "run.json", error)) return;
  const std::vector<std::string> files = runFilesIn(dir);
  std::string list;
  for (std::size_t k = 0; k < files.size() && k < 6; ++k) list += (k ? ", " : "") + files[k];
  if (files.size() > 6) list += ", ...";
  throw InputError(dir.string() + " holds a run (" + list + "): continue it with shearjam run --resume " +
                   dir.string() + ", replace it with --overwrite, or choose another --out");
}

void removeStaleTemporaries(const std::filesystem::path& dir) {
  std::error_code error;
  for (const std::string& name : runFilesIn(dir))
    if (isTemporaryOfARunFile(name)) std::filesystem::remove(dir / name, error);
  // A snapshot's temporary: ".NNNN_label.xyz.tmp.<pid>.<n>" (or .contacts.tsv).
  if (!std::filesystem::is_directory(dir / "snapshots", error)) return;
  std::vector<std::filesystem::path> stale;
  for (const auto& entry : std::filesystem::directory_iterator(dir / "snapshots", error)) {
    const std::string name = entry.path().filename().string();
    if (name.size() > 1 && name[0] == '.' && name.find(".tmp.") != std::string::npos) stale.push_back(entry.path());
  }
  for (const auto& p : stale) std::filesystem::remove(p, error);
}

void clearRunFiles(const std::filesystem::path& dir) {
  for (const std::string& name : runFilesIn(dir)) std::filesystem::remove_all(dir / name);
}

}  // namespace shearjam::app
