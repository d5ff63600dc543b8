#pragma once
// Newton's convergence test: CVODE's own, plus a rejection of iterations that stopped contracting
// (internal header).
//
// CVODE accepts an iterate when its weighted correction, scaled by the estimated contraction rate
// capped at 1, is below the convergence tolerance. Where contacts are stiff the corrections are tiny
// even when the iteration does not converge: across a kink of the mu = inf laws the modified Newton
// iteration can cycle between the two sides with corrections of equal size (rate 1) that pass that
// test, and the accepted state then solves neither side's step (docs/performance.md, "Newton's
// convergence test"). An iteration whose correction shrank by less than maxRate is therefore a
// convergence failure, so CVODE refreshes the Newton matrix or cuts the step, as for any other.
#include <sundials/sundials_nonlinearsolver.h>

#include "shearjam/core/Types.hpp"

namespace shearjam::integrate::detail {

struct NewtonCycleTest {
  Real maxRate = 0;   // <= 0: CVODE's test alone
  Real roundoff = 0;  // weighted corrections below this are roundoff, their ratio noise
  long rejections = 0;

  // CVODE's test and its data, taken from the solver at install().
  SUNNonlinSolConvTestFn cvodeTest = nullptr;
  void* cvodeData = nullptr;
  Real previous = 0;  // the weighted norm of the last correction
};

// Puts `test` in front of the convergence test CVODE attached to `newton` (a SUNDIALS Newton
// solver, after CVodeSetNonlinearSolver). `test` must outlive the solver's use.
void installNewtonCycleTest(SUNNonlinearSolver newton, NewtonCycleTest& test);

}  // namespace shearjam::integrate::detail
