#include "shearjam/linalg/LaggedCholesky.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "shearjam/core/Errors.hpp"

namespace shearjam::linalg {

void LaggedCholesky::analyzePattern(const Sparse& A) {
  factor_.analyzePattern(A);
  A_ = &A;
  haveFactor_ = factorIsCurrent_ = refactorNext_ = false;
  // Work estimates of the factorisation and of one PCG sweep (two triangular sweeps over L, a
  // product with A, a few vector operations), in flops.
  const BlockCholesky::Statistics& s = factor_.statistics();
  factorCost_ = s.flops;
  iterationCost_ = 4.0 * static_cast<Real>(s.factorEntries) + 2.0 * static_cast<Real>(A.nonZeros()) +
                   10.0 * static_cast<Real>(A.rows());
}

void LaggedCholesky::setMatrix(const Sparse& A) {
  A_ = &A;
  // Unchanged values (no lubrication: R is the constant drag) keep the factorisation exact.
  factorIsCurrent_ = haveFactor_ && std::equal(A.valuePtr(), A.valuePtr() + A.nonZeros(), factoredValues_.begin());
  if (!factorIsCurrent_ && (!haveFactor_ || refactorNext_ || !settings_.lagging)) factorize();
}

void LaggedCholesky::factorize() {
  ++factorizations_;
  refactorNext_ = false;
  haveFactor_ = factorIsCurrent_ = factor_.factorize(*A_);
  if (!haveFactor_) throw RecoverableError("resistance matrix is not positive definite (Cholesky failed)");
  factoredValues_.assign(A_->valuePtr(), A_->valuePtr() + A_->nonZeros());
}

int LaggedCholesky::worthwhileIterations() const {
  return static_cast<int>(std::clamp(factorCost_ / iterationCost_, 2.0, 50.0));
}

void LaggedCholesky::solveInPlace(Eigen::VectorXd& b) { solve(b); }

void LaggedCholesky::solveInPlace(Eigen::Matrix<Real, Eigen::Dynamic, 2>& B) { solve(B); }

template <int Cols>
void LaggedCholesky::solve(Eigen::Matrix<Real, Eigen::Dynamic, Cols>& B) {
  solves_ += Cols;
  if (!factorIsCurrent_) {
    if (conjugateGradients(B, worthwhileIterations())) return;
    factorize();
  }
  factor_.solveInPlace(B);
}

// Preconditioned conjugate gradients (Hestenes–Stiefel; e.g. Saad, Iterative Methods for Sparse
// Linear Systems, Alg. 9.1) with M = A_ref from the held factorisation, run on all columns at once
// so that each sweep over L and A serves every right-hand side. Returns false, leaving B untouched,
// when some column has not converged within maxIterations.
template <int Cols>
bool LaggedCholesky::conjugateGradients(Eigen::Matrix<Real, Eigen::Dynamic, Cols>& B, int maxIterations) {
  using Block = Eigen::Matrix<Real, Eigen::Dynamic, Cols>;
  const Sparse& A = *A_;
  Block X = Block::Zero(B.rows(), Cols);
  Block R = B;
  Block Z = R;
  factor_.solveInPlace(Z);
  Block P = Z;
  std::array<Real, Cols> rz{};
  std::array<bool, Cols> converged{};
  for (int c = 0; c < Cols; ++c) {
    rz[c] = R.col(c).dot(Z.col(c));
    converged[c] = rz[c] == 0;  // a zero right-hand side
  }
  for (int it = 1; it <= maxIterations; ++it) {
    const Block Q = A * P;  // both triangles are stored
    for (int c = 0; c < Cols; ++c) {
      if (converged[c]) continue;
      const Real pq = P.col(c).dot(Q.col(c));
      if (!(pq > 0)) return false;  // A not positive definite along p: let the factorisation say so
      const Real alpha = rz[c] / pq;
      X.col(c) += alpha * P.col(c);
      R.col(c) -= alpha * Q.col(c);
    }
    Z = R;
    factor_.solveInPlace(Z);
    ++iterations_;
    bool all = true;
    for (int c = 0; c < Cols; ++c) {
      if (converged[c]) continue;
      // Z = A_ref^-1 R approximates the remaining error A^-1 R.
      converged[c] = Z.col(c).template lpNorm<Eigen::Infinity>() <=
                     settings_.relativeTolerance * X.col(c).template lpNorm<Eigen::Infinity>();
      if (converged[c]) continue;
      all = false;
      const Real rzNext = R.col(c).dot(Z.col(c));
      P.col(c) = Z.col(c) + (rzNext / rz[c]) * P.col(c);
      rz[c] = rzNext;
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
