#include "OdeLinearSolver.hpp"

#include <nvector/nvector_serial.h>

#include <cmath>
#include <new>

#include "shearjam/core/Errors.hpp"

namespace shearjam::integrate::detail {

namespace {

// ---- the linear solver ---------------------------------------------------------------------

struct SolverContent {
  CallbackContext* context = nullptr;
  sunindextype lastFlag = SUNLS_SUCCESS;
};

SolverContent& contentOf(SUNLinearSolver s) { return *static_cast<SolverContent*>(s->content); }

SUNLinearSolver_Type solverType(SUNLinearSolver) { return SUNLINEARSOLVER_DIRECT; }
SUNLinearSolver_ID solverId(SUNLinearSolver) { return SUNLINEARSOLVER_CUSTOM; }

int solverInitialize(SUNLinearSolver s) {
  contentOf(s).lastFlag = SUNLS_SUCCESS;
  return SUNLS_SUCCESS;
}

// Nothing to do: CVODE calls the linear system callback (OdeSystem::newtonSetup, which builds and
// factors the Newton matrix) immediately before every setup.
int solverSetup(SUNLinearSolver s, SUNMatrix) {
  contentOf(s).lastFlag = SUNLS_SUCCESS;
  return SUNLS_SUCCESS;
}

// x = M^-1 b. tol is meaningless for a direct solve (CVODE passes 0).
int solverSolve(SUNLinearSolver s, SUNMatrix, N_Vector x, N_Vector b, realtype /*tol*/) {
  SolverContent& content = contentOf(s);
  CallbackContext& context = *content.context;
  ++context.linearSolves;
  N_VScale(1.0, b, x);
  const int outcome = guardedCall(context, "Newton solve", std::nan(""),
                                  [&] { context.ode->newtonSolve(N_VGetArrayPointer(x)); });
  // CVODE's cvLsSolve maps PACKAGE_FAIL_REC to a recoverable failure (smaller step) and
  // PACKAGE_FAIL_UNREC to a fatal CV_LSOLVE_FAIL.
  content.lastFlag = outcome == 0   ? SUNLS_SUCCESS
                     : outcome > 0 ? SUNLS_PACKAGE_FAIL_REC
                                   : SUNLS_PACKAGE_FAIL_UNREC;
  return static_cast<int>(content.lastFlag);
}

sunindextype solverLastFlag(SUNLinearSolver s) { return contentOf(s).lastFlag; }

int solverSpace(SUNLinearSolver, long* realWords, long* integerWords) {
  *realWords = 0;
  *integerWords = 0;
  return SUNLS_SUCCESS;
}

int solverFree(SUNLinearSolver s) {
  if (!s) return SUNLS_SUCCESS;
  delete static_cast<SolverContent*>(s->content);
  s->content = nullptr;
  SUNLinSolFreeEmpty(s);
  return SUNLS_SUCCESS;
}

// ---- the placeholder matrix ----------------------------------------------------------------

void reportMisuse(SUNMatrix A, const char* operation) {
  auto* context = static_cast<CallbackContext*>(A->content);
  if (context)
    context->recordFailure(operation, std::nan(""),
                           "CVODE used the placeholder SUNMatrix, which has no storage", true);
}

SUNMatrix_ID placeholderId(SUNMatrix) { return SUNMATRIX_CUSTOM; }
SUNMatrix placeholderClone(SUNMatrix A) {
  reportMisuse(A, "SUNMatClone");
  return nullptr;
}
void placeholderDestroy(SUNMatrix A) {
  if (!A) return;
  A->content = nullptr;  // the callback context is not ours
  SUNMatFreeEmpty(A);
}
int placeholderZero(SUNMatrix A) {
  reportMisuse(A, "SUNMatZero");
  return SUNMAT_OPERATION_FAIL;
}
int placeholderCopy(SUNMatrix A, SUNMatrix) {
  reportMisuse(A, "SUNMatCopy");
  return SUNMAT_OPERATION_FAIL;
}
int placeholderScaleAdd(realtype, SUNMatrix A, SUNMatrix) {
  reportMisuse(A, "SUNMatScaleAdd");
  return SUNMAT_OPERATION_FAIL;
}
int placeholderScaleAddI(realtype, SUNMatrix A) {
  reportMisuse(A, "SUNMatScaleAddI");
  return SUNMAT_OPERATION_FAIL;
}
int placeholderMatvecSetup(SUNMatrix A) {
  reportMisuse(A, "SUNMatMatvecSetup");
  return SUNMAT_OPERATION_FAIL;
}
int placeholderMatvec(SUNMatrix A, N_Vector, N_Vector) {
  reportMisuse(A, "SUNMatMatvec");
  return SUNMAT_OPERATION_FAIL;
}
int placeholderSpace(SUNMatrix, long* realWords, long* integerWords) {
  *realWords = 0;
  *integerWords = 0;
  return SUNMAT_SUCCESS;
}

}  // namespace

SUNLinearSolver makeOdeLinearSolver(SUNContext sundials, CallbackContext* context) {
  SUNLinearSolver s = SUNLinSolNewEmpty(sundials);
  if (!s) throw NumericalError("SUNLinSolNewEmpty failed (out of memory)");
  s->content = new (std::nothrow) SolverContent{context, SUNLS_SUCCESS};
  if (!s->content) {
    SUNLinSolFreeEmpty(s);
    throw NumericalError("out of memory creating the Newton linear solver");
  }
  s->ops->gettype = solverType;
  s->ops->getid = solverId;
  s->ops->initialize = solverInitialize;
  s->ops->setup = solverSetup;
  s->ops->solve = solverSolve;
  s->ops->lastflag = solverLastFlag;
  s->ops->space = solverSpace;
  s->ops->free = solverFree;
  return s;
}

SUNMatrix makePlaceholderMatrix(SUNContext sundials, CallbackContext* context) {
  SUNMatrix A = SUNMatNewEmpty(sundials);
  if (!A) throw NumericalError("SUNMatNewEmpty failed (out of memory)");
  A->content = context;
  A->ops->getid = placeholderId;
  A->ops->clone = placeholderClone;
  A->ops->destroy = placeholderDestroy;
  A->ops->zero = placeholderZero;
  A->ops->copy = placeholderCopy;
  A->ops->scaleadd = placeholderScaleAdd;
  A->ops->scaleaddi = placeholderScaleAddI;
  A->ops->matvecsetup = placeholderMatvecSetup;
  A->ops->matvec = placeholderMatvec;
  A->ops->space = placeholderSpace;
  return A;
}

}  // namespace shearjam::integrate::detail
