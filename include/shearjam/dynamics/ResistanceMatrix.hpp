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
  // Fill R and factorise it, in three steps so that the pair blocks come from the evaluation's one
  // pass over the pairs: the one-body drag, then each interacting pair's lubrication block (pair k
  // of the list given to setPattern, particles i and j), in list order, then the factorisation,
  // which throws RecoverableError if R is not positive definite.
  void startAssembly();
  void addPairBlock(std::size_t k, int i, int j, const PairMatrix& block);
  void factorize();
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
