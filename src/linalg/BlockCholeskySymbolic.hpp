#pragma once
// The symbolic half of BlockCholesky (internal header): from the pattern of R to the elimination
// order, the supernode partition and each supernode's block rows (analyzePattern's steps 1-6).
// It needs none of the factor's storage; BlockCholesky.cpp lays that out and does the numbers.
#include <Eigen/SparseCore>
#include <vector>

#include "shearjam/linalg/BlockCholesky.hpp"

namespace shearjam::linalg::detail {

// The particle graph: one node per 3x3 block column, edges between coupled blocks (no self loops),
// symmetrised, each adjacency list sorted.
struct Graph {
  int n = 0;
  std::vector<int> ptr, adj;
};

Graph blockGraph(const Eigen::SparseMatrix<double>& A);

struct SymbolicFactor {
  BlockCholesky::Ordering used = BlockCholesky::Ordering::Natural;
  std::vector<int> perm;      // block column eliminated k-th, supernode by supernode
  std::vector<int> first;     // first column of each supernode, then the column count
  std::vector<int> pinv;      // inverse of perm
  std::vector<int> ofColumn;  // the supernode of each permuted column
  std::vector<Index> rowPtr;  // rows of supernode s: rows[rowPtr[s] .. rowPtr[s+1])
  std::vector<int> rows;
};

// Steps 1-6 on the particle graph of A.
SymbolicFactor analyseSymbolic(const Graph& g, const BlockCholesky::Options& options);

}  // namespace shearjam::linalg::detail
