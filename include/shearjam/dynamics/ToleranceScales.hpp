#pragma once
// The error weights of the ODE state (numerics.md "Tolerances and counters"). Every absolute
// tolerance is rtol times a scale, one scale per state block, so that tightening rtol tightens every
// block: a fixed absolute part stops rtol from mattering once rtol drops below it, and then a
// convergence study measures nothing.
//
// The scales make one unit of weighted error mean the same thing in every block: a displacement of
// `position` (in a, the small radius) of a centre. Spring states are lengths too (the tangential
// displacement at the contact) and get the same kind of scale; an angle error moves a particle's
// surface by a_i times it, so it is weighed as that arc length; a strain error moves every image
// pair by L_y times it, so the strain's scale is `imageShift / L_y`, a property of the box, not of
// |gamma|.
//
// CVODE's norm is the RMS over the whole state vector. Free spring slots (up to half the spring
// block, and zero) would dilute it; the weights are rescaled so that the norm is the RMS over the
// counted components only: the 3N particle coordinates, the spring slots that belong to a listed
// pair, and the strain.
#include <vector>

#include "shearjam/core/ParameterDecl.hpp"
#include "shearjam/dynamics/SpringSlots.hpp"
#include "shearjam/dynamics/StateLayout.hpp"

namespace shearjam {

// The case-file keys of the scales (see docs/case-file.md); the defaults below come from them.
std::vector<ParameterDecl> toleranceParameters();

struct ToleranceScales {
  Real position = declaredDefault(toleranceParameters(), "integrator", "scale_position");  // a
  Real spring = declaredDefault(toleranceParameters(), "integrator", "scale_spring");      // a
  // a: the strain's tolerance is rtol imageShift / L_y
  Real imageShift = declaredDefault(toleranceParameters(), "integrator", "scale_image_shift");
};

// w (length layout.size()) for the relative tolerance rtol. `radius` per particle; `slots` says
// which spring slots a listed pair owns; boxHeight L_y.
void fillErrorWeights(const StateLayout& layout, const ToleranceScales& scales, const std::vector<Real>& radius,
                      const SpringSlots& slots, Real boxHeight, Real rtol, Real* w);


}  // namespace shearjam
