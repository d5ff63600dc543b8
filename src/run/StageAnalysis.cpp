#include "shearjam/run/StageAnalysis.hpp"

#include <algorithm>
#include <cmath>

#include "shearjam/core/Errors.hpp"
#include "shearjam/io/ExtendedXyzReader.hpp"
#include "shearjam/io/TsvTable.hpp"
#include "shearjam/run/ResultJson.hpp"

namespace shearjam::app {
namespace fs = std::filesystem;

namespace {

// The rows of each stage, in time order, from timeseries.tsv.
std::vector<std::vector<StageSampleRow>> rowsByStage(const fs::path& file, int stages) {
  std::vector<std::vector<StageSampleRow>> out(stages);
  if (!fs::exists(file)) return out;
  const io::TsvData t = io::readTsv(file);
  const auto time = t.column("time"), strain = t.column("strain"), stage = t.column("stage"),
             Z = t.column("Z_nonrattler"), sigma = t.column("sigma_xy"), P = t.column("pressure");
  for (std::size_t k = 0; k < time.size(); ++k) {
    const int s = static_cast<int>(std::lround(stage[k]));
    if (s < 0 || s >= stages) continue;
    out[s].push_back({time[k], strain[k], Z[k], sigma[k], P[k]});
  }
  return out;
}

// The stage-end snapshot of stage s (the last one if a resumed run wrote it again): _jammed,
// _at_rest or _end (older runs named a zero-stress stage that stopped _jammed).
std::optional<fs::path> stageEndSnapshot(const fs::path& snapshots, int s) {
  if (!fs::is_directory(snapshots)) return std::nullopt;
  const std::string stage = "_stage" + std::to_string(s);
  std::vector<fs::path> found;
  for (const auto& e : fs::directory_iterator(snapshots)) {
    const std::string name = e.path().filename().string();
    const auto endsWith = [&](const std::string& tail) {
      return name.size() > tail.size() && name.compare(name.size() - tail.size(), tail.size(), tail) == 0;
    };
    if (endsWith(stage + "_jammed.xyz") || endsWith(stage + "_at_rest.xyz") || endsWith(stage + "_end.xyz"))
      found.push_back(e.path());
  }
  if (found.empty()) return std::nullopt;
  return *std::max_element(found.begin(), found.end());
}

StageEndNetwork networkOf(const fs::path& xyz) {
  const std::vector<double> pressure = io::readXyzColumn(xyz, "pressure");
  fs::path contactsFile = xyz;
  contactsFile.replace_extension(".contacts.tsv");
  const io::TsvData t = io::readTsv(contactsFile);
  const auto ci = t.column("i"), cj = t.column("j"), nx = t.column("nx"), ny = t.column("ny");
  std::vector<PairIndex> contacts;
  std::vector<Vec2> normals;
  const auto n = static_cast<double>(pressure.size());
  for (std::size_t k = 0; k < ci.size(); ++k) {
    if (!(ci[k] >= 0 && ci[k] < n && cj[k] >= 0 && cj[k] < n))
      throw InputError(contactsFile.string() + ": row " + std::to_string(k + 2) + ": particle index out of range");
    contacts.push_back({static_cast<int>(ci[k]), static_cast<int>(cj[k])});
    normals.push_back({nx[k], ny[k]});
  }
  const StressedNetwork net = findStressedNetwork(pressure, contacts, normals);
  return {xyz.filename().string(), net.stressedParticles, net.stressedContacts, net.orientationHistogram};
}

}  // namespace

std::vector<StageAnalysis> analyseStages(const fs::path& dir, int stages) {
  std::vector<StageAnalysis> out(stages);
  const auto rows = rowsByStage(dir / "timeseries.tsv", stages);
  for (int s = 0; s < stages; ++s) {
    out[s].averages = stageAverages(rows[s]);
    if (const auto snap = stageEndSnapshot(dir / "snapshots", s)) out[s].network = networkOf(*snap);
  }
  return out;
}

void addStageAnalysis(io::Json& stage, const StageAnalysis& a) {
  if (a.averages) {
    stage["Z_time_average"] = a.averages->Z;
    stage["sigma_xy_over_P_time_average"] = a.averages->sigmaXYoverP;
    stage["shear_rate_time_average"] = a.averages->shearRate;
    stage["Z_min_sampled"] = a.averages->Zmin;
  }
  if (a.network) {
    stage["stressed_particles"] = a.network->stressedParticles;
    stage["stressed_contacts"] = a.network->stressedContacts;
    stage["orientation_histogram"] = a.network->orientationHistogram;
    stage["stage_end_snapshot"] = a.network->snapshot;
  }
}

io::Json summaryStagesJson(const std::vector<StageResult>& stages, const fs::path& dir, const ZminSampler* zmin) {
  const std::vector<StageAnalysis> analysis = analyseStages(dir, static_cast<int>(stages.size()));
  io::Json a = io::Json::array();
  for (std::size_t s = 0; s < stages.size(); ++s) {
    io::Json j = stageResultJson(stages[s]);
    if (zmin) addZminSamples(j, zmin->stage(static_cast<int>(s)), zmin->interval());
    addStageAnalysis(j, analysis[s]);
    a.push_back(std::move(j));
  }
  return a;
}

}  // namespace shearjam::app
