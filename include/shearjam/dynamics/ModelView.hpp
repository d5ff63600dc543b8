#pragma once
// What the readers of an evaluation need of the model, by const reference: the Newton system, the
// stress breakdown and the sample take this view, which the model builds (StressControlledModel::
// view), and never the model itself, so no helper of the model depends on it (architecture.md,
// "The model's view").
#include <vector>

#include "shearjam/dynamics/ActiveTerms.hpp"
#include "shearjam/dynamics/ResistanceMatrix.hpp"
#include "shearjam/dynamics/StateStore.hpp"
#include "shearjam/geometry/LeesEdwardsBox.hpp"
#include "shearjam/physics/ResistanceCoefficients.hpp"

namespace shearjam {

struct ModelView {
  const LeesEdwardsBox& box;
  const ActiveTerms& terms;
  // The state layout, the listed pairs' spring slots and the slots' modes.
  const StateStore& state;
  // R as last assembled (at the latest evaluation) and the particle ordering of its factorisation.
  const ResistanceMatrix& resistance;
  // Per listed pair, with lubrication only.
  const std::vector<ResistanceCoefficients>& coefficients;

  const StateLayout& layout() const { return state.layout(); }
};

}  // namespace shearjam
