#pragma once
// The resistance matrix R = R_drag + sum over pairs R_lub (model.md §3) on the pattern of the pair
// list, and its solver. The pattern (and the fill-reducing ordering) is set once per neighbour-list
// rebuild; values are refilled per configuration and solved with a Cholesky factorisation that is
// renewed only when R has drifted enough to make that worthwhile (linalg/LaggedCholesky.hpp).
#include <Eigen/SparseCore>
#include <optional>
#include <vector>

#include "shearjam/linalg/LaggedCholesky.hpp"
#include "shearjam/physics/Lubrication.hpp"

namespace shearjam {

class ResistanceMatrix {
 public:
  using Sparse = Eigen::SparseMatrix<Real>;

  ResistanceMatrix(std::vector<Real> radius, std::optional<Lubrication> lubrication,
                   linalg::LaggedCholesky::Settings solverSettings = {});

  // New pair list: new pattern, new symbolic analysis.
  void setPattern(const std::vector<PairIndex>& pairs);
  // Fill R for the geometries of the pairs given to setPattern (same order); the following solves
  // are with this R.
  void assemble(const std::vector<PairGeometry>& geometry,
                const std::vector<ResistanceCoefficients>& coefficients);
  // b <- R^-1 b, B <- R^-1 B. Throw RecoverableError if R is not positive definite.
  void solveInPlace(Eigen::VectorXd& b);
  void solveInPlace(Eigen::Matrix<Real, Eigen::Dynamic, 2>& B);

  const Sparse& matrix() const { return R_; }
  const linalg::LaggedCholesky& solver() const { return solver_; }

 private:
  using BlockSlots = std::array<Index, 9>;  // positions in R's value array of a 3x3 block
  BlockSlots blockSlots(Index blockRow, Index blockCol) const;

  std::vector<Real> radius_;
  std::optional<Lubrication> lubrication_;
  Sparse R_;
  std::vector<BlockSlots> diagonal_;                 // per particle
  std::vector<std::array<BlockSlots, 2>> offDiagonal_;  // per pair: (i, j) and (j, i)
  linalg::LaggedCholesky solver_;
};

}  // namespace shearjam
