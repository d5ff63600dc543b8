#include "shearjam/integrate/IntegratorSettings.hpp"

namespace shearjam::integrate {

std::vector<ParameterDecl> integratorParameters() {
  const ParameterDecl method = choiceParameter(
      "integrator", "method", "bdf", {"bdf", "explicit_euler"},
      "bdf: CVODE's adaptive BDF with Newton (KLU); explicit_euler: forward Euler with the step capped by "
      "max_displacement, the paper's scheme, kept as a baseline (the tolerance keys do not apply)");
  return {method,
          realParameter("integrator", "max_displacement", "a", "1e-3", 0, 1,
                        "explicit_euler: largest relative displacement per step (non-affine motion, springs, "
                        "shear across the largest particle)", true),
          realParameter("integrator", "explicit_max_step", "t0", "0", 0, {},
                        "explicit_euler: largest step; 0 means 1.5 / k_n (0.01 without contacts). The cap alone is "
                        "unstable once the motion stops (k_n = 150, phi = 0.86: a limit cycle at h = 0.039, none "
                        "at 0.02), and forward Euler's stability limit scales as 1 / k_n"),
          realParameter("integrator", "rtol", "", "1e-4", 1e-14, 0.1, "relative tolerance"),
          integerParameter("integrator", "max_order", "5", 1, 5, "largest BDF order"),
          choiceParameter("integrator", "newton_matrix", "system", {"system", "finite_difference"},
                          "bdf: system: the model's sparse Newton matrix (KLU); finite_difference: a dense Jacobian "
                          "of the right-hand side by central differences, LU-factorised, to check the Newton "
                          "matrix's approximations (small systems only: at most 4000 unknowns)"),
          integerParameter("integrator", "max_nonlinear_iterations", "6", 1, 50,
                           "Newton iterations per step before a failure"),
          realParameter("integrator", "newton_convergence", "", "0.1", 1e-4, 1,
                        "bdf: Newton stops when its correction is below this fraction of the local error "
                        "tolerance (CVODE's nonlinear convergence coefficient). With the jam test on the "
                        "trajectory's rate neither 0.1 nor 0.01 left a stall measured, and 0.01 costs about "
                        "30 % more per step (docs/performance.md, \"Newton's convergence test\")"),
          realParameter("integrator", "newton_max_rate", "", "0", 0, 10,
                        "bdf: an iteration that passes Newton's convergence test fails instead when its "
                        "correction shrank by less than this factor since the previous iteration (it cycles "
                        "across a kink of the contact laws); 0 keeps CVODE's test alone. 0.5 removed two "
                        "stalls at k_n = 500 for 8-14 % more steps per event, but not every stall "
                        "(docs/performance.md, \"Newton's convergence test\")"),
          realParameter("integrator", "delta_gamma_setup", "", "0.3", 0.01, 10,
                        "relative change of h*beta_0 that triggers a Newton-matrix refactorisation"),
          realParameter("integrator", "step_ratio_after_newton_failure", "", "0.25", 0.05, 0.95,
                        "bdf: the step is multiplied by this after a Newton convergence failure (CVODE's eta_cf, "
                        "default 0.25); 0.5 took 30 % fewer steps in flowing mu = inf runs (docs/performance.md)"),
          integerParameter("integrator", "setup_frequency", "20", 1, 100000,
                           "steps between Newton-matrix refactorisations at most"),
          choiceParameter("integrator", "contact_events", "auto", {"auto", "located", "inside"},
                          "bdf, mu = inf: located: every contact onset, opening and end of the engagement ramp is "
                          "located on the step's interpolant and the integrator restarts there, the laws held "
                          "smooth in between; inside: the kinks are crossed inside steps under error control; "
                          "auto: located for rtol < 2e-5, inside otherwise (measured, docs/performance.md)"),
          realParameter("integrator", "event_step_ratio", "", "1", 0, 10,
                        "bdf: the first step after a located contact event, as a multiple of the last step "
                        "(0: CVODE's own estimate)")};
}

}  // namespace shearjam::integrate
