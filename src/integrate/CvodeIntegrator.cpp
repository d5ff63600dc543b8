#include "shearjam/integrate/CvodeIntegrator.hpp"

#include <cvode/cvode.h>
#include <cvode/cvode_ls.h>
#include <nvector/nvector_serial.h>
#include <sunnonlinsol/sunnonlinsol_newton.h>

#include <algorithm>
#include <cstdlib>
#include <cmath>
#include <cstring>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "CvodeCallbacks.hpp"
#include "NewtonCycleTest.hpp"
#include "OdeLinearSolver.hpp"
#include "SundialsHandles.hpp"
#include "shearjam/core/Errors.hpp"

namespace shearjam::integrate {

namespace {

std::string flagName(int flag) {
  char* name = CVodeGetReturnFlagName(flag);  // malloc'ed by CVODE
  std::string result = name ? name : "CV_UNKNOWN";
  std::free(name);
  return result;
}

// Smallest positive bound, 0 when neither is positive.
Real tighterBound(Real a, Real b) {
  if (a > 0 && b > 0) return std::min(a, b);
  return a > 0 ? a : (b > 0 ? b : 0);
}

}  // namespace

struct CvodeIntegrator::Impl {
  Impl(OdeSystem& system, IntegratorSettings s) : ode(system), settings(s) {
    callbacks.ode = &ode;
    callbacks.rtol = settings.rtol;
    cycleTest.maxRate = settings.newtonMaxRate;
    cycleTest.roundoff = 100 * std::numeric_limits<Real>::epsilon() / settings.rtol;
    linearSolver.reset(detail::makeOdeLinearSolver(sundials.get(), &callbacks));
    placeholder.reset(detail::makePlaceholderMatrix(sundials.get(), &callbacks));
  }

  OdeSystem& ode;
  IntegratorSettings settings;

  // Declaration order is destruction order reversed: CVODE memory first, the context last.
  detail::ContextHandle sundials;
  detail::CallbackContext callbacks;
  detail::LinearSolverHandle linearSolver;
  detail::MatrixHandle placeholder;
  detail::NVectorHandle y, scratch, rate;  // rate: the interpolant's derivative (the root functions')
  detail::NewtonCycleTest cycleTest;
  detail::NonlinearSolverHandle newton;  // CVODE does not own it: freed after the memory
  detail::CvodeMemoryHandle cvode;

  Index n = 0;
  Real t = 0;
  Real requestedMaxStep = 0;  // from the last StepRequest
  Real appliedMaxStep = -1;   // what CVODE was told (-1: nothing yet)
  long restarts = 0;
  long locatedEvents = 0;
  // The bound shrank since the last step: the step CVODE has already planned may exceed it.
  bool boundTightened = false;
  long stalledSteps = 0;  // consecutive steps that left t unchanged (h below roundoff)
  // The last callback failure of the steps since t last advanced: a stall's cause is often a
  // failure several step() calls back (each call clears the callbacks' own record).
  std::string failureWhileStalled;
  // The last state returned (at t): what a failed root evaluation goes back to. CVODE has already
  // advanced its history when it evaluates the roots at a step's end, so it cannot retry itself.
  std::vector<Real> lastReturned;
  int rootRetries = 0;  // consecutive recoverable root-function failures
  static constexpr int kMaxRootRetries = 4;
  Real retryMaxStep = 0;  // a bound for the retried step (0: none)
  static constexpr long kMaxStalledSteps = 10;  // as CVODE's default number of such warnings
  // CVODE's own counters from CVODE runs that ended (CVodeReInit zeroes them, numerics.md
  // "Friction and switches"; so does re-creation).
  SolverCounters retired;

  void requireMemory(const char* operation) const {
    if (!cvode) throw std::logic_error(std::string("CvodeIntegrator::") + operation +
                                       " before initialize()");
  }

  // Throws NumericalError for a failed CVODE setup call.
  void check(int flag, const char* call) const {
    if (flag >= 0) return;
    std::string message = std::string(call) + " failed: " + flagName(flag);
    if (!callbacks.cvodeError.empty()) message += ": " + callbacks.cvodeError;
    throw NumericalError(message);
  }

