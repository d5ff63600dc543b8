#pragma once
// The resistance matrix R = R_drag + sum over pairs R_lub (model.md §3) on the pattern of the pair
// list, with its sparse Cholesky factorisation (linalg/BlockCholesky.hpp). The pattern (and the
// fill-reducing ordering) is set once per neighbour-list rebuild; values are refilled and
// refactorised per configuration.
#include <Eigen/SparseCore>
#include <optional>
#include <vector>

#include "shearjam/linalg/BlockCholesky.hpp"
#include "shearjam/physics/Lubrication.hpp"

namespace shearjam {

class ResistanceMatrix {
 public:
  using Sparse = Eigen::SparseMatrix<Real>;

  ResistanceMatrix(std::vector<Real> radius, std::optional<Lubrication> lubrication);

  // New pair list: new pattern, new symbolic analysis.
  void setPattern(const std::vector<PairIndex>& pairs);
  // Fill R for the geometries of the pairs given to setPattern (same order) and factorise it.
  // Throws RecoverableError if R is not positive definite.
  void assembleAndFactorize(const std::vector<PairGeometry>& geometry,
                            const std::vector<ResistanceCoefficients>& coefficients);
  // b <- R^-1 b, B <- R^-1 B (both columns in one pass over the factor).
  void solveInPlace(Eigen::VectorXd& b) const;
  void solveInPlace(Eigen::Matrix<Real, Eigen::Dynamic, 2>& B) const;

  const Sparse& matrix() const { return R_; }
  long factorizations() const { return factorizations_; }
  // The elimination order of the particles in R's factorisation (see BlockCholesky::ordering).
  const std::vector<int>& ordering() const { return cholesky_.ordering(); }

 private:
  using BlockSlots = std::array<Index, 9>;  // positions in R's value array of a 3x3 block
  BlockSlots blockSlots(Index blockRow, Index blockCol) const;

  std::vector<Real> radius_;
  std::optional<Lubrication> lubrication_;
  Sparse R_;
  std::vector<BlockSlots> diagonal_;                 // per particle
  std::vector<std::array<BlockSlots, 2>> offDiagonal_;  // per pair: (i, j) and (j, i)
  linalg::BlockCholesky cholesky_;
  long factorizations_ = 0;
};

}  // namespace shearjam
