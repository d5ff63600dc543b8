#pragma once
// Where stresslets become stresses (model.md §2, §5). Forces are in F0 and lengths in a, so every
// stresslet (contact r F, lubrication) is in F0 a and (1/A) sum S is in F0/a^2. The stress unit is
// sigma0 = F0 / (6 pi a^2) (the solvent's 2 E_inf and the imposed stress are in it), so the particle
// part of every stress carries 6 pi / A. Every stress of the code (bulk stress by source, sigma_I and
// sigma_P of the stress control, its derivatives in the Newton matrix, per-particle stresses) goes
// through this one function.
#include <numbers>

#include "shearjam/core/Types.hpp"

namespace shearjam {

// sigma0 per (F0 a / a^2): 6 pi.
inline constexpr Real kStressletUnitInSigma0 = 6 * std::numbers::pi;

// Stress in sigma0 per unit stresslet (F0 a) in a cell of area A (a^2).
constexpr Real stressletToStress(Real area) { return kStressletUnitInSigma0 / area; }

}  // namespace shearjam