  SolverCounters liveCounters() const {
    SolverCounters c;
    if (!cvode) return c;
    void* mem = cvode.get();
    CVodeGetNumSteps(mem, &c.steps);
    CVodeGetNumLinSolvSetups(mem, &c.linear_setups);
    CVodeGetNumNonlinSolvIters(mem, &c.nonlinear_iterations);
    CVodeGetNumNonlinSolvConvFails(mem, &c.nonlinear_failures);
    CVodeGetNumErrTestFails(mem, &c.error_test_failures);
    return c;
  }

  void applyMaxStep() {
    const Real bound = tighterBound(tighterBound(settings.maxStep, requestedMaxStep), retryMaxStep);
    if (!cvode || bound == appliedMaxStep) return;
    check(CVodeSetMaxStep(cvode.get(), bound), "CVodeSetMaxStep");  // 0 means no bound
    if (bound > 0 && (appliedMaxStep <= 0 || bound < appliedMaxStep)) boundTightened = true;
    appliedMaxStep = bound;
  }

  void createMemory(Real t0) {
    void* mem = CVodeCreate(CV_BDF, sundials.get());
    if (!mem) throw NumericalError("CVodeCreate failed (out of memory)");
    cvode.reset(mem);
    callbacks.cvodeMemory = mem;
    appliedMaxStep = -1;
    // Silence CVODE's own printing but keep its messages for our exceptions.
    check(CVodeSetErrFile(mem, nullptr), "CVodeSetErrFile");
    check(CVodeSetErrHandlerFn(mem, detail::errorHandlerCallback, &callbacks),
          "CVodeSetErrHandlerFn");
    check(CVodeInit(mem, detail::rhsCallback, t0, y.get()), "CVodeInit");
    check(CVodeSetUserData(mem, &callbacks), "CVodeSetUserData");
    // Weights from the system: absolute tolerances in physical units (numerics.md, "Tolerances").
    check(CVodeWFtolerances(mem, detail::errorWeightCallback), "CVodeWFtolerances");
    check(CVodeSetMaxOrd(mem, settings.maxOrder), "CVodeSetMaxOrd");
    check(CVodeSetMaxNumSteps(mem, settings.maxSteps > 0 ? settings.maxSteps : -1),
          "CVodeSetMaxNumSteps");
    check(CVodeSetInitStep(mem, settings.initialStep), "CVodeSetInitStep");
    check(CVodeSetMinStep(mem, settings.minStep), "CVodeSetMinStep");
    // Our own Newton solver, so that its convergence test can be extended (NewtonCycleTest.hpp);
    // attaching it resets the iteration limit, set below.
    newton.reset(SUNNonlinSol_Newton(y.get(), sundials.get()));
    if (!newton) throw NumericalError("SUNNonlinSol_Newton failed (out of memory)");
    check(CVodeSetNonlinearSolver(mem, newton.get()), "CVodeSetNonlinearSolver");
    detail::installNewtonCycleTest(newton.get(), cycleTest);
    check(CVodeSetMaxNonlinIters(mem, settings.maxNonlinearIterations), "CVodeSetMaxNonlinIters");
    check(CVodeSetMaxConvFails(mem, settings.maxConvergenceFailures), "CVodeSetMaxConvFails");
    check(CVodeSetMaxErrTestFails(mem, settings.maxErrorTestFailures), "CVodeSetMaxErrTestFails");
    check(CVodeSetDeltaGammaMaxLSetup(mem, settings.deltaGammaMaxSetup), "CVodeSetDeltaGammaMaxLSetup");
    check(CVodeSetLSetupFrequency(mem, settings.setupFrequency), "CVodeSetLSetupFrequency");
    check(CVodeSetEtaConvFail(mem, settings.stepRatioAfterNewtonFailure), "CVodeSetEtaConvFail");
    check(CVodeSetNonlinConvCoef(mem, settings.newtonConvergence), "CVodeSetNonlinConvCoef");
    // The linear system function must come after the solver: CVodeSetLinearSolver resets it.
    check(CVodeSetLinearSolver(mem, linearSolver.get(), placeholder.get()), "CVodeSetLinearSolver");
    check(CVodeSetLinSysFn(mem, detail::linearSystemCallback), "CVodeSetLinSysFn");
    const Index numRoots = ode.numRoots();
    if (numRoots > 0) {
      check(CVodeRootInit(mem, static_cast<int>(numRoots), detail::rootCallback), "CVodeRootInit");
      std::vector<int> directions = ode.rootDirections();
      if (static_cast<Index>(directions.size()) != numRoots)
        throw std::logic_error("OdeSystem::rootDirections() size differs from numRoots()");
      check(CVodeSetRootDirection(mem, directions.data()), "CVodeSetRootDirection");
      // A root function that is zero at a restart point is normal here (the event that caused it).
      check(CVodeSetNoInactiveRootWarn(mem), "CVodeSetNoInactiveRootWarn");
    }
    applyMaxStep();
  }

