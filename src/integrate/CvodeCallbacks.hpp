#pragma once
// The C callbacks CVODE calls, and the context they share (internal header).
//
// Every callback is noexcept: an exception must not unwind through CVODE's C frames. They map
// RecoverableError to +1 (CVODE retries with a smaller step) and any other exception to -1
// (fatal), and keep "what failed, at which t" so the integrator can report it.
#include <cvode/cvode.h>
#include <cvode/cvode_ls.h>

#include <exception>
#include <string>

#include "shearjam/core/Errors.hpp"
#include "shearjam/core/Types.hpp"
#include "shearjam/integrate/OdeSystem.hpp"

namespace shearjam::integrate::detail {

struct CallbackContext {
  OdeSystem* ode = nullptr;
  Real rtol = 0;
  // The CVODE memory and a vector for its interpolant's derivative, passed to the root functions
  // as the trajectory's rate (OdeSystem::roots); null before the memory exists.
  void* cvodeMemory = nullptr;
  N_Vector trajectoryRate = nullptr;

  // Counted here because CVODE cannot see them (jacobian_evals, linear_solves) or because
  // counting them here is exact across restarts without bookkeeping (rhs, roots).
  long rhsEvals = 0, rootEvals = 0, jacobianEvals = 0, linearSolves = 0;

  // Last exception caught in a callback since clearFailures(), e.g. "rhs at t = 0.5: ...".
  std::string callbackFailure;
  bool callbackFailureFatal = false;
  // Last error CVODE reported through its error handler ("CVODE/CVode: At t = ...").
  std::string cvodeError;

  void clearFailures() {
    callbackFailure.clear();
    callbackFailureFatal = false;
    cvodeError.clear();
  }
  void recordFailure(const char* what, Real t, const char* message, bool fatal) noexcept;
};

// Runs f, mapping exceptions to CVODE's return-code convention (0 / +1 / -1).
template <class F>
int guardedCall(CallbackContext& context, const char* what, Real t, F&& f) noexcept {
  try {
    f();
    return 0;
  } catch (const RecoverableError& e) {
    context.recordFailure(what, t, e.what(), false);
    return 1;
  } catch (const std::exception& e) {
    context.recordFailure(what, t, e.what(), true);
    return -1;
  } catch (...) {
    context.recordFailure(what, t, "unknown exception", true);
    return -1;
  }
}

int rhsCallback(realtype t, N_Vector y, N_Vector ydot, void* userData) noexcept;
int rootCallback(realtype t, N_Vector y, realtype* g, void* userData) noexcept;
// The derivative of CVODE's interpolant at t (in context.trajectoryRate), or null where it has none.
const Real* trajectoryRateAt(CallbackContext& context, Real t) noexcept;
int errorWeightCallback(N_Vector y, N_Vector w, void* userData) noexcept;
int linearSystemCallback(realtype t, N_Vector y, N_Vector fy, SUNMatrix A, booleantype jok,
                         booleantype* jcur, realtype gamma, void* userData, N_Vector tmp1,
                         N_Vector tmp2, N_Vector tmp3) noexcept;
void errorHandlerCallback(int errorCode, const char* module, const char* function, char* message,
                          void* userData) noexcept;

}  // namespace shearjam::integrate::detail
