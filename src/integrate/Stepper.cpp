#include "shearjam/integrate/Stepper.hpp"

#include "shearjam/integrate/CvodeIntegrator.hpp"
#include "shearjam/integrate/ExplicitEulerIntegrator.hpp"

namespace shearjam::integrate {

std::unique_ptr<Stepper> makeStepper(OdeSystem& ode, const IntegratorSettings& settings) {
  if (settings.method == Method::ExplicitEuler) return std::make_unique<ExplicitEulerIntegrator>(ode, settings);
  return std::make_unique<CvodeIntegrator>(ode, settings);
}

}  // namespace shearjam::integrate