  // Which component dominated the weighted local error estimate of the failed step: where the
  // error test (or the Newton iteration) could not be satisfied.
  std::string largestLocalError() const {
    detail::NVectorHandle errors(N_VClone(y.get())), weights(N_VClone(y.get()));
    if (!errors || !weights || CVodeGetEstLocalErrors(cvode.get(), errors.get()) < 0 ||
        CVodeGetErrWeights(cvode.get(), weights.get()) < 0)
      return "no local error estimate";
    const Real* e = N_VGetArrayPointer(errors.get());
    const Real* w = N_VGetArrayPointer(weights.get());
    Index worst = 0;
    for (Index i = 1; i < n; ++i)
      if (std::abs(e[i] * w[i]) > std::abs(e[worst] * w[worst])) worst = i;
    std::ostringstream text;
    text.precision(3);
    text << "largest weighted local error " << std::abs(e[worst] * w[worst]) << " in "
         << ode.describeComponent(worst) << " (estimate " << e[worst] << ", tolerance " << 1 / w[worst] << ")";
    return text.str();
  }

  [[noreturn]] void throwStepFailure(int flag) const {
    Real tn = t, hLast = 0, hNext = 0;
    CVodeGetCurrentTime(cvode.get(), &tn);
    CVodeGetLastStep(cvode.get(), &hLast);
    CVodeGetCurrentStep(cvode.get(), &hNext);
    std::ostringstream text;
    text.precision(10);
    text << "CVODE failed at t = " << tn << " (last step size " << hLast << ", attempted "
         << hNext << "): " << flagName(flag);
    if (!callbacks.cvodeError.empty()) text << ": " << callbacks.cvodeError;
    if (flag == CV_ERR_FAILURE || flag == CV_CONV_FAILURE) text << "; " << largestLocalError();
    // A fatal callback failure is the cause; a recoverable one only made CVODE cut the step.
    if (!callbacks.callbackFailure.empty())
      text << (callbacks.callbackFailureFatal ? "; caused by " : "; last recoverable failure: ")
           << callbacks.callbackFailure;
    throw NumericalError(text.str());
  }

  // With hmin = 0 CVODE accepts steps below the roundoff of t (it only warns, and we silence
  // warnings). A callback that fails recoverably beyond some time makes it creep towards that
  // time for ever, and in one-step mode its per-call step limit never triggers. Stop instead.
  // Returns whether a new internal step was taken.
  bool checkProgress(long stepsBefore, Real tnBefore) {
    long stepsAfter = 0;
    Real tnAfter = tnBefore;
    CVodeGetNumSteps(cvode.get(), &stepsAfter);
    CVodeGetCurrentTime(cvode.get(), &tnAfter);
    if (stepsAfter == stepsBefore) return false;  // a root or stop inside the last step
    stalledSteps = tnAfter == tnBefore ? stalledSteps + 1 : 0;
    if (!callbacks.callbackFailure.empty()) failureWhileStalled = callbacks.callbackFailure;
    if (tnAfter != tnBefore) failureWhileStalled.clear();
    if (stalledSteps < kMaxStalledSteps) return true;
    Real hLast = 0;
    CVodeGetLastStep(cvode.get(), &hLast);
    std::ostringstream text;
    text.precision(17);
    text << "CVODE stalled at t = " << tnAfter << ": " << stalledSteps
         << " steps in a row did not advance time (last step size " << hLast << ")";
    if (!failureWhileStalled.empty()) text << "; last failure: " << failureWhileStalled;
    stalledSteps = 0;
    throw NumericalError(text.str());
  }

