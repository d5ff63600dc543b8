#pragma once
// The resistance matrix R = R_drag + sum over pairs R_lub (model.md §3) on the pattern of the pair
// list, with its sparse Cholesky factorisation. The pattern (and the fill-reducing ordering) is set
// once per neighbour-list rebuild; values are refilled and refactorised per configuration.
#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>
#include <optional>
#include <vector>

#include "shearjam/physics/Lubrication.hpp"

namespace shearjam {

class ResistanceMatrix {
 public:
  using Sparse = Eigen::SparseMatrix<Real>;

  ResistanceMatrix(std::vector<Real> radius, std::optional<Lubrication> lubrication);

  // New pair list: new pattern, new symbolic analysis.
  void setPattern(const std::vector<PairIndex>& pairs);
  // Fill R for the geometries of the pairs given to setPattern (same order) and factorise it.
  void assembleAndFactorize(const std::vector<PairGeometry>& geometry,
                            const std::vector<ResistanceCoefficients>& coefficients);
  void solveInPlace(Eigen::VectorXd& b) const;

  const Sparse& matrix() const { return R_; }

 private:
  using BlockSlots = std::array<Index, 9>;  // positions in R's value array of a 3x3 block
  BlockSlots blockSlots(Index blockRow, Index blockCol) const;

  std::vector<Real> radius_;
  std::optional<Lubrication> lubrication_;
  Sparse R_;
  std::vector<BlockSlots> diagonal_;                 // per particle
  std::vector<std::array<BlockSlots, 2>> offDiagonal_;  // per pair: (i, j) and (j, i)
  Eigen::SimplicialLDLT<Sparse, Eigen::Lower> cholesky_;
};

}  // namespace shearjam
