#pragma once
// Supernodal sparse Cholesky factorisation A = P^T L L^T P for symmetric positive definite matrices
// made of 3x3 blocks (the resistance matrix R: x, y, rotation per disc).
//
// Why not Eigen's SimplicialLDLT: R's numeric factorisation is the bulk of a model evaluation, and a
// simplicial (column-by-column, scalar, indirectly addressed) factorisation spends its time on index
// chasing. Here everything symbolic is done once per pattern on the N-node particle graph (one node
// per 3x3 block column), columns with (nearly) the same structure are grouped into supernodes, and
// the numeric work is dense: per supernode a dense Cholesky of its diagonal block, a triangular
// solve of the panel below it, and one symmetric rank-k product whose result is subtracted from the
// ancestor supernodes through precomputed index maps (right-looking supernodal; see George & Liu,
// "Computer Solution of Large Sparse Positive Definite Systems", and Ng & Peyton, "Block sparse
// Cholesky algorithms on advanced uniprocessor computers", SIAM J. Sci. Comput. 14 (1993)).
//
// Life cycle: analyzePattern (ordering, symbolic factorisation and all index maps; once per
// pattern) -> factorize (numeric; every new set of values on that pattern) -> solveInPlace.
#include <Eigen/SparseCore>
#include <vector>

#include "shearjam/core/Types.hpp"

namespace shearjam::linalg {

class BlockCholesky {
 public:
  // Fill-reducing ordering of the particle graph. Metis is METIS_NodeND; NestedDissection is
  // CHOLMOD's own (recursive METIS bisection, then constrained minimum degree); both are reached
  // through CHOLMOD. Automatic computes AMD, Metis and NestedDissection and keeps the one with the
  // smallest factorisation operation count.
  enum class Ordering { Automatic, Amd, Metis, Natural, NestedDissection };

  // Relaxed amalgamation thresholds, in block columns per supernode: always merge up to
  // relaxAlways; up to relaxSmall if under 80% of the merged panel would be explicit zeros, up to
  // relaxMedium if under 10%; any size under 5%.
  struct Options {
    Ordering ordering = Ordering::Automatic;
    int relaxAlways = 2;
    int relaxSmall = 6;
    int relaxMedium = 16;
  };

  // What analyzePattern produced (for benchmarks and tests).
  struct Statistics {
    Ordering ordering = Ordering::Natural;  // the one used
    Index blockColumns = 0;
    Index supernodes = 0;
    Index factorEntries = 0;  // doubles stored for L (the dense panels, explicit zeros included)
    double flops = 0;         // multiply-adds (counted as 2 flops) of one numeric factorisation
  };

  BlockCholesky() = default;
  explicit BlockCholesky(Ordering ordering) { options_.ordering = ordering; }
  explicit BlockCholesky(const Options& options) : options_(options) {}

  // A: column-major, compressed, both triangles stored, 3x3-block aligned (every block fully
  // present or absent in the pattern; explicit zeros allowed). Throws std::invalid_argument for a
  // non-square or block-misaligned pattern.
  void analyzePattern(const Eigen::SparseMatrix<double>& A);

  // Numeric factorisation of A (same pattern as analysed; only the lower triangle is read).
  // Returns false if A is not (numerically) positive definite; the factor is then unusable.
  bool factorize(const Eigen::SparseMatrix<double>& A);

  // x = A^{-1} b in place, with the last successful factorisation.
  void solveInPlace(Eigen::VectorXd& b) const;
  void solveInPlace(Eigen::Matrix<double, Eigen::Dynamic, 2>& b) const;

  const Statistics& statistics() const { return stats_; }
  // The elimination order of the block columns chosen by analyzePattern: ordering()[k] is the
  // block column eliminated k-th.
  const std::vector<int>& ordering() const { return perm_; }
  Index rows() const { return 3 * nb_; }

 private:
  template <int Cols>
  void solveColumns(double* x, Index ld) const;
  // The last steps of analyzePattern (the symbolic ones are in src/linalg/BlockCholeskySymbolic.cpp): the
  // panels and statistics, where A's values load into them, and the update scatter maps.
  void layOutPanels(Ordering used);
  void mapLoads(const Eigen::SparseMatrix<double>& A, const std::vector<int>& pinv, const std::vector<int>& colSuper);
  void mapUpdateScatter(const std::vector<int>& colSuper);
  // Position of permuted block row i in supernode s's panel (block units), -1 if absent.
  Index blockRowIn(int s, int i) const;

  Options options_;
  Statistics stats_;
  Index nb_ = 0;          // block columns
  bool factored_ = false;

  std::vector<int> perm_;  // perm_[k] = original block column eliminated k-th

  // Supernodes in elimination order. Supernode s owns block columns [first_[s], first_[s+1]) of
  // the permuted matrix and the off-diagonal block rows rows_[rowPtr_[s] .. rowPtr_[s+1]) (sorted,
  // permuted numbering). Its panel is dense, column-major, (3*(width + off-diagonal rows)) x
  // (3*width), at Lx_[panel_[s]]; the leading square holds L11 (lower part), the rest L21.
  std::vector<int> first_;
  std::vector<Index> rowPtr_;
  std::vector<int> rows_;
  std::vector<Index> panel_;
  std::vector<double> Lx_;

  // Where A's lower-triangle values go in Lx_: pairs (index into A's value array, index into Lx_).
  std::vector<std::pair<Index, Index>> load_;

  // Update scatter: supernode s's rank-k update C (off-diagonal rows x off-diagonal rows) is
  // subtracted from the supernodes its rows belong to. For each target, a run of C's block columns
  // [colBegin, colEnd) and, for C's block rows colBegin.., their block row positions in the
  // target's panel (rel_ from relBegin on).
  struct Target {
    int supernode;
    int colBegin, colEnd;
    Index relBegin;
  };
  std::vector<Index> targetPtr_;  // per supernode, into targets_
  std::vector<Target> targets_;
  std::vector<int> rel_;
  Index maxUpdate_ = 0;  // largest C (scalar rows), for the workspace
  mutable std::vector<double> work_;
};

}  // namespace shearjam::linalg
