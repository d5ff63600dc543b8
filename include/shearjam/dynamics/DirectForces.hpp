#pragma once
// The direct terms on one listed pair (physics/PairTerm.hpp): the pair's direct force and stresslet,
// computed once per evaluation in the evaluation's pass over the pairs (ModelEvaluation.cpp) and
// read by everything else (the velocity solve's F_c, the stress breakdown, the contacts file, the
// Newton matrix's rate row).
#include <array>
#include <vector>

#include <Eigen/Core>

#include "shearjam/core/SymTensor2.hpp"
#include "shearjam/physics/PairTerm.hpp"

namespace shearjam {

class ActiveTerms;

inline std::array<PairVector, kStressSources> zeroPerSource() {
  std::array<PairVector, kStressSources> zero;
  zero.fill(PairVector::Zero());
  return zero;
}

// The direct force on one listed pair, whole and by stress source.
struct PairDirectForce {
  PairVector total = PairVector::Zero();  // (F_i, T_i, F_j, T_j), summed over the acting terms in list order
  // The same, per stress source (zeroed explicitly: value-initialising an Eigen vector leaves it
  // unset, and a record built afresh per pair would start from a stale one).
  std::array<PairVector, kStressSources> bySource = zeroPerSource();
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

// The acting terms' force on pair p, whole, by source and as stresslets, summed in list order,
// written over f (the pair's record, in place).
void directForceOn(const ActiveTerms& terms, const PairState& p, PairDirectForce& f);
// Add pair record f's part of source s to F_c (size 3N) and to the source's stresslet sum. F_c is
// summed source by source, each over the pairs in list order, so that the contacts' total is the
// same with or without other sources listed: the caller adds the contact source in its pass over
// the pairs and every other source in a sweep of its own after it.
void addDirectForce(const PairGeometry& g, const PairDirectForce& f, StressSource s, DirectForces& out,
                    Eigen::VectorXd& assembled);

// What the acting terms add to the Newton matrix for pair p.
PairForceJacobian directForceJacobian(const ActiveTerms& terms, const PairState& p);

}  // namespace shearjam
