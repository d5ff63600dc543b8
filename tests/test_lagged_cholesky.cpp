// The lagged-factorisation solver of the resistance matrix (linalg/LaggedCholesky.hpp): the answer
// is always the solution for the current matrix, whether it came from the held factorisation, from
// conjugate gradients preconditioned by an older one, or from a refactorisation; and a model that
// reuses factorisations gives the same rates as one that factorises at every evaluation.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <random>

#include "TestScenes.hpp"
#include "shearjam/core/Errors.hpp"
#include "shearjam/linalg/LaggedCholesky.hpp"

namespace shearjam {
namespace {

using linalg::LaggedCholesky;
using Sparse = LaggedCholesky::Sparse;

// The solver's error target: CG answers must be within a small multiple of it.
const Real kTolerance = LaggedCholesky::Settings{}.relativeTolerance;

// A random symmetric positive definite matrix of `blocks` x `blocks` 3x3 blocks on a random
// symmetric block pattern (both triangles stored, as R is), made positive definite by diagonal
// dominance with margin `diagonal`.
Sparse randomSpd(int blocks, unsigned seed, Real diagonal = 4) {
  const int n = 3 * blocks;
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> pick(0, blocks - 1);
  std::uniform_real_distribution<Real> value(-1, 1);
  std::vector<Eigen::Triplet<Real>> t;
  Eigen::VectorXd rowSum = Eigen::VectorXd::Zero(n);
  auto entry = [&](int i, int j, Real v) {
    t.emplace_back(i, j, v);
    t.emplace_back(j, i, v);
    rowSum(i) += std::abs(v);
    rowSum(j) += std::abs(v);
  };
  for (int k = 0; k < 3 * blocks; ++k) {
    const int I = pick(rng), J = pick(rng);
    if (I == J) continue;
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) entry(3 * I + r, 3 * J + c, value(rng));
  }
  for (int I = 0; I < blocks; ++I)  // the diagonal blocks' off-diagonal entries
    for (int r = 0; r < 3; ++r)
      for (int c = r + 1; c < 3; ++c) entry(3 * I + r, 3 * I + c, value(rng));
  for (int i = 0; i < n; ++i) t.emplace_back(i, i, rowSum(i) + diagonal * (1 + std::abs(value(rng))));
  Sparse A(n, n);
  A.setFromTriplets(t.begin(), t.end());
  A.makeCompressed();
  return A;
}

// The same pattern with every value scaled by (1 + eps * noise), kept symmetric and SPD.
Sparse drifted(const Sparse& A, Real eps, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<Real> noise(-1, 1);
  Sparse B = A;
  for (int j = 0; j < B.outerSize(); ++j)
    for (Sparse::InnerIterator it(B, j); it; ++it)
      if (it.row() <= it.col()) {
        const Real f = 1 + eps * noise(rng);
        it.valueRef() *= f;
        B.coeffRef(it.col(), it.row()) = it.value();  // mirror into the other triangle
      }
  return B;
}

Eigen::VectorXd denseSolve(const Sparse& A, const Eigen::VectorXd& b) {
  return Eigen::MatrixXd(A).llt().solve(b);
}

Real relativeError(const Eigen::VectorXd& x, const Eigen::VectorXd& exact) {
  return (x - exact).lpNorm<Eigen::Infinity>() / exact.lpNorm<Eigen::Infinity>();
}

TEST(LaggedCholesky, FirstMatrixIsFactorisedAndSolvedDirectly) {
  const Sparse A = randomSpd(20, 1);
  LaggedCholesky solver;
  solver.analyzePattern(A);
  solver.setMatrix(A);
  EXPECT_EQ(solver.factorizations(), 1);
  const Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(A.rows(), -1, 2);
  Eigen::VectorXd x = b;
  solver.solveInPlace(x);
  EXPECT_LT(relativeError(x, denseSolve(A, b)), 1e-13);
  EXPECT_EQ(solver.iterations(), 0);
}

TEST(LaggedCholesky, DriftedMatrixIsSolvedByPreconditionedCgWithoutRefactorising) {
  const Sparse A = randomSpd(400, 2);  // large enough for a factorisation to cost more than a few CG sweeps
  const int n = static_cast<int>(A.rows());
  const Sparse B = drifted(A, 1e-3, 3);
  LaggedCholesky solver;
  solver.analyzePattern(A);
  solver.setMatrix(A);
  solver.setMatrix(B);
  const Eigen::VectorXd b = Eigen::VectorXd::Random(n);
  Eigen::VectorXd x = b;
  solver.solveInPlace(x);
  EXPECT_EQ(solver.factorizations(), 1);
  EXPECT_GT(solver.iterations(), 0);
  EXPECT_LT(relativeError(x, denseSolve(B, b)), 10 * kTolerance);
  // The stale answer would be wrong at the level of the drift: the test can tell them apart.
  EXPECT_GT(relativeError(denseSolve(A, b), denseSolve(B, b)), 1e-6);
}

TEST(LaggedCholesky, LargeDriftRefactorises) {
  // Off-diagonal values scaled by up to +-50 %, diagonal kept dominant so that B stays SPD.
  const Sparse A = randomSpd(400, 4, 0.01);
  Sparse B = drifted(A, 0.5, 5);
  for (int i = 0; i < B.rows(); ++i) B.coeffRef(i, i) = 2 * A.coeff(i, i);
  LaggedCholesky solver;
  solver.analyzePattern(A);
  solver.setMatrix(A);
  solver.setMatrix(B);
  const Eigen::VectorXd b = Eigen::VectorXd::Random(A.rows());
  Eigen::VectorXd x = b;
  solver.solveInPlace(x);
  EXPECT_LT(relativeError(x, denseSolve(B, b)), 10 * kTolerance);
  // Either CG gave up and B was factorised now, or it needed enough sweeps to ask for a fresh
  // factorisation at the next matrix.
  const long before = solver.factorizations();
  solver.setMatrix(B);
  EXPECT_EQ(solver.factorizations(), 2);
  EXPECT_GE(before, 1);
}

TEST(LaggedCholesky, UnchangedValuesNeedNoIterations) {
  const Sparse A = randomSpd(17, 6);
  const Sparse copy = A;
  LaggedCholesky solver;
  solver.analyzePattern(A);
  solver.setMatrix(A);
  solver.setMatrix(copy);
  Eigen::VectorXd x = Eigen::VectorXd::Ones(A.rows());
  solver.solveInPlace(x);
  EXPECT_EQ(solver.iterations(), 0);
  EXPECT_EQ(solver.factorizations(), 1);
  EXPECT_LT(relativeError(x, denseSolve(A, Eigen::VectorXd::Ones(A.rows()))), 1e-13);
}

TEST(LaggedCholesky, ColumnsAreSolvedTogetherAsSingly) {
  const Sparse A = randomSpd(24, 7);
  const Sparse B = drifted(A, 1e-2, 8);
  Eigen::Matrix<Real, Eigen::Dynamic, 2> rhs = Eigen::Matrix<Real, Eigen::Dynamic, 2>::Random(A.rows(), 2);
  rhs.col(1).setZero();  // a zero column converges at once and must stay zero
  LaggedCholesky solver;
  solver.analyzePattern(A);
  solver.setMatrix(A);
  solver.setMatrix(B);
  Eigen::Matrix<Real, Eigen::Dynamic, 2> X = rhs;
  solver.solveInPlace(X);
  EXPECT_LT(relativeError(X.col(0), denseSolve(B, rhs.col(0))), 10 * kTolerance);
  EXPECT_EQ(X.col(1).lpNorm<Eigen::Infinity>(), 0);
  EXPECT_EQ(solver.solves(), 2);
}

TEST(LaggedCholesky, WithoutLaggingEveryMatrixIsFactorised) {
  const Sparse A = randomSpd(14, 9);
  LaggedCholesky solver(LaggedCholesky::Settings{kTolerance, false});
  solver.analyzePattern(A);
  solver.setMatrix(A);
  solver.setMatrix(drifted(A, 1e-6, 10));
  EXPECT_EQ(solver.factorizations(), 2);
}

TEST(LaggedCholesky, IndefiniteMatrixIsReportedWhenFactorised) {
  Sparse A = randomSpd(10, 11);
  A.coeffRef(5, 5) = -100;
  LaggedCholesky solver;
  solver.analyzePattern(A);
  EXPECT_THROW(solver.setMatrix(A), RecoverableError);
}

// Along a short trajectory of nearby dense configurations, a model that reuses the resistance
// factorisation returns the rates of one that factorises R at every evaluation.
TEST(LaggedCholesky, ModelRatesMatchFreshFactorisations) {
  const Scene scene = testing::withAllEffects(testing::bidisperseScene(150, 0.82, 3));
  const auto x0 = testing::partiallyRelaxed(scene, testing::randomPositions(scene, 4), 0.02);
  StressControlledModel lagged(scene);
  StressControlledModel fresh(scene, LaggedCholesky::Settings{kTolerance, false});
  std::vector<Real> y = lagged.makeState(x0, std::vector<Real>(x0.size(), 0.0), 0.0);
  fresh.makeState(x0, std::vector<Real>(x0.size(), 0.0), 0.0);
  lagged.setImposedStress(1);
  fresh.setImposedStress(1);
  std::mt19937 rng(5);
  std::normal_distribution<Real> kick(0, 1e-6);  // the size of a Newton correction
  for (int k = 0; k < 8; ++k) {
    for (Index i = 0; i < lagged.layout().particles; ++i) {
      y[lagged.layout().x(i)] += kick(rng);
      y[lagged.layout().y(i)] += kick(rng);
    }
    const Evaluation& a = lagged.evaluate(y.data());
    const Evaluation& b = fresh.evaluate(y.data());
    EXPECT_NEAR(a.shearRate, b.shearRate, 10 * kTolerance * std::abs(b.shearRate));
    EXPECT_LT((a.rates - b.rates).lpNorm<Eigen::Infinity>(), 10 * kTolerance * b.rates.lpNorm<Eigen::Infinity>());
  }
  EXPECT_LT(lagged.resistance().solver().factorizations(), fresh.resistance().solver().factorizations());
}

}  // namespace
}  // namespace shearjam
