#pragma once
// What the protocol drives: one time integrator over an OdeSystem, stepped one accepted step at a
// time. Two implementations: CvodeIntegrator (BDF, the default) and ExplicitEulerIntegrator (the
// paper's scheme, kept as a baseline). Knows nothing about particles.
#include <memory>
#include <string>
#include <vector>

#include "shearjam/core/Types.hpp"
#include "shearjam/integrate/IntegratorSettings.hpp"
#include "shearjam/integrate/OdeSystem.hpp"
#include "shearjam/integrate/SolverCounters.hpp"

namespace shearjam::integrate {

enum class StepStatus {
  Step,     // an internal step was taken (or the end of the last one reported)
  Root,     // a root function changed sign at t; see rootsFound
  StopTime  // t == tStop
};

struct StepResult {
  StepStatus status = StepStatus::Step;
  Real t = 0;
  // For a Root: per root function, +1 rising through zero, -1 falling, 0 not found. Empty otherwise.
  std::vector<int> rootsFound;
};

class Stepper {
 public:
  virtual ~Stepper() = default;

  // (Re)starts at (t0, y0) for ode.size() unknowns (call again when the size changed); counters are kept.
  virtual void initialize(Real t0, const Real* y0) = 0;
  // Advances by one accepted step without passing tStop (>= time()), then calls ode.afterStep and
  // honours its StepRequest.
  virtual StepResult step(Real tStop) = 0;
  // Goes on from (t, y) after a discontinuity of the right-hand side or an edit of the state
  // (y may be state()). Counts a restart.
  virtual void restart(Real t, const Real* y) = 0;

  virtual const Real* state() const = 0;  // y at time()
  virtual Real time() const = 0;          // time of the last returned state
  // The derivative of the computed trajectory at time() (an implicit stepper's interpolant: how the
  // state it returns actually moves), or false where the stepper has none (explicit schemes, no
  // step since the last restart).
  virtual bool trajectoryRate(Real* /*out*/) const { return false; }
  virtual SolverCounters counters() const = 0;
  // Which component dominates the last step's weighted local error estimate, in the system's words
  // (OdeSystem::describeComponent): what limits the step. Empty where the stepper has no estimate.
  virtual std::string largestLocalError() const { return {}; }
};

// The stepper that settings.method names.
std::unique_ptr<Stepper> makeStepper(OdeSystem& ode, const IntegratorSettings& settings);

}  // namespace shearjam::integrate
