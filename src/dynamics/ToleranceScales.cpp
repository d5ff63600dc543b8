#include "shearjam/dynamics/ToleranceScales.hpp"

#include <cmath>

namespace shearjam {

void fillErrorWeights(const StateLayout& layout, const ToleranceScales& scales, const std::vector<Real>& radius,
                      const SpringSlots& slots, Real boxHeight, Real rtol, Real* w) {
  Index counted = 3 * layout.particles + 1;
  for (Index s = 0; s < layout.springCapacity; ++s) counted += slots.owner(s).i >= 0 ? 1 : 0;
  // sum over counted components / counted = (sum over all, with this factor squared) / size.
  const Real undilute = std::sqrt(static_cast<Real>(layout.size()) / static_cast<Real>(counted));
  const Real position = undilute / (rtol * scales.position);
  for (Index i = 0; i < layout.particles; ++i) {
    w[layout.x(i)] = w[layout.y(i)] = position;
    w[layout.angle(i)] = position * radius[i];
  }
  // Free slots hold zero and relax; they keep a finite weight (CVODE needs positive weights) and
  // are left out of the count above.
  const Real spring = undilute / (rtol * scales.spring);
  for (Index s = 0; s < layout.springCapacity; ++s) w[layout.spring(s)] = spring;
  w[layout.strain()] = undilute * boxHeight / (rtol * scales.imageShift);
}

std::vector<ParameterDecl> toleranceParameters() {
  return {realParameter("integrator", "scale_position", "a", "1", 0, 1e3,
                        "absolute tolerance of the centres (and of the surface arc a_i theta) is rtol times this", true),
          realParameter("integrator", "scale_spring", "a", "1", 0, 1e3,
                        "absolute tolerance of the tangential springs is rtol times this", true),
          realParameter("integrator", "scale_image_shift", "a", "1", 0, 1e3,
                        "absolute tolerance of the strain is rtol times this over L_y (the image shift it causes)", true)};
}

}  // namespace shearjam
