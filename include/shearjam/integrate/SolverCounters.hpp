#pragma once
// Work counters of one integration, accumulated across CVodeReInit (which zeroes CVODE's own
// counters, numerics.md "Friction and switches") and across re-creation of the CVODE memory.
namespace shearjam::integrate {

struct SolverCounters {
  long steps = 0;                 // accepted internal steps
  long rhs_evals = 0;             // calls of OdeSystem::rhs (counted in the callback: exact)
  long linear_setups = 0;         // Newton matrix setups (calls of OdeSystem::newtonSetup)
  long nonlinear_iterations = 0;  // Newton iterations
  long nonlinear_failures = 0;    // Newton convergence failures
  long error_test_failures = 0;   // local error test failures
  long root_evals = 0;            // calls of OdeSystem::roots (counted in the callback)
  long restarts = 0;              // CVodeReInit calls (restart(), or StepRequest::restart)
  long jacobian_evals = 0;        // newtonSetup calls that reported fresh Jacobian data (jcur)
  long linear_solves = 0;         // calls of OdeSystem::newtonSolve
  long located_events = 0;        // steps cut back to a located mode event (OdeSystem::modeExcursion)
  long newton_cycles = 0;         // Newton iterations CVODE accepted but whose corrections stopped
                                  // shrinking: counted as convergence failures (NewtonCycleTest.hpp)

  SolverCounters& operator+=(const SolverCounters& o) {
    steps += o.steps;
    rhs_evals += o.rhs_evals;
    linear_setups += o.linear_setups;
    nonlinear_iterations += o.nonlinear_iterations;
    nonlinear_failures += o.nonlinear_failures;
    error_test_failures += o.error_test_failures;
    root_evals += o.root_evals;
    restarts += o.restarts;
    jacobian_evals += o.jacobian_evals;
    linear_solves += o.linear_solves;
    located_events += o.located_events;
    newton_cycles += o.newton_cycles;
    return *this;
  }
  friend SolverCounters operator+(SolverCounters a, const SolverCounters& b) { return a += b; }
  // The work between two readings of the same growing counters.
  friend SolverCounters operator-(SolverCounters a, const SolverCounters& b) {
    a.steps -= b.steps;
    a.rhs_evals -= b.rhs_evals;
    a.linear_setups -= b.linear_setups;
    a.nonlinear_iterations -= b.nonlinear_iterations;
    a.nonlinear_failures -= b.nonlinear_failures;
    a.error_test_failures -= b.error_test_failures;
    a.root_evals -= b.root_evals;
    a.restarts -= b.restarts;
    a.jacobian_evals -= b.jacobian_evals;
    a.linear_solves -= b.linear_solves;
    a.located_events -= b.located_events;
    a.newton_cycles -= b.newton_cycles;
    return a;
  }
  bool operator==(const SolverCounters&) const = default;
};

}  // namespace shearjam::integrate
