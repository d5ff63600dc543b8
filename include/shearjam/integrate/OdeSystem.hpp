#pragma once
// The abstract ODE that the steppers (Stepper.hpp) integrate. It knows nothing of particles: the physics side
// (dynamics/StressControlledModel) implements it. Three callbacks, as in SUNDIALS' own examples
// (right-hand side, Newton linear system, roots), plus error weights and a per-step hook.
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "shearjam/core/Types.hpp"

namespace shearjam::integrate {

// What the system asks of the integrator after an accepted internal step.
struct StepRequest {
  // The right-hand side changed discontinuously at this time (or the state was edited in place):
  // CVodeReInit at the current time and state before going on.
  bool restart = false;
  // Upper bound for the next step size (<= 0: no bound).
  Real maxStep = 0;
  // The system took new held modes at this state (see lockModes): the right-hand side changed, so
  // an integrator that locates mode events restarts here.
  bool modesChanged = false;
};

class OdeSystem {
 public:
  virtual ~OdeSystem() = default;

  virtual Index size() const = 0;

  // ydot = f(t, y). Throw RecoverableError when a smaller step may cure the failure, anything
  // else for a fatal one.
  virtual void rhs(Real t, const Real* y, Real* ydot) = 0;

  // Prepare the Newton solve of M x = b with M ~ I - gamma J(t, y). When jacobianOk is true the
  // system may reuse the Jacobian data of its last evaluation and only rebuild M for the new gamma.
  // Returns true when the Jacobian data were (re)computed at this y (CVODE's jcur).
  virtual bool newtonSetup(Real t, const Real* y, Real gamma, bool jacobianOk) = 0;

  // Solve M x = b in place (b on entry, x on exit), M from the last newtonSetup.
  virtual void newtonSolve(Real* b) = 0;

  // Error weights w_i for CVODE's weighted RMS norm; the usual choice is 1 / (rtol |y_i| + atol_i),
  // but a system may measure positions in physical units instead (numerics.md, "Tolerances").
  virtual void errorWeights(const Real* y, Real rtol, Real* w) const = 0;

  // For explicit schemes: how fast the state moves at y with rates ydot, in the unit of the
  // displacement cap per step (IntegratorSettings::maxDisplacement). By default the largest |ydot_i|;
  // a system whose components have different units says which motion the cap bounds.
  virtual Real displacementRate(const Real* /*y*/, const Real* ydot) const {
    Real rate = 0;
    for (Index i = 0; i < size(); ++i) rate = std::max(rate, std::abs(ydot[i]));
    return rate;
  }

  // Root functions g_k(t, y); CVODE locates their sign changes. trajectoryRate is the derivative of
  // the computed trajectory at t (CVODE's interpolant, consistent with how the state moves), or null
  // where the stepper has none (explicit schemes): the system then uses its own rates at y.
  virtual Index numRoots() const { return 0; }
  virtual void roots(Real /*t*/, const Real* /*y*/, const Real* /*trajectoryRate*/, Real* /*g*/) {}
  // Per root: -1 only falling, +1 only rising, 0 both.
  virtual std::vector<int> rootDirections() const { return std::vector<int>(numRoots(), 0); }

  // Called after every accepted internal step with the new state.
  virtual StepRequest afterStep(Real /*t*/, const Real* /*y*/) { return {}; }

  // Located mode events. A system whose right-hand side has kinks at known surfaces of the state
  // can hold its modes (which side of each surface it evaluates) between accepted steps, so that
  // every step sees a smooth function. The integrator then asks after each step how far the state
  // lies outside the held modes, in units of the system's own tolerance for locating a crossing
  // (<= 0 inside), cuts the step back to the first crossing on its interpolant when that is above
  // 1, and calls afterStep there, where the system takes the new modes and asks for a restart.
  // lockModes(false): the integrator does not locate (explicit schemes); the system then follows
  // the state's own modes in every evaluation.
  virtual void lockModes(bool /*on*/) {}
  virtual bool locksModes() const { return false; }
  virtual Real modeExcursion(const Real* /*y*/, Real /*rtol*/) { return 0; }

  // What state component i is, for failure diagnostics ("x of particle 12").
  virtual std::string describeComponent(Index i) const { return "component " + std::to_string(i); }
};

}  // namespace shearjam::integrate
