#pragma once
// The bulk stress of an evaluation split by source and by rate dependence, and the per-particle
// stresses (model.md §5). Computed from the explicit stresslet formulas (the model's own shear
// rate uses the equivalent dot-product form; a test checks that the two agree).
#include <vector>

#include "shearjam/core/SymTensor2.hpp"
#include "shearjam/dynamics/Evaluation.hpp"
#include "shearjam/dynamics/ModelView.hpp"

namespace shearjam {

struct StressBreakdown {
  // Every tensor in sigma0: the particle parts carry stressletToStress(A) = 6 pi / A (StressScale.hpp).
  SymTensor2 contact;      // (6 pi / A) sum of W over contacts
  SymTensor2 nonContact;   // (6 pi / A) sum of W of the optional direct forces (repulsion, ...; zero without)
  SymTensor2 lubrication;  // (6 pi / A) sum of stresslets (velocities and strain)
  SymTensor2 solvent;      // 2 gdot E_hat
  SymTensor2 rateIndependent;  // sigma_I: contacts, the other direct forces and the stresslets of V_c
  SymTensor2 unitRate;         // sigma_P: stresslets of V_h, R_SE:E_hat and the solvent at gdot = 1
  SymTensor2 total;
  // sigma^(i) = (6 pi / A) S_i, contacts split by radius: they add up to total - solvent, and
  // P^(i) = -tr sigma^(i) / 2 is the particle's share of the bulk pressure (model.md §5).
  std::vector<SymTensor2> perParticle;

  // P = -(sigma_xx + sigma_yy) / 2 (2D trace, model.md §5).
  Real pressure() const { return -0.5 * total.trace(); }
  Real particlePressure(std::size_t i) const { return -0.5 * perParticle[i].trace(); }
};

StressBreakdown computeStress(const ModelView& model, const Evaluation& e);

}  // namespace shearjam
