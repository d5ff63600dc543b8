#include "BlockCholeskySymbolic.hpp"

#include "MetisSignalShield.hpp"

#include <amd.h>
#include <cholmod.h>

#include <algorithm>
#include <limits>
#include <numeric>
#include <stdexcept>

namespace shearjam::linalg::detail {

Graph blockGraph(const Eigen::SparseMatrix<double>& A) {
  if (A.rows() != A.cols() || A.rows() % 3 != 0)
    throw std::invalid_argument("BlockCholesky: matrix must be square with 3x3 blocks");
  if (!A.isCompressed()) throw std::invalid_argument("BlockCholesky: matrix must be compressed");
  const int nb = static_cast<int>(A.rows() / 3);
  const int* outer = A.outerIndexPtr();
  const int* inner = A.innerIndexPtr();
  // Block alignment: the three scalar columns of a block column have the same rows, and those rows
  // come in complete, consecutive triples 3I, 3I+1, 3I+2. Each coupling I-J is entered in both
  // adjacency lists (bucketed by a counting pass), so that a pattern stored by one triangle only
  // would still give the symmetric graph.
  auto checkedBlockRows = [&](int J) {
    const int len = outer[3 * J + 1] - outer[3 * J];
    if (len % 3 != 0) throw std::invalid_argument("BlockCholesky: pattern is not 3x3-block aligned");
    for (int c = 1; c < 3; ++c)
      if (outer[3 * J + c + 1] - outer[3 * J + c] != len ||
          !std::equal(inner + outer[3 * J], inner + outer[3 * J + 1], inner + outer[3 * J + c]))
        throw std::invalid_argument("BlockCholesky: pattern is not 3x3-block aligned");
    for (int p = outer[3 * J]; p < outer[3 * J + 1]; p += 3) {
      const int I = inner[p] / 3;
      if (inner[p] != 3 * I || inner[p + 1] != 3 * I + 1 || inner[p + 2] != 3 * I + 2)
        throw std::invalid_argument("BlockCholesky: pattern is not 3x3-block aligned");
    }
  };
  std::vector<int> degree(nb + 1, 0);
  for (int J = 0; J < nb; ++J) {
    checkedBlockRows(J);
    for (int p = outer[3 * J]; p < outer[3 * J + 1]; p += 3)
      if (inner[p] / 3 != J) {
        ++degree[J];
        ++degree[inner[p] / 3];
      }
  }
  std::vector<int> start(nb + 1, 0);
  for (int J = 0; J < nb; ++J) start[J + 1] = start[J] + degree[J];
  std::vector<int> both(start[nb]), fillPos(start.begin(), start.end() - 1);
  for (int J = 0; J < nb; ++J)
    for (int p = outer[3 * J]; p < outer[3 * J + 1]; p += 3) {
      const int I = inner[p] / 3;
      if (I == J) continue;
      both[fillPos[J]++] = I;
      both[fillPos[I]++] = J;
    }
  Graph g;
  g.n = nb;
  g.ptr.assign(nb + 1, 0);
  g.adj.reserve(both.size() / 2);
  for (int J = 0; J < nb; ++J) {
    int* b = both.data() + start[J];
    int* e = both.data() + start[J + 1];
    std::sort(b, e);
    g.adj.insert(g.adj.end(), b, std::unique(b, e));
    g.ptr[J + 1] = static_cast<int>(g.adj.size());
  }
  return g;
}

namespace {

std::vector<int> amdOrdering(const Graph& g) {
  std::vector<int> perm(g.n);
  if (g.adj.empty()) {  // no coupling (AMD refuses an empty index array): any order is exact
    std::iota(perm.begin(), perm.end(), 0);
    return perm;
  }
  double control[AMD_CONTROL], info[AMD_INFO];
  amd_defaults(control);
  if (amd_order(g.n, g.ptr.data(), g.adj.data(), perm.data(), control, info) < AMD_OK)
    throw std::runtime_error("BlockCholesky: AMD ordering failed");
  return perm;
}

// METIS_NodeND (or CHOLMOD's nested dissection) through CHOLMOD's interface (the one way METIS is
// reachable here). CHOLMOD wants a symmetric matrix stored by its upper triangle.
std::vector<int> metisOrdering(const Graph& g, bool cholmodNestedDissection) {
  std::vector<int> perm(g.n);
  if (g.n == 0) return perm;
  std::vector<int> ptr(g.n + 1, 0), idx;
  idx.reserve(g.adj.size() / 2);
  for (int j = 0; j < g.n; ++j) {
    for (int p = g.ptr[j]; p < g.ptr[j + 1]; ++p)
      if (g.adj[p] < j) idx.push_back(g.adj[p]);
    ptr[j + 1] = static_cast<int>(idx.size());
  }
  if (idx.empty()) idx.push_back(0);  // CHOLMOD refuses a null index array
  cholmod_common common;
  cholmod_start(&common);
  common.print = 0;
  cholmod_sparse S{};
  S.nrow = S.ncol = static_cast<std::size_t>(g.n);
  S.nzmax = idx.size();
  S.p = ptr.data();
  S.i = idx.data();
  S.stype = 1;
  S.itype = CHOLMOD_INT;
  S.xtype = CHOLMOD_PATTERN;
  S.dtype = CHOLMOD_DOUBLE;
  S.sorted = 1;
  S.packed = 1;
  int ok = 0;
  const MetisSignalShield shield;  // METIS traps SIGTERM for itself while it runs
  if (cholmodNestedDissection) {
    std::vector<int> cparent(g.n), cmember(g.n);
    ok = cholmod_nested_dissection(&S, nullptr, 0, perm.data(), cparent.data(), cmember.data(),
                                   &common) > 0;
  } else {
    ok = cholmod_metis(&S, nullptr, 0, 0, perm.data(), &common);
  }
  cholmod_finish(&common);
  if (!ok) throw std::runtime_error("BlockCholesky: METIS ordering failed");
  return perm;
}

// Column structures of the block factor L for the elimination order perm (George & Liu's
// symbolic factorisation: struct(k) = adj(k) beyond k, united with the structures of k's children
// in the elimination tree, less k). Returns the elimination tree parents and the off-diagonal block
// counts per column (in permuted numbering).
void blockColumnCounts(const Graph& g, const std::vector<int>& perm, std::vector<int>& parent,
                       std::vector<int>& count) {
  const int n = g.n;
  std::vector<int> pinv(n);
  for (int k = 0; k < n; ++k) pinv[perm[k]] = k;
  parent.assign(n, -1);
  count.assign(n, 0);
  std::vector<std::vector<int>> structure(n);
  std::vector<int> childHead(n, -1), nextChild(n, -1), mark(n, -1);
  for (int k = 0; k < n; ++k) {
    std::vector<int>& s = structure[k];
    mark[k] = k;
    const int j = perm[k];
    for (int p = g.ptr[j]; p < g.ptr[j + 1]; ++p) {
      const int i = pinv[g.adj[p]];
      if (i > k && mark[i] != k) {
        mark[i] = k;
        s.push_back(i);
      }
    }
    for (int c = childHead[k]; c != -1; c = nextChild[c]) {
      for (int i : structure[c])
        if (mark[i] != k) {
          mark[i] = k;
          s.push_back(i);
        }
      std::vector<int>().swap(structure[c]);  // no longer needed
    }
    count[k] = static_cast<int>(s.size());
    if (!s.empty()) {
      parent[k] = *std::min_element(s.begin(), s.end());
      nextChild[k] = childHead[parent[k]];
      childHead[parent[k]] = k;
    }
  }
}

// Multiply-adds of a column-by-column block factorisation with these counts (each block column:
// 3 scalar columns with 3c+2, 3c+1, 3c entries below the diagonal); used to compare orderings.
double orderingCost(const std::vector<int>& count) {
  double cost = 0;
  for (int c : count)
    for (int d = 0; d < 3; ++d) {
      const double r = 3.0 * c + d;
      cost += r * r;
    }
  return cost;
}

// Postorder of a forest given by parent pointers (children visited in increasing order).
std::vector<int> postorder(const std::vector<int>& parent) {
  const int n = static_cast<int>(parent.size());
  std::vector<int> head(n, -1), next(n, -1), order, stack;
  order.reserve(n);
  for (int j = n - 1; j >= 0; --j)
    if (parent[j] != -1) {
      next[j] = head[parent[j]];
      head[parent[j]] = j;
    }
  for (int root = 0; root < n; ++root) {
    if (parent[root] != -1) continue;
    stack.push_back(root);
    while (!stack.empty()) {
      const int j = stack.back();
      if (head[j] != -1) {
        const int c = head[j];
        head[j] = next[c];
        stack.push_back(c);
      } else {
        stack.pop_back();
        order.push_back(j);
      }
    }
  }
  return order;
}

// --- The steps of the symbolic analysis, in order (BlockCholesky.cpp does steps 7-9: the
// factor's storage and its index maps).

// Step 1's result: an elimination order with its elimination tree and column counts.
struct OrderedTree {
  BlockCholesky::Ordering used = BlockCholesky::Ordering::Natural;
  std::vector<int> perm;          // perm[k] = block column eliminated k-th
  std::vector<int> parent, count;  // per permuted column: tree parent (-1: root), off-diagonal blocks
};

// 1. Fill-reducing ordering of the particle graph (3x fewer nodes, 9x fewer edges than the
// scalar graph); keep the cheaper of AMD and METIS when asked to choose.
OrderedTree chooseOrdering(const Graph& g, BlockCholesky::Ordering requested) {
  using Ordering = BlockCholesky::Ordering;
  OrderedTree t;
  t.used = requested;
  if (requested == Ordering::Natural) {
    t.perm.resize(g.n);
    std::iota(t.perm.begin(), t.perm.end(), 0);
    blockColumnCounts(g, t.perm, t.parent, t.count);
  } else if (requested == Ordering::Amd) {
    t.perm = amdOrdering(g);
    blockColumnCounts(g, t.perm, t.parent, t.count);
  } else if (requested == Ordering::Metis || requested == Ordering::NestedDissection) {
    t.perm = metisOrdering(g, requested == Ordering::NestedDissection);
    blockColumnCounts(g, t.perm, t.parent, t.count);
  } else {
    // Orderings are cheap next to what a poor one costs in every factorisation: try AMD, METIS
    // and CHOLMOD's nested dissection and keep the one with the fewest operations.
    double best = std::numeric_limits<double>::infinity();
    for (Ordering candidate : {Ordering::Amd, Ordering::Metis, Ordering::NestedDissection}) {
      std::vector<int> p;
      try {
        p = candidate == Ordering::Amd ? amdOrdering(g) : metisOrdering(g, candidate == Ordering::NestedDissection);
      } catch (const std::runtime_error&) {
        if (candidate == Ordering::Amd) throw;
        continue;  // a CHOLMOD built without METIS: AMD alone then
      }
      std::vector<int> par, cnt;
      blockColumnCounts(g, p, par, cnt);
      const double cost = orderingCost(cnt);
      if (cost < best) {
        best = cost;
        t.perm.swap(p);
        t.parent.swap(par);
        t.count.swap(cnt);
        t.used = candidate;
      }
    }
  }
  return t;
}

// Step 2's result: the elimination tree renumbered in postorder.
struct PostorderedTree {
  std::vector<int> post;           // post[k] = permuted column placed k-th
  std::vector<int> parent, count;  // in postordered numbering
};

// 2. Postorder the elimination tree, so that chains of columns with nested structures are
// consecutive.
PostorderedTree postorderTree(const OrderedTree& t) {
  const int n = static_cast<int>(t.parent.size());
  PostorderedTree p;
  p.post = postorder(t.parent);
  std::vector<int> postInv(n);
  for (int k = 0; k < n; ++k) postInv[p.post[k]] = k;
  p.parent.resize(n);
  p.count.resize(n);
  for (int k = 0; k < n; ++k) {
    const int j = p.post[k];
    p.parent[k] = t.parent[j] == -1 ? -1 : postInv[t.parent[j]];
    p.count[k] = t.count[j];
  }
  return p;
}

// Step 3's result.
struct FundamentalSupernodes {
  int count = 0;
  std::vector<int> first;     // first column of each, then the column count (count + 1 entries)
  std::vector<int> ofColumn;  // the fundamental supernode of each postordered column
};

// 3. Fundamental supernodes: k joins k-1's supernode when k is k-1's parent and struct(k-1) =
// {k} + struct(k) (then column k-1 and k share their rows below k).
FundamentalSupernodes fundamentalSupernodes(const PostorderedTree& t) {
  const int n = static_cast<int>(t.parent.size());
  FundamentalSupernodes f;
  f.ofColumn.resize(n);
  for (int k = 0; k < n; ++k) {
    if (k == 0 || !(t.parent[k - 1] == k && t.count[k - 1] == t.count[k] + 1)) f.first.push_back(k);
    f.ofColumn[k] = static_cast<int>(f.first.size()) - 1;
  }
  f.count = static_cast<int>(f.first.size());
  f.first.push_back(n);
  return f;
}

// Step 4's result, per fundamental supernode.
struct Amalgamation {
  std::vector<int> parent;          // in the tree of fundamental supernodes (-1: root)
  std::vector<int> representative;  // the fundamental supernode it was merged into (itself if none)
};

// 4. Relaxed amalgamation (Ashcraft & Grimes, "The influence of relaxed supernode partitions on
// the multifrontal method", ACM TOMS 15 (1989)): merge a child supernode into its parent when the
// explicit zeros this adds stay small; fewer, wider supernodes mean bigger dense kernels and
// fewer scatters. Sizes here are in blocks. A child's rows beyond the parent's columns are a
// subset of the parent's rows, so the merged supernode has the parent's rows.
Amalgamation amalgamate(const PostorderedTree& t, const FundamentalSupernodes& f,
                        const BlockCholesky::Options& options) {
  const int nf = f.count;
  Amalgamation a;
  a.parent.assign(nf, -1);
  a.representative.resize(nf);
  std::vector<int> cols(nf), offRows(nf);
  std::vector<double> nonzeros(nf);
  for (int s = 0; s < nf; ++s) {
    const int last = f.first[s + 1] - 1;
    cols[s] = f.first[s + 1] - f.first[s];
    offRows[s] = t.count[last];
    a.parent[s] = t.parent[last] == -1 ? -1 : f.ofColumn[t.parent[last]];
    nonzeros[s] = 0.5 * cols[s] * (cols[s] + 1.0) + double(cols[s]) * offRows[s];
    a.representative[s] = s;
  }
  std::vector<int> head(nf, -1), next(nf, -1);
  for (int s = nf - 1; s >= 0; --s)
    if (a.parent[s] != -1) {
      next[s] = head[a.parent[s]];
      head[a.parent[s]] = s;
    }
  // Postorder: all children of p are final (merged or not) before p is looked at.
  for (int p = 0; p < nf; ++p)
    for (int c = head[p]; c != -1; c = next[c]) {
      const double width = cols[p] + cols[c];
      const double dense = 0.5 * width * (width + 1) + width * offRows[p];
      const double zeros = (dense - nonzeros[p] - nonzeros[c]) / dense;
      const bool merge = width <= options.relaxAlways || (width <= options.relaxSmall && zeros < 0.8) ||
                         (width <= options.relaxMedium && zeros < 0.1) || zeros < 0.05;
      if (!merge) continue;
      a.representative[c] = p;
      cols[p] += cols[c];
      nonzeros[p] += nonzeros[c];
    }
  // Representatives: follow merges upward (a child merged into a parent that itself was merged).
  for (int s = nf - 1; s >= 0; --s)
    if (a.representative[s] != s) a.representative[s] = a.representative[a.representative[s]];
  return a;
}

// Step 5's result: the final supernodes and the column order they give.
struct SupernodePartition {
  std::vector<int> perm;      // perm[k] = original block column eliminated k-th
  std::vector<int> first;     // first column of each supernode, then the column count
  std::vector<int> pinv;      // inverse of perm
  std::vector<int> ofColumn;  // the supernode of each permuted column
};

// 5. New supernodes (one per representative), their tree, a postorder of it, and the final
// column order: supernode by supernode, each supernode's columns in postordered order (which
// is topological, so valid within a dense supernode).
SupernodePartition partitionSupernodes(const OrderedTree& ordered, const PostorderedTree& tree,
                                       const FundamentalSupernodes& f, const Amalgamation& a) {
  const int n = static_cast<int>(ordered.perm.size()), nf = f.count;
  std::vector<int> superOf(nf, -1), superRep;
  for (int s = 0; s < nf; ++s)
    if (a.representative[s] == s) {
      superOf[s] = static_cast<int>(superRep.size());
      superRep.push_back(s);
    }
  const int ns = static_cast<int>(superRep.size());
  std::vector<int> superParent(ns, -1);
  for (int s = 0; s < ns; ++s) {
    const int fp = a.parent[superRep[s]];
    superParent[s] = fp == -1 ? -1 : superOf[a.representative[fp]];
  }
  const std::vector<int> superPost = postorder(superParent);
  std::vector<std::vector<int>> members(ns);
  for (int s = 0; s < nf; ++s) members[superOf[a.representative[s]]].push_back(s);
  SupernodePartition p;
  p.perm.reserve(n);
  p.first.assign(1, 0);
  for (int s : superPost) {
    for (int m : members[s])  // increasing m = increasing postordered column
      for (int k = f.first[m]; k < f.first[m + 1]; ++k) p.perm.push_back(ordered.perm[tree.post[k]]);
    p.first.push_back(static_cast<int>(p.perm.size()));
  }
  p.pinv.resize(n);
  p.ofColumn.resize(n);
  for (int k = 0; k < n; ++k) p.pinv[p.perm[k]] = k;
  for (int s = 0; s < ns; ++s)
    for (int k = p.first[s]; k < p.first[s + 1]; ++k) p.ofColumn[k] = s;
  return p;
}

// 6. Supernodal symbolic factorisation on the final partition: rows(s) = (A's rows of s's
// columns united with the children's rows) beyond s's last column. Fills rowPtr and rows.
void supernodalRows(const Graph& g, const SupernodePartition& p, std::vector<Index>& rowPtr,
                    std::vector<int>& rows) {
  const int n = g.n, ns = static_cast<int>(p.first.size()) - 1;
  rowPtr.assign(1, 0);
  rows.clear();
  std::vector<int> mark(n, -1), head(ns, -1), next(ns, -1), buffer;
  for (int s = 0; s < ns; ++s) {
    const int last = p.first[s + 1] - 1;
    buffer.clear();
    for (int k = p.first[s]; k <= last; ++k)
      for (int q = g.ptr[p.perm[k]]; q < g.ptr[p.perm[k] + 1]; ++q) {
        const int i = p.pinv[g.adj[q]];
        if (i > last && mark[i] != s) {
          mark[i] = s;
          buffer.push_back(i);
        }
      }
    for (int c = head[s]; c != -1; c = next[c])
      for (Index q = rowPtr[c]; q < rowPtr[c + 1]; ++q) {
        const int i = rows[q];
        if (i > last && mark[i] != s) {
          mark[i] = s;
          buffer.push_back(i);
        }
      }
    std::sort(buffer.begin(), buffer.end());
    rows.insert(rows.end(), buffer.begin(), buffer.end());
    rowPtr.push_back(static_cast<Index>(rows.size()));
    if (!buffer.empty()) {
      const int parent = p.ofColumn[buffer.front()];
      next[s] = head[parent];
      head[parent] = s;
    }
  }
}

}  // namespace

SymbolicFactor analyseSymbolic(const Graph& g, const BlockCholesky::Options& options) {
  const OrderedTree ordered = chooseOrdering(g, options.ordering);
  const PostorderedTree tree = postorderTree(ordered);
  const FundamentalSupernodes fundamental = fundamentalSupernodes(tree);
  SupernodePartition partition =
      partitionSupernodes(ordered, tree, fundamental, amalgamate(tree, fundamental, options));
  SymbolicFactor f;
  supernodalRows(g, partition, f.rowPtr, f.rows);
  f.used = ordered.used;
  f.perm = std::move(partition.perm);
  f.first = std::move(partition.first);
  f.pinv = std::move(partition.pinv);
  f.ofColumn = std::move(partition.ofColumn);
  return f;
}

}  // namespace shearjam::linalg::detail
