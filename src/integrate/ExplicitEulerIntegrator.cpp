#include "shearjam/integrate/ExplicitEulerIntegrator.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "shearjam/core/Errors.hpp"

namespace shearjam::integrate {

namespace {

// Smallest positive bound, +inf when neither is positive.
Real tighterBound(Real a, Real b) {
  const Real inf = std::numeric_limits<Real>::infinity();
  return std::min(a > 0 ? a : inf, b > 0 ? b : inf);
}

// CVODE's convention (CVodeGetRootInfo): +1 when g rose through zero over the step, -1 when it
// fell, 0 otherwise. A function that starts the step at exactly zero (the event that caused the
// last restart) has not crossed: CVODE, too, waits until it has moved away from zero.
int crossing(Real before, Real after, int direction) {
  if (before == 0) return 0;
  const bool crossed = before < 0 ? after >= 0 : after <= 0;
  if (!crossed) return 0;
  const int sense = after > before ? 1 : -1;
  return direction == 0 || direction == sense ? sense : 0;
}

}  // namespace

ExplicitEulerIntegrator::ExplicitEulerIntegrator(OdeSystem& ode, IntegratorSettings settings)
    : ode_(ode), settings_(settings) {
  if (!(settings_.maxDisplacement > 0))
    throw std::invalid_argument("ExplicitEulerIntegrator: the displacement cap must be positive");
}

void ExplicitEulerIntegrator::initialize(Real t0, const Real* y0) {
  const Index n = ode_.size();
  if (n <= 0) throw std::invalid_argument("ExplicitEulerIntegrator: the system has no unknowns");
  // Forward Euler locates nothing: the system follows the state's own modes.
  ode_.lockModes(false);
  y_.assign(y0, y0 + n);
  ydot_.assign(static_cast<std::size_t>(n), 0);
  directions_ = ode_.rootDirections();
  if (static_cast<Index>(directions_.size()) != ode_.numRoots())
    throw std::logic_error("OdeSystem::rootDirections() size differs from numRoots()");
  t_ = t0;
  lastStep_ = 0;
  initialized_ = true;
}

void ExplicitEulerIntegrator::restart(Real t, const Real* y) {
  if (!initialized_) throw std::logic_error("ExplicitEulerIntegrator::restart before initialize()");
  if (y != y_.data()) std::copy(y, y + y_.size(), y_.begin());
  t_ = t;
  ++counters_.restarts;
}

void ExplicitEulerIntegrator::evaluateRoots(const std::vector<Real>& y, std::vector<Real>& g) {
  g.assign(static_cast<std::size_t>(ode_.numRoots()), 0);
  if (g.empty()) return;
  ode_.roots(t_, y.data(), nullptr, g.data());  // the rates at y are the scheme's own
  ++counters_.root_evals;
}

StepResult ExplicitEulerIntegrator::step(Real tStop) {
  if (!initialized_) throw std::logic_error("ExplicitEulerIntegrator::step before initialize()");
  if (tStop < t_) throw std::invalid_argument("ExplicitEulerIntegrator::step: tStop is behind time()");
  if (tStop == t_) return StepResult{StepStatus::StopTime, t_, {}};

  try {
    ode_.rhs(t_, y_.data(), ydot_.data());
  } catch (const RecoverableError& e) {
    // An explicit step cannot be retried smaller: the rates at the accepted state are the step.
    std::ostringstream text;
    text.precision(10);
    text << "explicit Euler: the right-hand side failed at t = " << t_ << ": " << e.what();
    throw NumericalError(text.str());
  }
  ++counters_.rhs_evals;
  evaluateRoots(y_, gBefore_);

  const Real rate = ode_.displacementRate(y_.data(), ydot_.data());
  Real h = rate > 0 ? settings_.maxDisplacement / rate : std::numeric_limits<Real>::infinity();
  h = std::min(h, tighterBound(settings_.maxStep, requestedMaxStep_));
  const bool reachesStop = !(t_ + h < tStop);
  if (reachesStop) h = tStop - t_;

  for (std::size_t i = 0; i < y_.size(); ++i) y_[i] += h * ydot_[i];
  t_ = reachesStop ? tStop : t_ + h;
  lastStep_ = h;
  ++counters_.steps;
  for (const Real v : y_)
    if (!std::isfinite(v)) {
      std::ostringstream text;
      text.precision(10);
      text << "explicit Euler: the state is not finite after the step to t = " << t_ << " (step size " << h
           << ", displacement rate " << rate << ")";
      throw NumericalError(text.str());
    }

  StepResult result;
  result.t = t_;
  result.status = reachesStop ? StepStatus::StopTime : StepStatus::Step;
  evaluateRoots(y_, gAfter_);
  std::vector<int> found(gAfter_.size(), 0);
  bool any = false;
  for (std::size_t k = 0; k < found.size(); ++k) {
    found[k] = crossing(gBefore_[k], gAfter_[k], directions_[k]);
    any = any || found[k] != 0;
  }
  if (any) {
    result.status = StepStatus::Root;
    result.rootsFound = std::move(found);
  }

  const StepRequest request = ode_.afterStep(t_, y_.data());
  requestedMaxStep_ = request.maxStep;
  if (request.restart) restart(t_, y_.data());
  return result;
}

}  // namespace shearjam::integrate
