#include "CvodeCallbacks.hpp"

#include <nvector/nvector_serial.h>

#include <cmath>
#include <sstream>

namespace shearjam::integrate::detail {

namespace {

CallbackContext& contextOf(void* userData) { return *static_cast<CallbackContext*>(userData); }
Real* dataOf(N_Vector v) { return N_VGetArrayPointer(v); }

}  // namespace

void CallbackContext::recordFailure(const char* what, Real t, const char* message,
                                    bool fatal) noexcept {
  try {
    std::ostringstream text;
    text.precision(10);
    text << what;
    if (std::isfinite(t)) text << " at t = " << t;
    text << ": " << message;
    callbackFailure = text.str();
    callbackFailureFatal = fatal;
  } catch (...) {
    // Out of memory while formatting: keep the return code, lose the text.
  }
}

int rhsCallback(realtype t, N_Vector y, N_Vector ydot, void* userData) noexcept {
  CallbackContext& context = contextOf(userData);
  ++context.rhsEvals;
  return guardedCall(context, "right-hand side", t,
                     [&] { context.ode->rhs(t, dataOf(y), dataOf(ydot)); });
}

const Real* trajectoryRateAt(CallbackContext& context, Real t) noexcept {
  // CVODE evaluates the roots at points of the step it has just taken (and at the start of the
  // first step, once its size is set), where its interpolant is defined.
  if (!context.cvodeMemory || !context.trajectoryRate) return nullptr;
  if (CVodeGetDky(context.cvodeMemory, t, 1, context.trajectoryRate) != CV_SUCCESS) return nullptr;
  const Real* rate = dataOf(context.trajectoryRate);
  const sunindextype n = N_VGetLength(context.trajectoryRate);
  for (sunindextype i = 0; i < n; ++i)
    if (!std::isfinite(rate[i])) return nullptr;
  return rate;
}

int rootCallback(realtype t, N_Vector y, realtype* g, void* userData) noexcept {
  CallbackContext& context = contextOf(userData);
  ++context.rootEvals;
  // CVODE treats any non-zero return of a root function as fatal (CV_RTFUNC_FAIL).
  return guardedCall(context, "root functions", t,
                     [&] { context.ode->roots(t, dataOf(y), trajectoryRateAt(context, t), g); });
}

int errorWeightCallback(N_Vector y, N_Vector w, void* userData) noexcept {
  CallbackContext& context = contextOf(userData);
  // CVODE's EwtFn gets no time; the integrator's report adds CVODE's current t.
  return guardedCall(context, "error weights", std::nan(""), [&] {
    context.ode->errorWeights(dataOf(y), context.rtol, dataOf(w));
    // CVODE uses the weights in every norm: a zero weight silently switches off error control of
    // that component and a negative or NaN one corrupts the norm, so refuse them here.
    const Real* weights = dataOf(w);
    const sunindextype n = N_VGetLength_Serial(w);
    for (sunindextype i = 0; i < n; ++i) {
      if (!(weights[i] > 0) || !std::isfinite(weights[i])) {
        std::ostringstream text;
        text << "error weight w[" << i << "] = " << weights[i] << " is not positive and finite";
        throw NumericalError(text.str());
      }
    }
  });
}

int linearSystemCallback(realtype t, N_Vector y, N_Vector /*fy*/, SUNMatrix /*A*/, booleantype jok,
                         booleantype* jcur, realtype gamma, void* userData, N_Vector /*tmp1*/,
                         N_Vector /*tmp2*/, N_Vector /*tmp3*/) noexcept {
  CallbackContext& context = contextOf(userData);
  // CVODE reads *jcur even when this callback fails (it counts Jacobian evaluations first).
  *jcur = SUNFALSE;
  return guardedCall(context, "Newton setup", t, [&] {
    const bool fresh = context.ode->newtonSetup(t, dataOf(y), gamma, jok != SUNFALSE);
    *jcur = fresh ? SUNTRUE : SUNFALSE;
    if (fresh) ++context.jacobianEvals;
  });
}

void errorHandlerCallback(int errorCode, const char* module, const char* function, char* message,
                          void* userData) noexcept {
  if (errorCode >= 0) return;  // warnings (CV_WARNING): the integrator is silent by design
  CallbackContext& context = contextOf(userData);
  try {
    context.cvodeError = std::string(module ? module : "?") + "/" + (function ? function : "?") +
                         ": " + (message ? message : "");
  } catch (...) {
  }
}

}  // namespace shearjam::integrate::detail
