#pragma once
// A verification route for the Newton solves: wraps an OdeSystem and replaces its Newton matrix by
// I - gamma J with J the dense Jacobian of the right-hand side by central differences, LU-factorised
// (Eigen). Everything else (rhs, weights, roots, step hooks) is the wrapped system's own. It answers
// "do the Newton failures come from the system's approximate Newton matrix?" on small systems:
// O(n^2) memory and 2n right-hand sides per Jacobian, so it refuses more than kMaxUnknowns.
#include <Eigen/Dense>
#include <vector>

#include "shearjam/integrate/OdeSystem.hpp"

namespace shearjam::integrate {

class FiniteDifferenceNewton final : public OdeSystem {
 public:
  static constexpr Index kMaxUnknowns = 4000;

  explicit FiniteDifferenceNewton(OdeSystem& inner);

  Index size() const override { return inner_.size(); }
  void rhs(Real t, const Real* y, Real* ydot) override { inner_.rhs(t, y, ydot); }
  bool newtonSetup(Real t, const Real* y, Real gamma, bool jacobianOk) override;
  void newtonSolve(Real* b) override;
  void errorWeights(const Real* y, Real rtol, Real* w) const override { inner_.errorWeights(y, rtol, w); }
  Real displacementRate(const Real* y, const Real* ydot) const override { return inner_.displacementRate(y, ydot); }
  Index numRoots() const override { return inner_.numRoots(); }
  void roots(Real t, const Real* y, const Real* trajectoryRate, Real* g) override {
    inner_.roots(t, y, trajectoryRate, g);
  }
  std::vector<int> rootDirections() const override { return inner_.rootDirections(); }
  StepRequest afterStep(Real t, const Real* y) override { return inner_.afterStep(t, y); }
  void lockModes(bool on) override { inner_.lockModes(on); }
  bool locksModes() const override { return inner_.locksModes(); }
  Real modeExcursion(const Real* y, Real rtol) override { return inner_.modeExcursion(y, rtol); }
  std::string describeComponent(Index i) const override { return inner_.describeComponent(i); }

  // The Jacobian of the last setup that computed one (for tests).
  const Eigen::MatrixXd& jacobian() const { return jacobian_; }

 private:
  OdeSystem& inner_;
  Eigen::MatrixXd jacobian_;
  Eigen::PartialPivLU<Eigen::MatrixXd> lu_;
};

}  // namespace shearjam::integrate
