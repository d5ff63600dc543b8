// BlockCholesky against Eigen's dense LLT: random symmetric positive definite block-sparse matrices
// (several sizes and shapes, disconnected components, a single block, explicit zeros in the
// pattern), indefinite matrices, refactorisation on a fixed pattern, and the resistance matrix R of
// a random packing.
#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <Eigen/Dense>
#include <limits>
#include <random>
#include <set>

#include "TestScenes.hpp"
#include "shearjam/linalg/BlockCholesky.hpp"

namespace shearjam {
namespace {

using Sparse = Eigen::SparseMatrix<double>;
using linalg::BlockCholesky;
using Ordering = BlockCholesky::Ordering;

// A block pattern: a set of block pairs (I, J), I < J.
using BlockPattern = std::set<std::pair<int, int>>;

// Random block-sparse SPD matrix on a block pattern: random off-diagonal blocks (both triangles,
// transposes of each other) and diagonal blocks made dominant. Blocks listed in zeroBlocks are kept
// in the pattern with explicit zero values.
Sparse randomSpd(int nb, const BlockPattern& pattern, std::mt19937& rng,
                 const BlockPattern& zeroBlocks = {}) {
  std::uniform_real_distribution<double> u(-1, 1);
  std::vector<Eigen::Triplet<double>> t;
  Eigen::MatrixXd diag = Eigen::MatrixXd::Zero(3 * nb, 3);
  for (const auto& [I, J] : pattern) {
    Eigen::Matrix3d B;
    for (int a = 0; a < 9; ++a) B(a % 3, a / 3) = zeroBlocks.count({I, J}) ? 0.0 : u(rng);
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) {
        t.emplace_back(3 * I + r, 3 * J + c, B(r, c));
        t.emplace_back(3 * J + c, 3 * I + r, B(r, c));
      }
    // Row sums of |B| keep the diagonal dominant (hence the matrix positive definite).
    for (int r = 0; r < 3; ++r) {
      diag(3 * I + r, r) += B.row(r).cwiseAbs().sum();
      diag(3 * J + r, r) += B.col(r).cwiseAbs().sum();
    }
  }
  for (int I = 0; I < nb; ++I) {
    Eigen::Matrix3d M;
    for (int a = 0; a < 9; ++a) M(a % 3, a / 3) = 0.3 * u(rng);
    Eigen::Matrix3d D = M * M.transpose() + Eigen::Matrix3d::Identity() * (0.5 + std::abs(u(rng)));
    D += diag.block<3, 3>(3 * I, 0);
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) t.emplace_back(3 * I + r, 3 * I + c, D(r, c));
  }
  Sparse A(3 * nb, 3 * nb);
  A.setFromTriplets(t.begin(), t.end());
  A.makeCompressed();
  return A;
}

// Random geometric-like pattern: each block coupled to a few random others.
BlockPattern randomPattern(int nb, int perNode, std::mt19937& rng) {
  BlockPattern p;
  if (nb < 2) return p;
  std::uniform_int_distribution<int> pick(0, nb - 1);
  for (int I = 0; I < nb; ++I)
    for (int k = 0; k < perNode; ++k) {
      const int J = pick(rng);
      if (J != I) p.emplace(std::min(I, J), std::max(I, J));
    }
  return p;
}

// A 2D lattice of w x h blocks with nearest and diagonal neighbours (like a dense packing).
BlockPattern latticePattern(int w, int h) {
  BlockPattern p;
  auto id = [&](int x, int y) { return y * w + x; };
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      if (x + 1 < w) p.emplace(id(x, y), id(x + 1, y));
      if (y + 1 < h) p.emplace(id(x, y), id(x, y + 1));
      if (x + 1 < w && y + 1 < h) p.emplace(id(x, y), id(x + 1, y + 1));
    }
  return p;
}

double relativeError(const Eigen::VectorXd& x, const Eigen::VectorXd& reference) {
  return (x - reference).norm() / reference.norm();
}

