#pragma once
// Regularised pairwise lubrication, model.md §3 (Mari et al., J. Rheol. 58, 1693 (2014), with the
// gap functions shifted to vanish at the cutoff so that R is continuous in the positions).
#include "shearjam/core/ParameterDecl.hpp"
#include "shearjam/core/SymTensor2.hpp"
#include "shearjam/physics/PairGeometry.hpp"
#include "shearjam/physics/PairTerm.hpp"
#include "shearjam/physics/PairVectors.hpp"
#include "shearjam/physics/ResistanceCoefficients.hpp"

namespace shearjam {

// The case-file keys this component owns (see docs/case-file.md); the defaults below come from them.
std::vector<ParameterDecl> lubricationParameters();

struct LubricationParameters {
  Real regularisation = declaredDefault(lubricationParameters(), "lubrication", "regularisation");  // delta
  // xi_c, reduced gap beyond which a pair does not interact
  Real cutoff = declaredDefault(lubricationParameters(), "lubrication", "cutoff");
};

struct GapFunctions {
  Real L1 = 0;    // 1/(xi_+ + delta) - 1/(xi_c + delta)
  Real Llog = 0;  // log((xi_c + delta)/(xi_+ + delta))
};

struct PairStresslets {
  SymTensor2 onI, onJ;
};

// The hydrodynamic term (`[effects] lubrication`): it enters R, R_FE:E_hat and the stresslets of the
// velocities, through its own interface below, not as a direct force.
class Lubrication final : public PairTerm {
 public:
  explicit Lubrication(LubricationParameters p);

  std::string_view name() const override { return "lubrication"; }
  Real reducedRange(Real) const override { return p_.cutoff; }

  const LubricationParameters& parameters() const { return p_; }
  bool interacts(const PairGeometry& g) const { return g.reducedGap < p_.cutoff; }
  // The gap functions at a pair's reduced gap (a log and two divisions): computed once per pair and
  // evaluation and handed to every law below (zero beyond the cutoff).
  GapFunctions gapFunctions(Real reducedGap) const;

  // The pair's 6x6 contribution to R (unknowns u_x, u_y, omega of i then j); f: the pair's
  // gapFunctions.
  PairMatrix resistance(const PairGeometry& g, const ResistanceCoefficients& c, const GapFunctions& f) const;
  // R_FE : E_hat, the force and torque on i and j at unit shear rate.
  PairVector strainForcing(const PairGeometry& g, const ResistanceCoefficients& c, const GapFunctions& f) const;
  // Stresslet of non-affine velocities v (V_i, Omega'_i, V_j, Omega'_j), without the strain part.
  PairStresslets velocityStresslet(const PairGeometry& g, const ResistanceCoefficients& c, const GapFunctions& f,
                                   const PairVector& v) const;
  // The strain part (R_SE : E_hat) of the stresslet at unit shear rate.
  PairStresslets strainStresslet(const PairGeometry& g, const ResistanceCoefficients& c, const GapFunctions& f) const;

 private:
  LubricationParameters p_;
  Real shiftedCutoff_, inverseShiftedCutoff_;  // xi_c + delta and its inverse, derived once
};

}  // namespace shearjam
