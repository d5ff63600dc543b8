#include "shearjam/linalg/LaggedCholesky.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "shearjam/core/Errors.hpp"

namespace shearjam::linalg {

void LaggedCholesky::analyzePattern(const Sparse& A) {
  factor_.analyzePattern(A);
  A_ = &A;
  haveFactor_ = factorIsCurrent_ = refactorNext_ = false;
}

void LaggedCholesky::setMatrix(const Sparse& A) {
  A_ = &A;
  // Unchanged values (no lubrication: R is the constant drag) keep the factorisation exact.
  factorIsCurrent_ = haveFactor_ && std::equal(A.valuePtr(), A.valuePtr() + A.nonZeros(), factoredValues_.begin());
  if (!factorIsCurrent_ && (!haveFactor_ || refactorNext_ || !settings_.lagging)) factorize();
}

void LaggedCholesky::factorize() {
  factor_.factorize(*A_);
  ++factorizations_;
  refactorNext_ = false;
  // LDL^T succeeds on indefinite matrices too; positive definite means every pivot D_jj > 0.
  haveFactor_ = factorIsCurrent_ = factor_.info() == Eigen::Success && factor_.vectorD().minCoeff() > 0;
  factoredValues_.assign(A_->valuePtr(), A_->valuePtr() + A_->nonZeros());
  if (!haveFactor_) throw RecoverableError("resistance matrix is not positive definite (Cholesky failed)");
  // Work estimates from the factor's column counts (left-looking: column j costs c_j^2).
  const auto& L = factor_.matrixL().nestedExpression();
  Real flops = 0;
  for (Index j = 0; j < L.outerSize(); ++j) {
    const Real c = static_cast<Real>(L.outerIndexPtr()[j + 1] - L.outerIndexPtr()[j]);
    flops += c * c;
  }
  factorCost_ = flops;
  // Two triangular sweeps over L, a product with A and a few vector operations.
  iterationCost_ = 4.0 * static_cast<Real>(L.nonZeros()) + 2.0 * static_cast<Real>(A_->nonZeros()) +
                   10.0 * static_cast<Real>(A_->rows());
}

int LaggedCholesky::worthwhileIterations() const {
  return static_cast<int>(std::clamp(factorCost_ / iterationCost_, 2.0, 50.0));
}

void LaggedCholesky::solveInPlace(Eigen::VectorXd& b) {
  Eigen::MatrixXd B = b;
  solveInPlace(B);
  b = B.col(0);
}

void LaggedCholesky::solveInPlace(Eigen::MatrixXd& B) {
  solves_ += B.cols();
  if (!factorIsCurrent_) {
    if (conjugateGradients(B, worthwhileIterations())) return;
    factorize();
  }
  B = factor_.solve(B);
}

// Preconditioned conjugate gradients (Hestenes–Stiefel; e.g. Saad, Iterative Methods for Sparse
// Linear Systems, Alg. 9.1) with M = A_ref from the held factorisation, run on all columns at once
// so that each sweep over L and A serves every right-hand side. Returns false, leaving B untouched,
// when some column has not converged within maxIterations.
bool LaggedCholesky::conjugateGradients(Eigen::MatrixXd& B, int maxIterations) {
  const Sparse& A = *A_;
  const Index columns = B.cols();
  Eigen::MatrixXd X = Eigen::MatrixXd::Zero(B.rows(), columns);
  Eigen::MatrixXd R = B;
  Eigen::MatrixXd Z = factor_.solve(R);
  Eigen::MatrixXd P = Z;
  Eigen::VectorXd rz(columns);
  std::vector<bool> converged(columns);
  for (Index c = 0; c < columns; ++c) {
    rz(c) = R.col(c).dot(Z.col(c));
    converged[c] = rz(c) == 0;  // a zero right-hand side
  }
  for (int it = 1; it <= maxIterations; ++it) {
    const Eigen::MatrixXd Q = A * P;  // both triangles are stored
    for (Index c = 0; c < columns; ++c) {
      if (converged[c]) continue;
      const Real pq = P.col(c).dot(Q.col(c));
      if (!(pq > 0)) return false;  // A not positive definite along p: let the factorisation say so
      const Real alpha = rz(c) / pq;
      X.col(c) += alpha * P.col(c);
      R.col(c) -= alpha * Q.col(c);
    }
    Z = factor_.solve(R);
    ++iterations_;
    bool all = true;
    for (Index c = 0; c < columns; ++c) {
      if (converged[c]) continue;
      // Z = A_ref^-1 R approximates the remaining error A^-1 R.
      converged[c] = Z.col(c).lpNorm<Eigen::Infinity>() <=
                     settings_.relativeTolerance * X.col(c).lpNorm<Eigen::Infinity>();
      if (converged[c]) continue;
      all = false;
      const Real rzNext = R.col(c).dot(Z.col(c));
      P.col(c) = Z.col(c) + (rzNext / rz(c)) * P.col(c);
      rz(c) = rzNext;
    }
    if (all) {
      if (4 * it > worthwhileIterations()) refactorNext_ = true;
      B = X;
      return true;
    }
  }
  return false;
}

}  // namespace shearjam::linalg
