#pragma once
// Options for the steppers (CvodeIntegrator, ExplicitEulerIntegrator). Options that a case file can
// set take their defaults from the declarations of integratorParameters(), the ones the case schema
// shows; the others follow CVODE's own where CVODE has one. maxSteps does not: CVODE's default of
// 500 steps per call is far too low for this model (numerics.md, "Tolerances").
#include "shearjam/core/ParameterDecl.hpp"
#include "shearjam/core/Types.hpp"

#include <string>
#include <string_view>

namespace shearjam::integrate {

enum class Method {
  Bdf,           // CVODE, BDF with Newton (the default)
  ExplicitEuler  // forward Euler with a displacement cap per step: the paper's scheme, a baseline
};

// Where the BDF route's Newton matrix comes from.
enum class NewtonMatrix {
  System,           // OdeSystem::newtonSetup / newtonSolve (the default)
  FiniteDifference  // FiniteDifferenceNewton: a dense finite-difference Jacobian (verification)
};

// The case-file keys this component owns (see docs/case-file.md).
std::vector<ParameterDecl> integratorParameters();

// The Newton matrix named by a case file's [integrator] newton_matrix.
inline NewtonMatrix newtonMatrixNamed(const std::string& name) {
  return name == "finite_difference" ? NewtonMatrix::FiniteDifference : NewtonMatrix::System;
}

// What the BDF route does with the system's mode events (OdeSystem::lockModes).
enum class ModeEvents {
  Inside,  // no modes held: the kinks are crossed inside steps
  Located  // modes held between steps; each crossing located on the interpolant, and a restart there
};
// The tightest rtol at which "auto" still crosses the kinks inside steps. Measured
// (docs/performance.md, "Contact events"): at rtol 1e-4 a located event and its restart cost 2-3x
// the steps of crossing the kink under error control; at 1e-5 as many steps per event but 25 %
// fewer per unit strain (N = 128, 4 seeds); at 1e-8 and tighter located events win by far (the
// sigma = 0 stage at N = 64, rtol 1e-10: 4480 steps against 33727).
constexpr Real kLocatedEventsBelowRtol = 2e-5;
// [integrator] contact_events for relative tolerance rtol ("auto": by the measured crossover).
inline ModeEvents modeEventsNamed(const std::string& name, Real rtol) {
  if (name == "auto") return rtol < kLocatedEventsBelowRtol ? ModeEvents::Located : ModeEvents::Inside;
  return name == "located" ? ModeEvents::Located : ModeEvents::Inside;
}

// The method named by a case file's [integrator] method.
inline Method methodNamed(const std::string& name) { return name == "explicit_euler" ? Method::ExplicitEuler : Method::Bdf; }

// The declared default of [integrator] key.
inline double integratorDefault(std::string_view key) { return declaredDefault(integratorParameters(), "integrator", key); }

struct IntegratorSettings {
  Method method = methodNamed(declaredDefaultText(integratorParameters(), "integrator", "method"));
  // Explicit Euler: the largest displacement per step, in the units of OdeSystem::displacementRate
  // (for the suspension: a). The step is h = maxDisplacement / rate, within maxStep.
  Real maxDisplacement = integratorDefault("max_displacement");
  // Relative tolerance; handed to OdeSystem::errorWeights, which owns the absolute part.
  Real rtol = integratorDefault("rtol");
  // BDF order limit (1..5). Order 2 is as cheap as 5 at rtol >= 1e-5 and more robust on the
  // non-smooth model; order 5 wins at tight tolerances (numerics.md, "Tolerances").
  int maxOrder = static_cast<int>(integratorDefault("max_order"));
  NewtonMatrix newtonMatrix = newtonMatrixNamed(declaredDefaultText(integratorParameters(), "integrator", "newton_matrix"));
  // Step size bound for the whole run (0: none). OdeSystem::afterStep may tighten it per step.
  Real maxStep = 0;
  // Lower step size bound (0: none).
  Real minStep = 0;
  // Internal steps allowed per CVODE call (<= 0: no limit).
  long maxSteps = 1'000'000;
  // First step after initialize()/restart() (0: CVODE estimates it).
  Real initialStep = 0;
  // Newton iterations per nonlinear solve (CVODE's own default is 3).
  int maxNonlinearIterations = static_cast<int>(integratorDefault("max_nonlinear_iterations"));
  // Nonlinear-solver failures (CVODE's default 10) and error-test failures (CVODE's default 7)
  // allowed within one step. A spring that leaves contact switches its rate from v_t to the fast
  // relaxation -s/tau (tau = 1e-3 t0), a jump of ~1000 |s| that the step must shrink below
  // rtol * scale / jump to cross: at rtol 1e-7 that took more than 7 failures (CV_ERR_FAILURE at
  // h = 3e-7 from 0.043, N = 250, phi = 0.80, seed 5); 20 let it through. A step that passes
  // within 7 is unchanged by the larger limit.
  int maxConvergenceFailures = 10;
  int maxErrorTestFailures = 20;
  // Newton's convergence test: the weighted correction below this (CVODE's nonlinear convergence
  // coefficient, CVODE's own 0.1). Where contacts are stiff a state that passes it can still carry a
  // shear rate of 1e-7 at rest; the jam test reads the trajectory's rate instead, and 0.01 then
  // costs more per step for nothing measured (docs/performance.md, "Newton's convergence test").
  Real newtonConvergence = integratorDefault("newton_convergence");
  // A Newton iteration CVODE's test accepts fails instead when its correction shrank by less than
  // this factor since the previous one: the iteration cycles (a kink crossed between iterates) and
  // the small corrections of stiff contacts say nothing about the residual. 0: CVODE's test alone,
  // the default (measured: it removes some stalls, not all, at 8-14 % more steps per event).
  Real newtonMaxRate = integratorDefault("newton_max_rate");
  // Relative change of gamma = h * beta_0 beyond which CVODE refactorises the Newton matrix
  // (CVODE's default 0.3). Between refactorisations CVODE rescales the correction by the gamma
  // ratio, so a larger value trades Newton iterations for factorisations.
  Real deltaGammaMaxSetup = integratorDefault("delta_gamma_setup");
  // Step-size ratio after a Newton convergence failure (CVODE's eta_cf). Most failures of a
  // frictional suspension are kinks crossed inside the step, not a step too large for Newton's
  // convergence (docs/performance.md), so a milder cut than CVODE's 1/4 wastes fewer steps.
  Real stepRatioAfterNewtonFailure = integratorDefault("step_ratio_after_newton_failure");
  // Steps between Newton-matrix refactorisations at most (CVODE's default 20).
  long setupFrequency = static_cast<long>(integratorDefault("setup_frequency"));
  ModeEvents modeEvents =
      modeEventsNamed(declaredDefaultText(integratorParameters(), "integrator", "contact_events"), integratorDefault("rtol"));
  // First step after a located event, as a multiple of the last step (0: CVODE estimates it).
  Real eventStepRatio = integratorDefault("event_step_ratio");
};

}  // namespace shearjam::integrate
