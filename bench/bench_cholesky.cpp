// Factorisation of the resistance matrix R of a random packing at phi = 0.8 (lubrication on):
// BlockCholesky against Eigen's SimplicialLDLT (what ResistanceMatrix uses), each timed as one
// numeric factorisation plus two solves, on the same matrix in the same run. The symbolic analyses
// (once per pattern) are timed separately. Second argument of the BlockCholesky benchmarks: the
// ordering (0 automatic, 1 AMD, 2 METIS, 4 CHOLMOD nested dissection). Run:
//   build/shearjam_bench --benchmark_filter='Cholesky|LDLT'
// Instruction counts of exactly one factorisation + two solves (divide by the calls callgrind
// reports for the function):
//   valgrind --tool=callgrind --toggle-collect='*blockFactorAndSolve*'
//     --toggle-collect='*eigenFactorAndSolve*' build/shearjam_bench
//     --benchmark_filter='(LDLT|BlockCholesky)/1000(/0)?$' --benchmark_min_time=0.01
#include <benchmark/benchmark.h>

#include <Eigen/SparseCholesky>
#include <limits>
#include <map>

#include "../tests/TestScenes.hpp"
#include "shearjam/linalg/BlockCholesky.hpp"

namespace shearjam {
namespace {

using Sparse = Eigen::SparseMatrix<double>;
using linalg::BlockCholesky;

struct System {
  Sparse R;
  Eigen::VectorXd b1, b2;
};

// R after one evaluation of the model used by bench_evaluation.cpp (same scene, same seed).
const System& resistanceSystem(int n) {
  static std::map<int, System> cache;
  auto it = cache.find(n);
  if (it != cache.end()) return it->second;
  const testing::PackedModel m = testing::packedModel(n, 0.8, 7);
  System s;
  s.R = m.model->resistance().matrix();
  s.b1 = Eigen::VectorXd::LinSpaced(s.R.rows(), -1.0, 1.0);
  s.b2 = Eigen::VectorXd::Ones(s.R.rows());
  return cache.emplace(n, std::move(s)).first->second;
}

// Out of line so that callgrind can count exactly these (--toggle-collect=*FactorAndSolve*).
[[gnu::noinline]] double eigenFactorAndSolve(Eigen::SimplicialLDLT<Sparse, Eigen::Lower>& ldlt,
                                             const System& s, Eigen::VectorXd& x1,
                                             Eigen::VectorXd& x2) {
  ldlt.factorize(s.R);
  x1 = ldlt.solve(s.b1);
  x2 = ldlt.solve(s.b2);
  return x1[0] + x2[0];
}

[[gnu::noinline]] double blockFactorAndSolve(BlockCholesky& chol, const System& s, Eigen::VectorXd& x1,
                                             Eigen::VectorXd& x2) {
  if (!chol.factorize(s.R)) return 0;
  x1 = s.b1;
  x2 = s.b2;
  chol.solveInPlace(x1);
  chol.solveInPlace(x2);
  return x1[0] + x2[0];
}

void BM_EigenLDLT(benchmark::State& state) {
  const System& s = resistanceSystem(static_cast<int>(state.range(0)));
  Eigen::SimplicialLDLT<Sparse, Eigen::Lower> ldlt;
  ldlt.analyzePattern(s.R);
  Eigen::VectorXd x1, x2;
  for (auto _ : state) benchmark::DoNotOptimize(eigenFactorAndSolve(ldlt, s, x1, x2));
  state.SetComplexityN(state.range(0));
}

void BM_BlockCholesky(benchmark::State& state) {
  const System& s = resistanceSystem(static_cast<int>(state.range(0)));
  BlockCholesky chol(static_cast<BlockCholesky::Ordering>(state.range(1)));
  chol.analyzePattern(s.R);
  Eigen::VectorXd x1, x2;
  for (auto _ : state) benchmark::DoNotOptimize(blockFactorAndSolve(chol, s, x1, x2));
  const auto& st = chol.statistics();
  state.counters["supernodes"] = double(st.supernodes);
  state.counters["L_Mentries"] = double(st.factorEntries) * 1e-6;
  state.counters["Mflop"] = st.flops * 1e-6;
  state.counters["ordering"] = static_cast<double>(st.ordering);  // 1 AMD, 2 METIS, 4 CHOLMOD ND
  state.SetComplexityN(state.range(0));
}

void BM_EigenLDLTAnalyze(benchmark::State& state) {
  const System& s = resistanceSystem(static_cast<int>(state.range(0)));
  Eigen::SimplicialLDLT<Sparse, Eigen::Lower> ldlt;  // reused, as in ResistanceMatrix
  for (auto _ : state) {
    ldlt.analyzePattern(s.R);
    benchmark::DoNotOptimize(ldlt.info());
  }
}

void BM_BlockCholeskyAnalyze(benchmark::State& state) {
  const System& s = resistanceSystem(static_cast<int>(state.range(0)));
  BlockCholesky chol(static_cast<BlockCholesky::Ordering>(state.range(1)));  // reused
  for (auto _ : state) {
    chol.analyzePattern(s.R);
    benchmark::DoNotOptimize(chol.statistics().flops);
  }
}

constexpr int kAuto = static_cast<int>(BlockCholesky::Ordering::Automatic);
constexpr int kAmd = static_cast<int>(BlockCholesky::Ordering::Amd);
constexpr int kMetis = static_cast<int>(BlockCholesky::Ordering::Metis);
constexpr int kNd = static_cast<int>(BlockCholesky::Ordering::NestedDissection);

void sizes(benchmark::internal::Benchmark* b) {
  for (int n : {250, 1000, 4000, 16000}) b->Args({n});
}
void sizesAndOrderings(benchmark::internal::Benchmark* b) {
  for (int n : {250, 1000, 4000, 16000})
    for (int o : {kAuto, kAmd, kMetis, kNd}) b->Args({n, o});
}

BENCHMARK(BM_EigenLDLT)->Apply(sizes)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_BlockCholesky)->Apply(sizesAndOrderings)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_EigenLDLTAnalyze)->Apply(sizes)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_BlockCholeskyAnalyze)->Apply(sizesAndOrderings)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace shearjam
