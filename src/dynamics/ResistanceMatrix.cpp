#include "shearjam/dynamics/ResistanceMatrix.hpp"

#include "shearjam/core/Errors.hpp"

namespace shearjam {

ResistanceMatrix::ResistanceMatrix(std::vector<Real> radius, std::optional<Lubrication> lubrication)
    : radius_(std::move(radius)), lubrication_(std::move(lubrication)) {}

ResistanceMatrix::BlockSlots ResistanceMatrix::blockSlots(Index bi, Index bj) const {
  BlockSlots slots{};
  for (int c = 0; c < 3; ++c) {
    const Index col = 3 * bj + c;
    const Index begin = R_.outerIndexPtr()[col], end = R_.outerIndexPtr()[col + 1];
    const int* rows = R_.innerIndexPtr();
    for (int r = 0; r < 3; ++r) {
      const Index row = 3 * bi + r;
      const int* hit = std::lower_bound(rows + begin, rows + end, static_cast<int>(row));
      slots[3 * r + c] = hit - rows;
    }
  }
  return slots;
}

void ResistanceMatrix::setPattern(const std::vector<PairIndex>& pairs) {
  const Index n = 3 * static_cast<Index>(radius_.size());
  std::vector<Eigen::Triplet<Real>> entries;
  auto addBlock = [&](Index bi, Index bj) {
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) entries.emplace_back(3 * bi + r, 3 * bj + c, 0.0);
  };
  for (Index i = 0; i < static_cast<Index>(radius_.size()); ++i) addBlock(i, i);
  if (lubrication_)
    for (const PairIndex& p : pairs) {
      addBlock(p.i, p.j);
      addBlock(p.j, p.i);
    }
  R_ = Sparse(n, n);
  R_.setFromTriplets(entries.begin(), entries.end());
  R_.makeCompressed();
  diagonal_.resize(radius_.size());
  for (Index i = 0; i < static_cast<Index>(radius_.size()); ++i) diagonal_[i] = blockSlots(i, i);
  offDiagonal_.clear();
  if (lubrication_)
    for (const PairIndex& p : pairs) offDiagonal_.push_back({blockSlots(p.i, p.j), blockSlots(p.j, p.i)});
  cholesky_.analyzePattern(R_);
}

void ResistanceMatrix::startAssembly() {
  Real* v = R_.valuePtr();
  std::fill(v, v + R_.nonZeros(), 0.0);
  // One-body Stokes drag in model units: a_i, a_i, (4/3) a_i^3.
  for (std::size_t i = 0; i < radius_.size(); ++i) {
    const Real a = radius_[i];
    v[diagonal_[i][0]] += a;
    v[diagonal_[i][4]] += a;
    v[diagonal_[i][8]] += 4.0 / 3.0 * a * a * a;
  }
}

void ResistanceMatrix::addPairBlock(std::size_t k, int i, int j, const PairMatrix& m) {
  Real* v = R_.valuePtr();
  const BlockSlots* target[2][2] = {{&diagonal_[i], &offDiagonal_[k][0]}, {&offDiagonal_[k][1], &diagonal_[j]}};
  for (int a = 0; a < 2; ++a)
    for (int b = 0; b < 2; ++b)
      for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) v[(*target[a][b])[3 * r + c]] += m(3 * a + r, 3 * b + c);
}

void ResistanceMatrix::factorize() {
  ++factorizations_;
  if (!cholesky_.factorize(R_))
    throw RecoverableError("resistance matrix is not positive definite (Cholesky failed)");
}

void ResistanceMatrix::solveInPlace(Eigen::VectorXd& b) const { cholesky_.solveInPlace(b); }

void ResistanceMatrix::solveInPlace(Eigen::Matrix<Real, Eigen::Dynamic, 2>& B) const { cholesky_.solveInPlace(B); }

}  // namespace shearjam