  // The excursion of the state at t (on the last step's interpolant) past the system's held modes.
  Real excursionAt(Real at) {
    check(CVodeGetDky(cvode.get(), at, 0, scratch.get()), "CVodeGetDky");
    return ode.modeExcursion(N_VGetArrayPointer(scratch.get()), settings.rtol);
  }

  // When the state returned at tReturned lies outside the held modes by more than the system's
  // tolerance, moves y and tReturned back to the first crossing after t (the last return, inside
  // the modes): regula falsi on the interpolant's excursion, aimed at half the tolerance, with a
  // bisection whenever one end stays put. Returns whether it moved. Positions only: no evaluation
  // of the right-hand side.
  bool cutBackToModeEvent(Real& tReturned) {
    Real hiValue = ode.modeExcursion(N_VGetArrayPointer(y.get()), settings.rtol);
    if (!(hiValue > 1)) return false;
    Real lo = t, hi = tReturned;
    Real loValue = excursionAt(lo);
    if (loValue > 0) return false;  // already outside at the last return: nothing to locate
    int keptLo = 0, keptHi = 0;
    for (int iteration = 0; iteration < 200 && hiValue > 1; ++iteration) {
      const Real width = hi - lo;
      if (width <= 4 * std::numeric_limits<Real>::epsilon() * std::max(std::abs(hi), Real(1))) break;
      Real at = hi - (hiValue - 0.5) * width / (hiValue - loValue);
      if (keptLo >= 2 || keptHi >= 2 || !(at > lo && at < hi)) at = lo + 0.5 * width;
      const Real value = excursionAt(at);
      if (value > 0) {
        hi = at;
        hiValue = value;
        ++keptLo;
        keptHi = 0;
      } else {
        lo = at;
        loValue = value;
        ++keptHi;
        keptLo = 0;
      }
    }
    check(CVodeGetDky(cvode.get(), hi, 0, y.get()), "CVodeGetDky");
    tReturned = hi;
    ++locatedEvents;
    return true;
  }

  // CVodeReInit at (t, y) with this first step; counts a restart.
  void reinit(Real t, const Real* y, Real initialStep);

