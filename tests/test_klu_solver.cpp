// KluSolver: solves against known solutions, refactorisation on a fixed pattern (and its fallback),
// pattern changes, singular matrices, the operation count.
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "shearjam/core/Errors.hpp"
#include "shearjam/linalg/KluSolver.hpp"

namespace {

using shearjam::Real;
using shearjam::linalg::CscMatrix;
using shearjam::linalg::KluSolver;
using Dense = std::vector<std::vector<Real>>;

// CSC of a dense row-major matrix; entries flagged in keep are stored even when zero (the model
// keeps explicit zeros so that the pattern survives value changes).
CscMatrix toCsc(const Dense& a, const Dense* keep = nullptr) {
  CscMatrix m;
  m.rows = static_cast<long>(a.size());
  m.cols = static_cast<long>(a.front().size());
  m.colPtr.push_back(0);
  for (long j = 0; j < m.cols; ++j) {
    for (long i = 0; i < m.rows; ++i) {
      if (a[i][j] != 0 || (keep && (*keep)[i][j] != 0)) {
        m.rowIdx.push_back(i);
        m.values.push_back(a[i][j]);
      }
    }
    m.colPtr.push_back(m.nonZeros());
  }
  return m;
}

std::vector<Real> multiply(const CscMatrix& m, const std::vector<Real>& x, bool transposed = false) {
  std::vector<Real> y(static_cast<std::size_t>(m.rows), 0.0);
  for (long j = 0; j < m.cols; ++j)
    for (long k = m.colPtr[j]; k < m.colPtr[j + 1]; ++k) {
      if (transposed)
        y[j] += m.values[k] * x[m.rowIdx[k]];
      else
        y[m.rowIdx[k]] += m.values[k] * x[j];
    }
  return y;
}

void expectNear(const std::vector<Real>& actual, const std::vector<Real>& expected, Real tol) {
  ASSERT_EQ(actual.size(), expected.size());
  for (std::size_t i = 0; i < actual.size(); ++i) EXPECT_NEAR(actual[i], expected[i], tol) << i;
}

// A nonsymmetric 5x5 sparse matrix (pattern and values both unsymmetric), diagonally weak enough
// that KLU has to pivot sensibly.
const Dense kMatrix = {{4, 0, 1, 0, 0},
                       {-1, 3, 0, 0, 2},
                       {0, 0, 5, -2, 0},
                       {2, 0, 0, 1, 0},
                       {0, 7, 0, 0, 6}};
const std::vector<Real> kSolution = {1.0, -2.0, 0.5, 3.0, -1.5};

}  // namespace

TEST(KluSolverTest, SolvesNonsymmetricSystem) {
  const CscMatrix A = toCsc(kMatrix);
  std::vector<Real> b = multiply(A, kSolution);
  KluSolver klu;
  EXPECT_FALSE(klu.factored());
  klu.factor(A);  // analyses on the way
  EXPECT_TRUE(klu.factored());
  klu.solve(b.data());
  expectNear(b, kSolution, 1e-13);
  EXPECT_EQ(klu.factorizations(), 1);
  EXPECT_EQ(klu.solves(), 1);
}

TEST(KluSolverTest, SolvesTransposedSystem) {
  const CscMatrix A = toCsc(kMatrix);
  std::vector<Real> b = multiply(A, kSolution, /*transposed=*/true);
  KluSolver klu;
  klu.factor(A);
  klu.solveTransposed(b.data());
  expectNear(b, kSolution, 1e-13);
}

TEST(KluSolverTest, RefactorsNewValuesOnSamePattern) {
  CscMatrix A = toCsc(kMatrix);
  KluSolver klu;
  klu.factor(A);
  for (std::size_t k = 0; k < A.values.size(); ++k) A.values[k] *= 1.0 + 0.1 * static_cast<Real>(k);
  std::vector<Real> b = multiply(A, kSolution);
  klu.factor(A);
  klu.solve(b.data());
  expectNear(b, kSolution, 1e-12);
  EXPECT_EQ(klu.factorizations(), 2);
  EXPECT_EQ(klu.fullFactorizations(), 1);  // the second one reused the pivot order
}

TEST(KluSolverTest, RefactorFallsBackWhenOldPivotVanishes) {
  // Full 2x2 pattern. The first values make the diagonal the natural pivots; the second set has
  // an exact zero where the first pivot was, so refactoring on the old order must not be used.
  const Dense keepAll = {{1, 1}, {1, 1}};
  KluSolver klu;
  klu.factor(toCsc({{2, 1}, {1, 2}}, &keepAll));
  const CscMatrix A = toCsc({{0, 1}, {1, 2}}, &keepAll);
  const std::vector<Real> x = {3.0, -4.0};
  std::vector<Real> b = multiply(A, x);
  klu.factor(A);
  klu.solve(b.data());
  expectNear(b, x, 1e-14);
  EXPECT_EQ(klu.fullFactorizations(), 2);
  EXPECT_GT(klu.pivotRatio(), 1e-12);
}

