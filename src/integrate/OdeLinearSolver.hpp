#pragma once
// The SUNLinearSolver that hands CVODE's Newton solves to OdeSystem::newtonSolve, and the
// placeholder SUNMatrix CVODE insists on for a direct solver (internal header).
//
// Type SUNLINEARSOLVER_DIRECT, used together with CVodeSetLinSysFn: CVODE then calls our linear
// system callback (OdeSystem::newtonSetup) when it decides the Newton matrix must be rebuilt, keeps
// its own Jacobian-lagging heuristics, the fresh-Jacobian retry after a convergence failure and
// the 2/(1+gamrat) correction of solutions for a lagged gamma. The matrix-embedded type would lose
// those (numerics.md, "Newton solves").
#include <sundials/sundials_context.h>
#include <sundials/sundials_linearsolver.h>
#include <sundials/sundials_matrix.h>

#include "CvodeCallbacks.hpp"

namespace shearjam::integrate::detail {

// Owns only its ops and a small content block; the context must outlive it.
SUNLinearSolver makeOdeLinearSolver(SUNContext sundials, CallbackContext* context);

// A matrix with no storage. CVODE 6.4 requires a non-NULL SUNMatrix for a direct solver, but
// with a user linear system function it only passes it around (to the linsys callback and to
// SUNLinSolSetup/Solve): cvLsInitialize clones it into savedJ, and cvLsLinSys zeroes, copies and
// scales it, only for its own difference-quotient or CVodeSetJacFn paths. Every matrix operation
// of this placeholder therefore fails with a message: if a future CVODE ever used it, the run
// stops loudly instead of doing O(n^2) work on a dense stand-in. Its ID is SUNMATRIX_CUSTOM, for
// which CVODE has no difference-quotient Jacobian, so forgetting CVodeSetLinSysFn fails at the
// first step too ("No Jacobian constructor available for SUNMatrix type").
SUNMatrix makePlaceholderMatrix(SUNContext sundials, CallbackContext* context);

}  // namespace shearjam::integrate::detail
