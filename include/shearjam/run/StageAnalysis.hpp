#pragma once
// The per-stage analysis of a run folder, read from its files so that a finished run, a resumed
// one and an old run analysed later (shearjam analyse) all get the same numbers:
//  - time averages over the stage's rows of timeseries.tsv (analysis/TimeAverage.hpp), the
//    paper's numbers for unjammed stages (Figs. 3b, 5b, 6b);
//  - the stressed particles of the stage-end snapshot and the 36-bin orientation histogram of the
//    contacts between them (Fig. 4c), from NNNN_stage<k>_{jammed,end}.xyz and its .contacts.tsv.
#include <array>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "shearjam/analysis/StressedNetwork.hpp"
#include "shearjam/analysis/TimeAverage.hpp"
#include "shearjam/io/Json.hpp"
#include "shearjam/protocol/ShearProtocol.hpp"
#include "shearjam/protocol/ZminSampler.hpp"

namespace shearjam::app {

struct StageEndNetwork {
  std::string snapshot;  // file name of the stage-end snapshot
  int stressedParticles = 0;
  int stressedContacts = 0;
  std::array<int, kOrientationBins> orientationHistogram{};
};

struct StageAnalysis {
  std::optional<StageAverages> averages;  // absent for a stage with fewer than two rows
  std::optional<StageEndNetwork> network;  // absent when the stage-end snapshot is missing
};

// One entry per stage 0 .. stages - 1. InputError naming the file for unreadable files.
std::vector<StageAnalysis> analyseStages(const std::filesystem::path& runDir, int stages);

// Adds the analysis fields to a stage's summary object (keys listed in README.md, "Outputs").
void addStageAnalysis(io::Json& stage, const StageAnalysis& a);

// summary.json's "stages": each StageResult, its Z_min over the sampler's fixed strain interval
// (when a sampler is given), then the analysis of `runDir` (last, as `shearjam analyse` adds it).
io::Json summaryStagesJson(const std::vector<StageResult>& stages, const std::filesystem::path& runDir,
                           const ZminSampler* zmin = nullptr);

}  // namespace shearjam::app