// Factorise with BlockCholesky and compare the solution of A x = b with dense LLT.
void expectSolvesLikeDense(const Sparse& A, Ordering ordering, double tolerance = 1e-12) {
  BlockCholesky chol(ordering);
  chol.analyzePattern(A);
  ASSERT_TRUE(chol.factorize(A));
  const Eigen::MatrixXd dense(A);
  const Eigen::LLT<Eigen::MatrixXd> llt(dense);
  ASSERT_EQ(llt.info(), Eigen::Success);
  const Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(A.rows(), -2.0, 3.0);
  Eigen::VectorXd x = b;
  chol.solveInPlace(x);
  EXPECT_LT(relativeError(x, llt.solve(b)), tolerance);
  EXPECT_LT((dense * x - b).norm() / b.norm(), tolerance);

  Eigen::Matrix<double, Eigen::Dynamic, 2> b2(A.rows(), 2);
  b2.col(0) = b;
  b2.col(1) = Eigen::VectorXd::Ones(A.rows());
  Eigen::Matrix<double, Eigen::Dynamic, 2> x2 = b2;
  chol.solveInPlace(x2);
  EXPECT_LT(relativeError(x2.col(0), llt.solve(b2.col(0))), tolerance);
  EXPECT_LT(relativeError(x2.col(1), llt.solve(b2.col(1))), tolerance);
}

const Ordering kOrderings[] = {Ordering::Automatic, Ordering::Amd, Ordering::Metis,
                               Ordering::NestedDissection, Ordering::Natural};

TEST(BlockCholeskyTest, RandomPatternsOfSeveralSizes) {
  std::mt19937 rng(11);
  for (int nb : {2, 5, 17, 60, 200})
    for (int perNode : {1, 3, 6})
      for (Ordering o : kOrderings) {
        SCOPED_TRACE(::testing::Message() << "nb " << nb << " perNode " << perNode << " ordering "
                                        << static_cast<int>(o));
        expectSolvesLikeDense(randomSpd(nb, randomPattern(nb, perNode, rng), rng), o);
      }
}

TEST(BlockCholeskyTest, LatticePatterns) {
  std::mt19937 rng(12);
  for (auto [w, h] : {std::pair{1, 1}, {1, 30}, {7, 7}, {25, 20}})
    for (Ordering o : kOrderings) {
      SCOPED_TRACE(::testing::Message() << w << "x" << h << " ordering " << static_cast<int>(o));
      expectSolvesLikeDense(randomSpd(w * h, latticePattern(w, h), rng), o);
    }
}

TEST(BlockCholeskyTest, SingleBlock) {
  std::mt19937 rng(13);
  for (Ordering o : kOrderings) expectSolvesLikeDense(randomSpd(1, {}, rng), o);
}

TEST(BlockCholeskyTest, DenseBlockMatrix) {
  std::mt19937 rng(14);
  BlockPattern all;
  for (int I = 0; I < 40; ++I)
    for (int J = I + 1; J < 40; ++J) all.emplace(I, J);
  for (Ordering o : kOrderings) expectSolvesLikeDense(randomSpd(40, all, rng), o);
}

TEST(BlockCholeskyTest, DisconnectedComponents) {
  std::mt19937 rng(15);
  // Three lattices side by side with no coupling, plus isolated blocks.
  BlockPattern p;
  int offset = 0;
  for (auto [w, h] : {std::pair{6, 5}, {10, 3}, {4, 4}}) {
    for (auto [I, J] : latticePattern(w, h)) p.emplace(I + offset, J + offset);
    offset += w * h;
  }
  const int nb = offset + 7;
  for (Ordering o : kOrderings) expectSolvesLikeDense(randomSpd(nb, p, rng), o);
  // Nothing coupled at all: a block-diagonal matrix.
  for (Ordering o : kOrderings) expectSolvesLikeDense(randomSpd(50, {}, rng), o);
}

