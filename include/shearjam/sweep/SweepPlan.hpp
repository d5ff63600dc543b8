#pragma once
// A sweep file ([sweep] section) expanded into one resolved case per run, and the manifest that
// lists them. The manifest is plain data (manifest.tsv, one task per row) so that the local worker
// pool and a Slurm job array (scripts/slurm-sweep.sh) run the same tasks the same way:
//   DIR/manifest.tsv, DIR/cases/<name>.ini (each run's whole case), DIR/runs/<name>/ (its results).
#include <filesystem>
#include <string>
#include <vector>

namespace shearjam::app {

struct SweepTask {
  int index = 0;
  std::string name;  // N<particles>_phi<phi>_mu<friction>_seed<seed>, from the values as written
  std::string particles, areaFraction, friction, seed;
  std::string caseText;  // the resolved case (Case::toIni)
};

// Every combination of the listed values (particles x area_fraction x friction x seed), each
// checked as a case: a bad value is an InputError naming the sweep file, [sweep], the key and the
// value.
std::vector<SweepTask> expandSweep(const std::filesystem::path& sweepFile);

// Writes DIR/manifest.tsv and DIR/cases/*.ini (atomically); creates DIR/runs and DIR/logs.
void writeManifest(const std::filesystem::path& dir, const std::vector<SweepTask>& tasks);

// The tasks of DIR/manifest.tsv (without the case texts, which are in DIR/cases).
std::vector<SweepTask> readManifest(const std::filesystem::path& dir);

inline std::filesystem::path taskCase(const std::filesystem::path& dir, const SweepTask& t) {
  return dir / "cases" / (t.name + ".ini");
}
inline std::filesystem::path taskRun(const std::filesystem::path& dir, const SweepTask& t) { return dir / "runs" / t.name; }

}  // namespace shearjam::app