  StepResult reportStep(int flag, Real tReturned, bool stopTimeWasClipped, Real tStop) {
    StepResult result;
    result.t = tReturned;
    if (flag == CV_ROOT_RETURN) {
      result.status = StepStatus::Root;
      result.rootsFound.assign(static_cast<std::size_t>(ode.numRoots()), 0);
      check(CVodeGetRootInfo(cvode.get(), result.rootsFound.data()), "CVodeGetRootInfo");
    } else if ((flag == CV_TSTOP_RETURN && !stopTimeWasClipped) || tReturned == tStop) {
      result.status = StepStatus::StopTime;
      result.t = tStop;
    } else {
      result.status = StepStatus::Step;
    }
    t = result.t;
    return result;
  }
};

CvodeIntegrator::CvodeIntegrator(OdeSystem& ode, IntegratorSettings settings)
    : impl_(std::make_unique<Impl>(ode, settings)) {}
CvodeIntegrator::~CvodeIntegrator() = default;
CvodeIntegrator::CvodeIntegrator(CvodeIntegrator&&) noexcept = default;
CvodeIntegrator& CvodeIntegrator::operator=(CvodeIntegrator&&) noexcept = default;

void CvodeIntegrator::initialize(Real t0, const Real* y0) {
  Impl& m = *impl_;
  const Index n = m.ode.size();
  if (n <= 0) throw std::invalid_argument("CvodeIntegrator: the system has no unknowns");
  // A re-creation ends a CVODE run: keep its counters, then free it before its vectors.
  m.retired += m.liveCounters();
  m.callbacks.cvodeMemory = nullptr;
  m.cvode.reset();
  if (n != m.n) {
    m.y.reset(N_VNew_Serial(n, m.sundials.get()));
    m.scratch.reset(N_VNew_Serial(n, m.sundials.get()));
    m.rate.reset(N_VNew_Serial(n, m.sundials.get()));
    if (!m.y || !m.scratch || !m.rate) throw NumericalError("N_VNew_Serial failed (out of memory)");
    m.callbacks.trajectoryRate = m.rate.get();
    m.n = n;
  }
  std::memcpy(N_VGetArrayPointer(m.y.get()), y0, static_cast<std::size_t>(n) * sizeof(Real));
  m.t = t0;
  m.lastReturned.assign(y0, y0 + n);
  m.callbacks.clearFailures();
  m.ode.lockModes(m.settings.modeEvents == ModeEvents::Located);
  m.createMemory(t0);
}

CvodeIntegrator::StepResult CvodeIntegrator::step(Real tStop) {
  Impl& m = *impl_;
  m.requireMemory("step");
  if (tStop < m.t) throw std::invalid_argument("CvodeIntegrator::step: tStop is behind time()");
  if (tStop == m.t) return StepResult{StepStatus::StopTime, m.t, {}};
  m.callbacks.clearFailures();
  void* mem = m.cvode.get();

  long stepsTaken = 0;
  Real tn = m.t;
  CVodeGetNumSteps(mem, &stepsTaken);
  CVodeGetCurrentTime(mem, &tn);

  int flag = 0;
  Real tReturned = m.t;
  bool clipped = false;
  if (stepsTaken > 0 && tStop <= tn) {
    // tStop lies inside the step already taken (we stopped there at a root): CVODE's normal mode
    // interpolates, after reporting any further root before tStop. No new step is taken.
    flag = CVode(mem, tStop, m.y.get(), &tReturned, CV_NORMAL);
  } else {
    // CVodeSetMaxStep only shapes step sizes chosen after it: CVODE picked the next one at the end
    // of the last step. When the bound has just shrunk, a stop time at tn + bound cuts that one
    // step too, so a bound from afterStep holds from the very next step on. Only then: CVODE also
    // trims the step after a stop time's step to land on it, so clipping every step would make
    // the sizes alternate (measured: 0.004/0.006 instead of 0.01).
    Real tStopEffective = tStop;
    const Real bound = m.appliedMaxStep;
    if (m.boundTightened && stepsTaken > 0 && bound > 0 && tn + bound < tStop && tn + bound > tn) {
      tStopEffective = tn + bound;
      clipped = true;
    }
    m.check(CVodeSetStopTime(mem, tStopEffective), "CVodeSetStopTime");
    flag = CVode(mem, tStop, m.y.get(), &tReturned, CV_ONE_STEP);
  }
  if (flag == CV_RTFUNC_FAIL && !m.callbacks.callbackFailureFatal && m.rootRetries < Impl::kMaxRootRetries) {
    // The root functions failed recoverably (the model could not be evaluated at the step's end or
    // at a point of the root search): CVODE treats any root failure as fatal, so go back to the last
    // returned state and take a smaller step from there, as CVODE does for a failed right-hand side.
    Real hLast = 0;
    CVodeGetLastStep(mem, &hLast);
    ++m.rootRetries;
    restart(m.t, m.lastReturned.data());
    m.retryMaxStep = 0.25 * (hLast > 0 ? hLast : (tStop - m.t));
    m.applyMaxStep();
    return step(tStop);
  }
  if (flag < 0) m.throwStepFailure(flag);
  if (m.checkProgress(stepsTaken, tn)) m.boundTightened = false;
  m.rootRetries = 0;
  if (m.retryMaxStep > 0) {  // the retried step went through: lift its bound
    m.retryMaxStep = 0;
    m.applyMaxStep();
  }

  // A step that carried the state past the edge of a held mode goes back to the crossing (its roots,
  // if any, lie beyond it and are found again after the restart).
  const bool located = m.ode.locksModes() && m.cutBackToModeEvent(tReturned);
  StepResult result = m.reportStep(located ? CV_SUCCESS : flag, tReturned, clipped, tStop);
  if (located) result.status = StepStatus::Step;
  const StepRequest request = m.ode.afterStep(result.t, state());
  m.requestedMaxStep = request.maxStep;
  m.applyMaxStep();
  // A cut-back state is behind CVODE's own history: it restarts there even if the system saw no
  // mode change. At a mode event the first step is a multiple of the step that reached it rather
  // than CVODE's cautious estimate (measured, docs/performance.md "Contact events").
  if (located || request.modesChanged) {
    Real hLast = 0;
    CVodeGetLastStep(mem, &hLast);
    const Real h0 = m.settings.eventStepRatio * hLast;
    m.reinit(result.t, state(), h0 > 0 ? h0 : m.settings.initialStep);
  } else if (request.restart) {
    restart(result.t, state());
  }
  m.lastReturned.assign(state(), state() + m.n);
  return result;
}

void CvodeIntegrator::restart(Real t, const Real* y) { impl_->reinit(t, y, impl_->settings.initialStep); }

void CvodeIntegrator::Impl::reinit(Real t, const Real* y, Real initialStep) {
  Impl& m = *this;
  m.requireMemory("restart");
  // CVODE reads the first step at its next step after CVodeReInit.
  m.check(CVodeSetInitStep(m.cvode.get(), initialStep), "CVodeSetInitStep");
  Real* data = N_VGetArrayPointer(m.y.get());
  if (y != data) std::memcpy(data, y, static_cast<std::size_t>(m.n) * sizeof(Real));
  const SolverCounters live = m.liveCounters();
  m.callbacks.clearFailures();
  m.check(CVodeReInit(m.cvode.get(), t, m.y.get()), "CVodeReInit");
  m.retired += live;  // only now: CVodeReInit has zeroed CVODE's counters
  m.t = t;
  m.lastReturned.assign(data, data + m.n);
  ++m.restarts;
}

const Real* CvodeIntegrator::state() const {
  impl_->requireMemory("state");
  return N_VGetArrayPointer(impl_->y.get());
}

Real CvodeIntegrator::time() const { return impl_->t; }

bool CvodeIntegrator::trajectoryRate(Real* out) const {
  Impl& m = *impl_;
  m.requireMemory("trajectoryRate");
  long stepsTaken = 0;
  CVodeGetNumSteps(m.cvode.get(), &stepsTaken);
  if (stepsTaken == 0) return false;  // no interpolant since the (re)start
  const Real* rate = detail::trajectoryRateAt(m.callbacks, m.t);
  if (!rate) return false;
  std::memcpy(out, rate, static_cast<std::size_t>(m.n) * sizeof(Real));
  return true;
}

Index CvodeIntegrator::size() const { return impl_->n; }

void CvodeIntegrator::interpolate(Real t, Real* out) const {
  const Impl& m = *impl_;
  m.requireMemory("interpolate");
  long stepsTaken = 0;
  CVodeGetNumSteps(m.cvode.get(), &stepsTaken);
  const std::size_t bytes = static_cast<std::size_t>(m.n) * sizeof(Real);
  if (stepsTaken == 0) {
    // No history yet (CVODE's step size is still 0, its interpolant undefined).
    if (t != m.t)
      throw std::invalid_argument("CvodeIntegrator::interpolate: no step taken since (re)start");
    std::memcpy(out, N_VGetArrayPointer(m.y.get()), bytes);
    return;
  }
  m.check(CVodeGetDky(m.cvode.get(), t, 0, m.scratch.get()), "CVodeGetDky");
  std::memcpy(out, N_VGetArrayPointer(m.scratch.get()), bytes);
}

void CvodeIntegrator::setMaxStep(Real h) {
  impl_->settings.maxStep = h > 0 ? h : 0;
  impl_->applyMaxStep();
}

SolverCounters CvodeIntegrator::counters() const {
  const Impl& m = *impl_;
  SolverCounters total = m.retired + m.liveCounters();
  total.rhs_evals = m.callbacks.rhsEvals;
  total.root_evals = m.callbacks.rootEvals;
  total.jacobian_evals = m.callbacks.jacobianEvals;
  total.linear_solves = m.callbacks.linearSolves;
  total.restarts = m.restarts;
  total.located_events = m.locatedEvents;
  total.newton_cycles = m.cycleTest.rejections;
  return total;
}

std::string CvodeIntegrator::largestLocalError() const {
  if (!impl_->cvode) return {};
  return impl_->largestLocalError();
}

Real CvodeIntegrator::lastStepSize() const {
  impl_->requireMemory("lastStepSize");
  Real h = 0;
  CVodeGetLastStep(impl_->cvode.get(), &h);
  return h;
}

int CvodeIntegrator::lastOrder() const {
  impl_->requireMemory("lastOrder");
  int q = 0;
  CVodeGetLastOrder(impl_->cvode.get(), &q);
  return q;
}

}  // namespace shearjam::integrate
