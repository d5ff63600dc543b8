#pragma once
// A scalar test ODE for the steppers (tests of CvodeIntegrator and ExplicitEulerIntegrator).
#include <cmath>
#include <functional>
#include <vector>

#include "shearjam/integrate/OdeSystem.hpp"

namespace shearjam::testing {

using integrate::OdeSystem;
using integrate::StepRequest;

// y' = lambda y + source, with optional scripted roots, failures and step requests. The Newton
// matrix is the scalar 1 - gamma lambda.
class ScalarSystem : public OdeSystem {
 public:
  Real lambda = 0, source = 0, atol = 1e-14;
  std::vector<std::function<Real(Real, Real)>> rootFunctions;
  std::vector<int> directions;                       // empty: both directions
  std::function<void(Real t)> beforeRhs;             // may throw
  std::function<void()> beforeNewtonSolve;           // may throw
  std::function<StepRequest(Real t, Real y)> onStep;  // afterStep
  long rhsCalls = 0;

  Index size() const override { return 1; }
  void rhs(Real t, const Real* y, Real* ydot) override {
    ++rhsCalls;
    if (beforeRhs) beforeRhs(t);
    ydot[0] = lambda * y[0] + source;
  }
  bool newtonSetup(Real, const Real*, Real gamma, bool) override {
    gamma_ = gamma;
    return true;  // the Jacobian is constant, hence always current
  }
  void newtonSolve(Real* b) override {
    if (beforeNewtonSolve) beforeNewtonSolve();
    b[0] /= 1 - gamma_ * lambda;
  }
  void errorWeights(const Real* y, Real rtol, Real* w) const override {
    w[0] = 1 / (rtol * std::abs(y[0]) + atol);
  }
  Index numRoots() const override { return static_cast<Index>(rootFunctions.size()); }
  void roots(Real t, const Real* y, const Real*, Real* g) override {
    for (std::size_t k = 0; k < rootFunctions.size(); ++k) g[k] = rootFunctions[k](t, y[0]);
  }
  std::vector<int> rootDirections() const override {
    return directions.empty() ? std::vector<int>(rootFunctions.size(), 0) : directions;
  }
  StepRequest afterStep(Real t, const Real* y) override { return onStep ? onStep(t, y[0]) : StepRequest{}; }

 private:
  Real gamma_ = 0;
};

}  // namespace shearjam::testing
