#include "shearjam/linalg/BlockCholesky.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "BlockCholeskySymbolic.hpp"

namespace shearjam::linalg {
namespace {

using MatrixMap = Eigen::Map<Eigen::MatrixXd, 0, Eigen::OuterStride<>>;
using ConstMatrixMap = Eigen::Map<const Eigen::MatrixXd, 0, Eigen::OuterStride<>>;

// Dense in-place Cholesky of the leading n x n block of a column-major array (leading dimension
// ld); reads and writes the lower triangle only. False if a pivot is not positive.
bool denseCholesky(double* a, Index n, Index ld) {
  MatrixMap m(a, n, n, Eigen::OuterStride<>(ld));
  Eigen::LLT<Eigen::Ref<Eigen::MatrixXd>, Eigen::Lower> llt(m);
  if (llt.info() != Eigen::Success) return false;
  for (Index k = 0; k < n; ++k)
    if (!(m(k, k) > 0) || !std::isfinite(m(k, k))) return false;
  return true;
}

}  // namespace

// Steps 1-6 (symbolic, BlockCholeskySymbolic.cpp), then 7-9: the factor's storage and index maps.
void BlockCholesky::analyzePattern(const Eigen::SparseMatrix<double>& A) {
  factored_ = false;
  const detail::Graph g = detail::blockGraph(A);
  nb_ = g.n;
  detail::SymbolicFactor f = detail::analyseSymbolic(g, options_);
  rowPtr_ = std::move(f.rowPtr);
  rows_ = std::move(f.rows);
  perm_ = std::move(f.perm);
  first_ = std::move(f.first);
  layOutPanels(f.used);
  mapLoads(A, f.pinv, f.ofColumn);
  mapUpdateScatter(f.ofColumn);
}

// 7. Panels, the update workspace and the statistics (flop count).
void BlockCholesky::layOutPanels(Ordering used) {
  const int ns = static_cast<int>(first_.size()) - 1;
  panel_.assign(ns + 1, 0);
  stats_ = Statistics{};
  maxUpdate_ = 0;
  for (int s = 0; s < ns; ++s) {
    const Index w = 3 * (first_[s + 1] - first_[s]);
    const Index r = 3 * (rowPtr_[s + 1] - rowPtr_[s]);
    panel_[s + 1] = panel_[s] + (w + r) * w;
    maxUpdate_ = std::max(maxUpdate_, r);
    const double wd = double(w), rd = double(r);
    stats_.flops += 2 * (wd * wd * wd / 6 + rd * wd * wd / 2 + rd * rd * wd / 2);
  }
  // resize, not assign: factorize overwrites both, and a re-analysis of a similar pattern then
  // costs no memory traffic for them.
  Lx_.resize(static_cast<std::size_t>(panel_[ns]));
  work_.resize(static_cast<std::size_t>(maxUpdate_ * maxUpdate_));
  stats_.ordering = used;
  stats_.blockColumns = nb_;
  stats_.supernodes = ns;
  stats_.factorEntries = panel_[ns];
}

Index BlockCholesky::blockRowIn(int s, int i) const {
  if (i >= first_[s] && i < first_[s + 1]) return i - first_[s];
  const int* b = rows_.data() + rowPtr_[s];
  const int* e = rows_.data() + rowPtr_[s + 1];
  const int* hit = std::lower_bound(b, e, i);
  return (hit != e && *hit == i) ? (first_[s + 1] - first_[s]) + (hit - b) : -1;
}

// 8. Where each lower-triangle value of A goes in the panels.
void BlockCholesky::mapLoads(const Eigen::SparseMatrix<double>& A, const std::vector<int>& pinv,
                             const std::vector<int>& colSuper) {
  load_.clear();
  const int* outer = A.outerIndexPtr();
  const int* inner = A.innerIndexPtr();
  for (int col = 0; col < 3 * nb_; ++col) {
    const int pj = pinv[col / 3], c = col % 3;
    const int s = colSuper[pj];
    const Index m = 3 * (first_[s + 1] - first_[s] + rowPtr_[s + 1] - rowPtr_[s]);
    for (int p = outer[col]; p < outer[col + 1]; ++p) {
      const int pi = pinv[inner[p] / 3], a = inner[p] % 3;
      if (pi < pj) continue;  // upper triangle of the permuted matrix: the transpose is read
      const Index blockRow = blockRowIn(s, pi);
      load_.emplace_back(p, panel_[s] + (3 * (pj - first_[s]) + c) * m + 3 * blockRow + a);
    }
  }
}

// 9. Scatter maps of the updates: C's block rows are grouped by the supernode they belong to.
void BlockCholesky::mapUpdateScatter(const std::vector<int>& colSuper) {
  const int ns = static_cast<int>(first_.size()) - 1;
  targetPtr_.assign(1, 0);
  targets_.clear();
  rel_.clear();
  for (int s = 0; s < ns; ++s) {
    const Index begin = rowPtr_[s], r = rowPtr_[s + 1] - begin;
    Index j = 0;
    while (j < r) {
      const int t = colSuper[rows_[begin + j]];
      Index jEnd = j;
      while (jEnd < r && rows_[begin + jEnd] < first_[t + 1]) ++jEnd;
      targets_.push_back(Target{t, static_cast<int>(j), static_cast<int>(jEnd),
                                static_cast<Index>(rel_.size())});
      for (Index i = j; i < r; ++i) {
        const Index pos = blockRowIn(t, rows_[begin + i]);
        if (pos < 0) throw std::logic_error("BlockCholesky: symbolic structure is not closed");
        rel_.push_back(static_cast<int>(pos));
      }
      j = jEnd;
    }
    targetPtr_.push_back(static_cast<Index>(targets_.size()));
  }
}

bool BlockCholesky::factorize(const Eigen::SparseMatrix<double>& A) {
  factored_ = false;
  if (A.rows() != 3 * nb_ || A.cols() != 3 * nb_)
    throw std::invalid_argument("BlockCholesky: matrix size differs from the analysed pattern");
  const double* ax = A.valuePtr();
  double* lx = Lx_.data();
  std::fill(Lx_.begin(), Lx_.end(), 0.0);
  for (const auto& [src, dst] : load_) lx[dst] = ax[src];

  const int ns = static_cast<int>(first_.size()) - 1;
  double* C = work_.data();
  for (int s = 0; s < ns; ++s) {
    const Index w = 3 * (first_[s + 1] - first_[s]);
    const Index rb = rowPtr_[s + 1] - rowPtr_[s];
    const Index r = 3 * rb, m = w + r;
    double* P = lx + panel_[s];
    if (!denseCholesky(P, w, m)) return false;
    if (r == 0) continue;
    MatrixMap L21(P + w, r, w, Eigen::OuterStride<>(m));
    ConstMatrixMap L11(P, w, w, Eigen::OuterStride<>(m));
    L11.transpose().triangularView<Eigen::Upper>().solveInPlace<Eigen::OnTheRight>(L21);
    // C = L21 L21^T, lower triangle only (the strict upper parts of C's diagonal 3x3 blocks are
    // left as they are and never read).
    Eigen::Map<Eigen::MatrixXd> Cm(C, r, r);
    Cm.triangularView<Eigen::Lower>().setZero();
    Cm.selfadjointView<Eigen::Lower>().rankUpdate(L21, 1.0);
    for (Index q = targetPtr_[s]; q < targetPtr_[s + 1]; ++q) {
      const Target& tg = targets_[q];
      const int t = tg.supernode;
      const Index mt = 3 * (first_[t + 1] - first_[t] + rowPtr_[t + 1] - rowPtr_[t]);
      double* T = lx + panel_[t];
      const int* rel = rel_.data() + tg.relBegin - tg.colBegin;  // rel[i] for i >= colBegin
      for (int j = tg.colBegin; j < tg.colEnd; ++j) {
        const Index colT = 3 * Index(rel[j]);  // C's block column j is a column of t's diagonal
        for (int c = 0; c < 3; ++c) {
          double* tc = T + (colT + c) * mt;
          const double* cc = C + (3 * Index(j) + c) * r;
          for (int a = c; a < 3; ++a) tc[colT + a] -= cc[3 * Index(j) + a];  // diagonal block
          for (Index i = j + 1; i < rb; ++i) {
            double* dst = tc + 3 * Index(rel[i]);
            const double* src = cc + 3 * i;
            dst[0] -= src[0];
            dst[1] -= src[1];
            dst[2] -= src[2];
          }
        }
      }
    }
  }
  factored_ = true;
  return true;
}

template <int Cols>
void BlockCholesky::solveColumns(double* x, Index ld) const {
  using Block = Eigen::Matrix<double, Eigen::Dynamic, Cols>;
  using BlockMap = Eigen::Map<Block, 0, Eigen::OuterStride<>>;
  const int ns = static_cast<int>(first_.size()) - 1;
  const double* lx = Lx_.data();
  Block tmp(maxUpdate_, Cols);
  BlockMap y(x, 3 * nb_, Cols, Eigen::OuterStride<>(ld));
  // Forward: L y = b, supernode by supernode.
  for (int s = 0; s < ns; ++s) {
    const Index w = 3 * (first_[s + 1] - first_[s]);
    const Index rb = rowPtr_[s + 1] - rowPtr_[s], r = 3 * rb, m = w + r;
    const double* P = lx + panel_[s];
    auto ys = y.middleRows(3 * Index(first_[s]), w);
    ConstMatrixMap(P, w, w, Eigen::OuterStride<>(m)).triangularView<Eigen::Lower>().solveInPlace(ys);
    if (r == 0) continue;
    tmp.topRows(r).noalias() = ConstMatrixMap(P + w, r, w, Eigen::OuterStride<>(m)) * ys;
    const int* rows = rows_.data() + rowPtr_[s];
    for (Index q = 0; q < rb; ++q)
      for (int a = 0; a < 3; ++a) y.row(3 * Index(rows[q]) + a) -= tmp.row(3 * q + a);
  }
  // Backward: L^T x = y, in reverse.
  for (int s = ns - 1; s >= 0; --s) {
    const Index w = 3 * (first_[s + 1] - first_[s]);
    const Index rb = rowPtr_[s + 1] - rowPtr_[s], r = 3 * rb, m = w + r;
    const double* P = lx + panel_[s];
    auto ys = y.middleRows(3 * Index(first_[s]), w);
    if (r > 0) {
      const int* rows = rows_.data() + rowPtr_[s];
      for (Index q = 0; q < rb; ++q)
        for (int a = 0; a < 3; ++a) tmp.row(3 * q + a) = y.row(3 * Index(rows[q]) + a);
      ys.noalias() -= ConstMatrixMap(P + w, r, w, Eigen::OuterStride<>(m)).transpose() * tmp.topRows(r);
    }
    ConstMatrixMap(P, w, w, Eigen::OuterStride<>(m)).transpose().triangularView<Eigen::Upper>().solveInPlace(ys);
  }
}

void BlockCholesky::solveInPlace(Eigen::VectorXd& b) const {
  if (!factored_) throw std::logic_error("BlockCholesky: no successful factorisation");
  if (b.size() != 3 * nb_) throw std::invalid_argument("BlockCholesky: right-hand side size");
  Eigen::VectorXd y(b.size());
  for (Index k = 0; k < nb_; ++k)
    for (int a = 0; a < 3; ++a) y[3 * k + a] = b[3 * Index(perm_[k]) + a];
  solveColumns<1>(y.data(), y.size());
  for (Index k = 0; k < nb_; ++k)
    for (int a = 0; a < 3; ++a) b[3 * Index(perm_[k]) + a] = y[3 * k + a];
}

void BlockCholesky::solveInPlace(Eigen::Matrix<double, Eigen::Dynamic, 2>& b) const {
  if (!factored_) throw std::logic_error("BlockCholesky: no successful factorisation");
  if (b.rows() != 3 * nb_) throw std::invalid_argument("BlockCholesky: right-hand side size");
  Eigen::Matrix<double, Eigen::Dynamic, 2> y(b.rows(), 2);
  for (Index k = 0; k < nb_; ++k)
    for (int a = 0; a < 3; ++a) y.row(3 * k + a) = b.row(3 * Index(perm_[k]) + a);
  solveColumns<2>(y.data(), y.rows());
  for (Index k = 0; k < nb_; ++k)
    for (int a = 0; a < 3; ++a) b.row(3 * Index(perm_[k]) + a) = y.row(3 * k + a);
}

}  // namespace shearjam::linalg
