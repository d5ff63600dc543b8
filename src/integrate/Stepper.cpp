#include "shearjam/integrate/Stepper.hpp"

#include "shearjam/core/Errors.hpp"
#include "shearjam/integrate/CvodeIntegrator.hpp"
#include "shearjam/integrate/ExplicitEulerIntegrator.hpp"
#include "shearjam/integrate/FiniteDifferenceNewton.hpp"

namespace shearjam::integrate {
namespace {

// CVODE on the finite-difference Newton wrapper, which it owns (the wrapper must outlive the
// integrator that calls it, and the caller only holds the Stepper).
class FiniteDifferenceNewtonStepper final : public Stepper {
 public:
  FiniteDifferenceNewtonStepper(OdeSystem& ode, const IntegratorSettings& settings)
      : wrapper_(std::make_unique<FiniteDifferenceNewton>(ode)), cvode_(*wrapper_, settings) {}
  void initialize(Real t0, const Real* y0) override { cvode_.initialize(t0, y0); }
  StepResult step(Real tStop) override { return cvode_.step(tStop); }
  void restart(Real t, const Real* y) override { cvode_.restart(t, y); }
  const Real* state() const override { return cvode_.state(); }
  Real time() const override { return cvode_.time(); }
  SolverCounters counters() const override { return cvode_.counters(); }
  std::string largestLocalError() const override { return cvode_.largestLocalError(); }

 private:
  std::unique_ptr<FiniteDifferenceNewton> wrapper_;
  CvodeIntegrator cvode_;
};

}  // namespace

std::unique_ptr<Stepper> makeStepper(OdeSystem& ode, const IntegratorSettings& settings) {
  if (settings.method == Method::ExplicitEuler) return std::make_unique<ExplicitEulerIntegrator>(ode, settings);
  if (settings.newtonMatrix == NewtonMatrix::FiniteDifference) {
    if (ode.size() > FiniteDifferenceNewton::kMaxUnknowns)
      throw InputError("[integrator] newton_matrix = finite_difference: the system has " + std::to_string(ode.size()) +
                       " unknowns, the dense finite-difference matrix allows at most " +
                       std::to_string(FiniteDifferenceNewton::kMaxUnknowns));
    return std::make_unique<FiniteDifferenceNewtonStepper>(ode, settings);
  }
  return std::make_unique<CvodeIntegrator>(ode, settings);
}

}  // namespace shearjam::integrate
