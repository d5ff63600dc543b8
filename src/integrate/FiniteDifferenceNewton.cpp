#include "shearjam/integrate/FiniteDifferenceNewton.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace shearjam::integrate {

FiniteDifferenceNewton::FiniteDifferenceNewton(OdeSystem& inner) : inner_(inner) {}

bool FiniteDifferenceNewton::newtonSetup(Real t, const Real* y, Real gamma, bool jacobianOk) {
  const Index n = size();
  if (n > kMaxUnknowns)
    throw std::invalid_argument("the finite-difference Newton matrix is dense: " + std::to_string(n) +
                                " unknowns, at most " + std::to_string(kMaxUnknowns));
  const bool fresh = !jacobianOk || jacobian_.rows() != n;
  if (fresh) {
    // Central differences, h_j = 1e-7 max(1, |y_j|): truncation ~h^2 f''' and rounding ~eps |f| / h
    // both near 1e-9 relative for the O(1) scales of the state.
    std::vector<Real> yp(y, y + n);
    Eigen::VectorXd plus(n), minus(n);
    jacobian_.resize(n, n);
    for (Index j = 0; j < n; ++j) {
      const Real h = 1e-7 * std::max<Real>(1, std::abs(y[j]));
      yp[j] = y[j] + h;
      inner_.rhs(t, yp.data(), plus.data());
      yp[j] = y[j] - h;
      inner_.rhs(t, yp.data(), minus.data());
      yp[j] = y[j];
      jacobian_.col(j) = (plus - minus) / (2 * h);
    }
  }
  lu_.compute(Eigen::MatrixXd::Identity(n, n) - gamma * jacobian_);
  return fresh;
}

void FiniteDifferenceNewton::newtonSolve(Real* b) {
  Eigen::Map<Eigen::VectorXd> x(b, size());
  x = lu_.solve(Eigen::VectorXd(x));
}

}  // namespace shearjam::integrate