TEST(KluSolverTest, ForgetPatternThenDifferentPattern) {
  KluSolver klu;
  klu.factor(toCsc(kMatrix));
  const Dense other = {{2, 0, 0}, {1, 3, 0}, {0, -1, 4}};
  const CscMatrix B = toCsc(other);
  EXPECT_THROW(klu.factor(B), std::logic_error);  // stale symbolic analysis is refused
  klu.forgetPattern();
  EXPECT_FALSE(klu.factored());
  const std::vector<Real> x = {1.0, 2.0, 3.0};
  std::vector<Real> b = multiply(B, x);
  klu.factor(B);
  klu.solve(b.data());
  expectNear(b, x, 1e-14);
}

TEST(KluSolverTest, NumericallySingularMatrixThrowsRecoverable) {
  KluSolver klu;
  EXPECT_THROW(klu.factor(toCsc({{1, 2}, {2, 4}})), shearjam::RecoverableError);
  EXPECT_FALSE(klu.factored());
  std::vector<Real> b = {1.0, 1.0};
  EXPECT_THROW(klu.solve(b.data()), std::logic_error);
}

TEST(KluSolverTest, StructurallySingularMatrixThrowsRecoverable) {
  KluSolver klu;
  const Dense a = {{1, 0, 2}, {3, 0, 4}, {0, 0, 5}};  // empty middle column
  try {
    klu.factor(toCsc(a));
    FAIL() << "no exception";
  } catch (const shearjam::RecoverableError& e) {
    EXPECT_NE(std::string(e.what()).find("singular"), std::string::npos) << e.what();
  }
}

TEST(KluSolverTest, SingularRefactorThrowsAndRecovers) {
  const Dense keepAll = {{1, 1}, {1, 1}};
  KluSolver klu;
  klu.factor(toCsc({{2, 1}, {1, 2}}, &keepAll));
  EXPECT_THROW(klu.factor(toCsc({{1, 2}, {2, 4}}, &keepAll)), shearjam::RecoverableError);
  EXPECT_FALSE(klu.factored());
  // Same pattern, good values again: usable without a new analysis.
  const CscMatrix A = toCsc({{3, 1}, {1, 2}}, &keepAll);
  const std::vector<Real> x = {1.0, 1.0};
  std::vector<Real> b = multiply(A, x);
  klu.factor(A);
  klu.solve(b.data());
  expectNear(b, x, 1e-14);
}

TEST(KluSolverTest, MovedSolverKeepsFactorisation) {
  const CscMatrix A = toCsc(kMatrix);
  KluSolver first;
  first.factor(A);
  KluSolver second = std::move(first);
  std::vector<Real> b = multiply(A, kSolution);
  second.solve(b.data());
  expectNear(b, kSolution, 1e-13);
  KluSolver third;
  third = std::move(second);
  EXPECT_TRUE(third.factored());
}

// An arrow matrix (dense first row and column): eliminating the dense unknown first fills L and U
// completely, eliminating it last creates no fill. A given order is used, and solves correctly.
TEST(KluSolverTest, GivenOrderingIsUsed) {
  const long n = 30;
  Dense a(n, std::vector<Real>(n, 0.0));
  for (long i = 0; i < n; ++i) {
    a[i][i] = 10;
    if (i > 0) a[0][i] = a[i][0] = 1;
  }
  const CscMatrix A = toCsc(a);
  std::vector<Real> x(n);
  for (long i = 0; i < n; ++i) x[i] = 0.1 * static_cast<Real>(i) - 1;
  auto factorEntriesWith = [&](std::vector<long> order) {
    KluSolver klu;
    klu.setOrdering(std::move(order));
    klu.factor(A);
    std::vector<Real> b = multiply(A, x);
    klu.solve(b.data());
    expectNear(b, x, 1e-13);
    return klu.factorNonZeros();
  };
  std::vector<long> denseFirst(n), denseLast(n);
  for (long k = 0; k < n; ++k) {
    denseFirst[k] = k;
    denseLast[k] = (k + 1) % n;
  }
  EXPECT_EQ(factorEntriesWith(denseLast), 2 * (2 * n - 1));  // L and U are each half the arrow, diagonal included
  EXPECT_GT(factorEntriesWith(denseFirst), n * n / 2);
}

TEST(KluSolverTest, FlopsCountTheElimination) {
  // A diagonal matrix needs no elimination; a dense 2x2 needs l21 = a21 / a11 (one division) and
  // u22 = a22 - l21 u12 (a multiply and a subtract), whichever row KLU pivots on.
  KluSolver diagonal;
  diagonal.factor(toCsc({{2, 0}, {0, 3}}));
  EXPECT_EQ(diagonal.factorFlops(), 0);
  KluSolver dense;
  dense.factor(toCsc({{4, 1}, {2, 3}}));
  EXPECT_EQ(dense.factorFlops(), 3);
  EXPECT_THROW(KluSolver().factorFlops(), std::logic_error);
}
