#pragma once
// One observation of the running simulation, as the protocol hands it to its observers.
#include <vector>

#include "shearjam/analysis/Rattlers.hpp"
#include "shearjam/dynamics/Evaluation.hpp"
#include "shearjam/dynamics/ModelView.hpp"
#include "shearjam/dynamics/StressBreakdown.hpp"
#include "shearjam/integrate/SolverCounters.hpp"

namespace shearjam {

struct Sample {
  Real time = 0;
  int stage = 0;
  Real stageStrain = 0;       // strain accumulated in this stage
  const Evaluation* evaluation = nullptr;
  StressBreakdown stress;
  std::vector<PairIndex> contacts;  // pairs in contact
  std::vector<Vec2> contactNormals;
  ContactCount count;
  Real maxOverlap = 0;
  integrate::SolverCounters counters;
  long factorizations = 0;
};

// Build the observation of an evaluation (contacts, rattlers, stresses); the caller adds the
// solver's counters and factorisations, which are the run's, not the model's.
Sample makeSample(const ModelView& model, const Evaluation& e, Real time, int stage, Real stageStrain);
// Only the contacts and the rattler-free contact number (cheap: no stresses).
ContactCount contactNumber(const Evaluation& e);

}  // namespace shearjam
