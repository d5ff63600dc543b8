#include "shearjam/integrate/IntegratorSettings.hpp"

namespace shearjam::integrate {

std::vector<ParameterDecl> integratorParameters() {
  return {realParameter("integrator", "rtol", "", "1e-4", 1e-14, 0.1, "relative tolerance"),
          integerParameter("integrator", "max_order", "5", 1, 5, "largest BDF order"),
          integerParameter("integrator", "max_nonlinear_iterations", "6", 1, 50,
                           "Newton iterations per step before a failure")};
}

}  // namespace shearjam::integrate
