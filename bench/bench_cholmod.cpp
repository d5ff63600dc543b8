// BlockCholesky against CHOLMOD's own supernodal Cholesky on the same R (the random packing of
// bench_cholesky.cpp, phi = 0.8, seed 7) in the same elimination order: the block order that
// BlockCholesky chose, expanded to the 3 scalar rows of each disc (CHOLMOD_GIVEN; CHOLMOD may
// postorder it, which keeps the fill). Each timed as one numeric factorisation plus two solves.
// CHOLMOD's dense supernode kernels come from the system BLAS: install OpenBLAS (Debian
// libopenblas-dev) for a fair comparison, and run with one thread, since OpenBLAS' threads make it
// slower on a shared machine:
//   OPENBLAS_NUM_THREADS=1 OMP_THREAD_LIMIT=1 build/shearjam_bench --benchmark_filter='BM_(BlockCholesky/[0-9]+/0|CholmodSupernodal)/'
#include <benchmark/benchmark.h>
#include <cholmod.h>

#include <map>
#include <stdexcept>
#include <vector>

#include "../tests/TestScenes.hpp"
#include "shearjam/linalg/BlockCholesky.hpp"

namespace shearjam {
namespace {

using Sparse = Eigen::SparseMatrix<double>;

// R's lower triangle as CHOLMOD's 64-bit-index sparse matrix (the arrays are owned here).
struct CholmodMatrix {
  std::vector<SuiteSparse_long> p, i;
  std::vector<double> x;
  cholmod_sparse view{};

  explicit CholmodMatrix(const Sparse& full) {
    Sparse lower = full.triangularView<Eigen::Lower>();
    lower.makeCompressed();
    p.assign(lower.outerIndexPtr(), lower.outerIndexPtr() + lower.cols() + 1);
    i.assign(lower.innerIndexPtr(), lower.innerIndexPtr() + lower.nonZeros());
    x.assign(lower.valuePtr(), lower.valuePtr() + lower.nonZeros());
    view.nrow = view.ncol = static_cast<std::size_t>(lower.rows());
    view.nzmax = x.size();
    view.p = p.data();
    view.i = i.data();
    view.x = x.data();
    view.stype = -1;  // symmetric, lower triangle stored
    view.itype = CHOLMOD_LONG;
    view.xtype = CHOLMOD_REAL;
    view.dtype = CHOLMOD_DOUBLE;
    view.sorted = 1;
    view.packed = 1;
  }
};

const Sparse& resistance(int n) {
  static std::map<int, Sparse> cache;
  auto it = cache.find(n);
  if (it != cache.end()) return it->second;
  const testing::PackedModel m = testing::packedModel(n, 0.8, 7);
  return cache.emplace(n, m.model->resistance().matrix()).first->second;
}

void BM_CholmodSupernodal(benchmark::State& state) {
  const Sparse& R = resistance(static_cast<int>(state.range(0)));
  linalg::BlockCholesky block;  // only for its ordering (the one the code uses)
  block.analyzePattern(R);
  std::vector<SuiteSparse_long> perm(static_cast<std::size_t>(R.rows()));
  const std::vector<int>& order = block.ordering();
  for (std::size_t k = 0; k < order.size(); ++k)
    for (int d = 0; d < 3; ++d) perm[3 * k + d] = 3 * static_cast<SuiteSparse_long>(order[k]) + d;

  CholmodMatrix A(R);
  cholmod_common c;
  cholmod_l_start(&c);
  c.nmethods = 1;
  c.method[0].ordering = CHOLMOD_GIVEN;
  c.supernodal = CHOLMOD_SUPERNODAL;
  cholmod_factor* L = cholmod_l_analyze_p(&A.view, perm.data(), nullptr, 0, &c);
  cholmod_dense* b1 = cholmod_l_ones(A.view.nrow, 1, CHOLMOD_REAL, &c);
  cholmod_dense* b2 = cholmod_l_ones(A.view.nrow, 1, CHOLMOD_REAL, &c);
  for (std::size_t r = 0; r < A.view.nrow; ++r) static_cast<double*>(b1->x)[r] = -1.0 + 2.0 * r / (A.view.nrow - 1);
  if (!L) throw std::runtime_error("cholmod_l_analyze_p failed");
  for (auto _ : state) {
    cholmod_l_factorize(&A.view, L, &c);
    cholmod_dense* x1 = cholmod_l_solve(CHOLMOD_A, L, b1, &c);
    cholmod_dense* x2 = cholmod_l_solve(CHOLMOD_A, L, b2, &c);
    benchmark::DoNotOptimize(static_cast<double*>(x1->x)[0] + static_cast<double*>(x2->x)[0]);
    cholmod_l_free_dense(&x1, &c);
    cholmod_l_free_dense(&x2, &c);
  }
  if (c.status != CHOLMOD_OK) state.SkipWithError("CHOLMOD reported a failure");
  state.counters["supernodal"] = L->is_super;
  state.counters["L_Mentries"] = static_cast<double>(c.lnz) * 1e-6;
  state.counters["Mflop"] = c.fl * 1e-6;
  cholmod_l_free_dense(&b1, &c);
  cholmod_l_free_dense(&b2, &c);
  cholmod_l_free_factor(&L, &c);
  cholmod_l_finish(&c);
  state.SetComplexityN(state.range(0));
}

BENCHMARK(BM_CholmodSupernodal)->Arg(250)->Arg(1000)->Arg(4000)->Arg(16000)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace shearjam
