#include "shearjam/integrate/IntegratorSettings.hpp"

namespace shearjam::integrate {

std::vector<ParameterDecl> integratorParameters() {
  return {realParameter("integrator", "rtol", "", "1e-4", 1e-14, 0.1, "relative tolerance"),
          integerParameter("integrator", "max_order", "5", 1, 5, "largest BDF order"),
          integerParameter("integrator", "max_nonlinear_iterations", "6", 1, 50,
                           "Newton iterations per step before a failure"),
          realParameter("integrator", "delta_gamma_setup", "", "0.3", 0.01, 10,
                        "relative change of h*beta_0 that triggers a Newton-matrix refactorisation"),
          integerParameter("integrator", "setup_frequency", "20", 1, 100000,
                           "steps between Newton-matrix refactorisations at most")};
}

}  // namespace shearjam::integrate
