#pragma once
// Solves A x = b for a symmetric positive definite sparse A whose values drift a little from one
// call to the next (the resistance matrix R along a trajectory: between the stages and Newton
// iterates of one step the gaps change by a tiny fraction). Factorising A at every call is most of
// the cost of a right-hand side, so the last Cholesky factorisation, of a nearby A_ref, is kept and
// used as the preconditioner of conjugate gradients on the current A. When A = A_ref that is one
// iteration; when A has drifted it converges in a few. The answer is still the solution of the
// current A to the tolerance below (an error estimate, not a residual), never the stale one.
//
// The refactorisation policy counts work, not time, so runs stay reproducible: one PCG iteration
// costs about one triangular solve plus a product with A, a factorisation what BlockCholesky's
// symbolic analysis counts. A solve that needs more iterations than a factorisation is worth is
// abandoned and A refactorised at once; a solve whose iterations cost more than a quarter of a
// factorisation asks for a fresh factorisation at the next setMatrix.
#include <Eigen/SparseCore>
#include <vector>

#include "shearjam/core/Types.hpp"
#include "shearjam/linalg/BlockCholesky.hpp"

namespace shearjam::linalg {

class LaggedCholesky {
 public:
  using Sparse = Eigen::SparseMatrix<Real>;

  struct Settings {
    // Stop when the preconditioned residual (an estimate of the error of x) is below this
    // fraction of |x| in the max norm. 1e-10 is far below what the integrator resolves: a rate
    // error of 1e-10 |f| moves a step by 1e-10 h |f|, against position tolerances of ~1e-4 a, and
    // shifts the shear rate by ~1e-10 of the contact-driven velocity, against the 1e-8 jamming
    // threshold. Each further decade costs about one sweep (R drifts by ~1e-3 per Newton step).
    Real relativeTolerance = 1e-10;
    bool lagging = true;  // false: factorise at every setMatrix (the plain direct solver)
  };

  LaggedCholesky() = default;
  explicit LaggedCholesky(Settings settings) : settings_(settings) {}

  // A new sparsity pattern: symbolic analysis; the next setMatrix factorises.
  void analyzePattern(const Sparse& A);
  // The matrix of the following solves: same pattern as analysed, both triangles stored, 3x3-block
  // aligned (BlockCholesky), and it must outlive the solves.
  // Factorises when no usable factorisation is held or a refactorisation was asked for.
  void setMatrix(const Sparse& A);
  // b <- A^-1 b, B <- A^-1 B (all columns in one pass). Throw RecoverableError if A is not
  // positive definite.
  void solveInPlace(Eigen::VectorXd& b);
  void solveInPlace(Eigen::Matrix<Real, Eigen::Dynamic, 2>& B);

  long solves() const { return solves_; }
  long factorizations() const { return factorizations_; }
  long iterations() const { return iterations_; }  // PCG sweeps (each serves all columns)

 private:
  void factorize();
  template <int Cols>
  void solve(Eigen::Matrix<Real, Eigen::Dynamic, Cols>& B);
  template <int Cols>
  bool conjugateGradients(Eigen::Matrix<Real, Eigen::Dynamic, Cols>& B, int maxIterations);
  int worthwhileIterations() const;

  Settings settings_;
  const Sparse* A_ = nullptr;
  BlockCholesky factor_;
  std::vector<Real> factoredValues_;  // the values of A_ref
  bool haveFactor_ = false;
  bool factorIsCurrent_ = false;  // the factorisation is of A itself
  bool refactorNext_ = false;
  Real factorCost_ = 0;  // flops of one numeric factorisation
  Real iterationCost_ = 1;  // flops of one PCG iteration
  long solves_ = 0;
  long factorizations_ = 0;
  long iterations_ = 0;
};

}  // namespace shearjam::linalg
