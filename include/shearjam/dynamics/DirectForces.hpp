#pragma once
// The one loop over listed pairs and direct terms (physics/PairTerm.hpp): each pair's direct force
// and stresslet, computed once per evaluation and read by everything else (the velocity solve's
// F_c, the stress breakdown, the contacts file, the Newton matrix's rate row).
#include <array>
#include <vector>

#include <Eigen/Core>

#include "shearjam/core/SymTensor2.hpp"
#include "shearjam/physics/PairTerm.hpp"

namespace shearjam {

class ActiveTerms;

// The direct force on one listed pair, whole and by stress source.
struct PairDirectForce {
  PairVector total = PairVector::Zero();  // (F_i, T_i, F_j, T_j), summed over the acting terms in list order
  std::array<PairVector, kStressSources> bySource{};  // the same, per stress source
  std::array<SymTensor2, kStressSources> stresslet{};  // W = sym(r_ij, F_i) of each source's force (model.md §5)
  unsigned sources = 0;  // bit s set when a term of source s acts on the pair

  bool actedOn() const { return sources != 0; }
  bool actedOnBy(StressSource s) const { return (sources >> static_cast<int>(s)) & 1u; }
};

struct DirectForces {
  std::vector<PairDirectForce> pair;                    // aligned with the pair list
  std::array<SymTensor2, kStressSources> stressletSum{};  // sum of W over the pairs, per source
};

// Where a pair's spring is in the state: the slot of every listed pair and the springs' values
// (null slotOf: no springs, every pair without a slot).
struct SpringView {
  const std::vector<Index>* slotOf = nullptr;
  const Real* springs = nullptr;  // y + the first spring index
  PairState of(const PairGeometry& g, std::size_t k) const {
    const Index slot = slotOf ? (*slotOf)[k] : -1;
    return PairState{g, slot, slot >= 0 ? springs[slot] : Real(0)};
  }
};

// The direct forces of every listed pair, and F_c (size 3N) assembled from them source by source.
void sumDirectForces(const ActiveTerms& terms, const std::vector<PairGeometry>& pairs, const SpringView& springs,
                          DirectForces& out, Eigen::VectorXd& assembled);

// What the acting terms add to the Newton matrix for pair p.
PairForceJacobian directForceJacobian(const ActiveTerms& terms, const PairState& p);

}  // namespace shearjam