TEST(BlockCholeskyTest, ExplicitZerosInPattern) {
  std::mt19937 rng(16);
  const BlockPattern p = latticePattern(9, 8);
  BlockPattern zeros;
  int k = 0;
  for (const auto& e : p)
    if (k++ % 3 == 0) zeros.insert(e);
  const Sparse A = randomSpd(72, p, rng, zeros);
  for (Ordering o : kOrderings) expectSolvesLikeDense(A, o);
}

TEST(BlockCholeskyTest, RefactorisesNewValuesOnSamePattern) {
  std::mt19937 rng(17);
  const BlockPattern p = randomPattern(120, 4, rng);
  const Sparse A1 = randomSpd(120, p, rng);
  const Sparse A2 = randomSpd(120, p, rng);
  ASSERT_EQ(A1.nonZeros(), A2.nonZeros());
  BlockCholesky chol;
  chol.analyzePattern(A1);
  const Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(A1.rows(), 1.0, 2.0);
  for (const Sparse* A : {&A1, &A2, &A1}) {
    ASSERT_TRUE(chol.factorize(*A));
    Eigen::VectorXd x = b;
    chol.solveInPlace(x);
    const Eigen::VectorXd reference = Eigen::MatrixXd(*A).llt().solve(b);
    EXPECT_LT(relativeError(x, reference), 1e-12);
  }
}

TEST(BlockCholeskyTest, RejectsIndefiniteMatrix) {
  std::mt19937 rng(18);
  const BlockPattern p = latticePattern(6, 6);
  Sparse A = randomSpd(36, p, rng);
  BlockCholesky chol;
  chol.analyzePattern(A);
  ASSERT_TRUE(chol.factorize(A));
  // Subtract a multiple of the identity larger than the smallest eigenvalue.
  const double smallest = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(Eigen::MatrixXd(A)).eigenvalues()[0];
  Sparse shifted = A;
  for (int k = 0; k < shifted.outerSize(); ++k)
    for (Sparse::InnerIterator it(shifted, k); it; ++it)
      if (it.row() == it.col()) it.valueRef() -= smallest + 0.5;
  EXPECT_FALSE(chol.factorize(shifted));
  EXPECT_THROW(
      {
        Eigen::VectorXd x = Eigen::VectorXd::Ones(A.rows());
        chol.solveInPlace(x);
      },
      std::logic_error);
  // A negative diagonal entry in the very first pivot, and a NaN.
  Sparse negative = A;
  negative.coeffRef(0, 0) = -1;
  EXPECT_FALSE(chol.factorize(negative));
  Sparse nan = A;
  nan.coeffRef(50, 50) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(chol.factorize(nan));
  // The pattern still works with good values afterwards.
  EXPECT_TRUE(chol.factorize(A));
}

TEST(BlockCholeskyTest, RejectsMisalignedPattern) {
  Sparse A(6, 6);
  A.insert(0, 0) = 1;
  A.makeCompressed();
  BlockCholesky chol;
  EXPECT_THROW(chol.analyzePattern(A), std::invalid_argument);
  Sparse B(5, 5);
  B.makeCompressed();
  EXPECT_THROW(chol.analyzePattern(B), std::invalid_argument);
}

// The resistance matrix of a random packing at phi = 0.8 with lubrication: what the class is for.
TEST(BlockCholeskyTest, ResistanceMatrixOfRandomPacking) {
  for (int n : {60, 400}) {
    const testing::PackedModel m = testing::packedModel(n, 0.8, 3);
    const Sparse& R = m.model->resistance().matrix();
    for (Ordering o : kOrderings) {
      SCOPED_TRACE(::testing::Message() << "n " << n << " ordering " << static_cast<int>(o));
      expectSolvesLikeDense(R, o);  // measured: relative errors up to 3e-14
    }
  }
}

}  // namespace
}  // namespace shearjam
