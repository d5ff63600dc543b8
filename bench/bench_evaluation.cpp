// Micro-benchmarks of one model evaluation and its parts at phi = 0.8 (lubrication, contacts and
// mu = infinity springs): pair-list rebuild, the full evaluation (forces, R assembly, Cholesky,
// both solves, shear rate, rates), the stress breakdown, and one Newton setup (linearisation,
// bordered matrix, KLU factorisation). Run: build/shearjam_bench (see docs/performance.md).
#include <benchmark/benchmark.h>

#include <map>
#include <memory>
#include <optional>
#include <utility>

#include "shearjam/dynamics/StressBreakdown.hpp"
#include "../tests/TestScenes.hpp"

namespace shearjam {
namespace {

using Fixture = testing::PackedModel;

// The packing of n discs, with the pair-list skin in hundredths of a (0: the user's default).
Fixture& fixture(int n, int skinHundredths = 0) {
  static std::map<std::pair<int, int>, Fixture> cache;
  auto it = cache.find({n, skinHundredths});
  if (it != cache.end()) return it->second;
  const std::optional<Real> skin = skinHundredths > 0 ? std::optional<Real>(0.01 * skinHundredths) : std::nullopt;
  return cache.emplace(std::pair{n, skinHundredths}, testing::packedModel(n, 0.8, 7, skin)).first->second;
}

// The pair list's size, which the skin sets: listed pairs (and so spring slots) per disc.
void countPairs(benchmark::State& state, const Fixture& f) {
  state.counters["pairs_per_disc"] =
      static_cast<double>(f.model->pairList().pairs().size()) / static_cast<double>(f.positions.size());
}

void BM_Evaluation(benchmark::State& state) {
  Fixture& f = fixture(static_cast<int>(state.range(0)), state.range(1));
  countPairs(state, f);
  std::vector<Real> ydot(f.y.size());
  Real bump = 0;
  for (auto _ : state) {
    f.y[0] += (bump = -bump + 1e-12);  // a new state every time: defeats the evaluation cache
    f.model->rhs(0, f.y.data(), ydot.data());
    benchmark::DoNotOptimize(ydot.data());
  }
  state.SetComplexityN(state.range(0));
}

void BM_PairListRebuild(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  Fixture& f = fixture(n);
  NeighbourList list(f.model->box(), f.model->scene().radius, 0.5, 0.5);
  for (auto _ : state) {
    list.build(f.positions, 0);
    benchmark::DoNotOptimize(list.pairs().data());
  }
  state.SetComplexityN(n);
}

void BM_StressBreakdown(benchmark::State& state) {
  Fixture& f = fixture(static_cast<int>(state.range(0)));
  const Evaluation& e = f.model->evaluate(f.y.data());
  for (auto _ : state) benchmark::DoNotOptimize(computeStress(*f.model, e).total.xy);
  state.SetComplexityN(state.range(0));
}

void BM_NewtonSetup(benchmark::State& state) {
  Fixture& f = fixture(static_cast<int>(state.range(0)), state.range(1));
  countPairs(state, f);
  for (auto _ : state) benchmark::DoNotOptimize(f.model->newtonSetup(0, f.y.data(), 0.01, false));
  state.SetComplexityN(state.range(0));
}

BENCHMARK(BM_PairListRebuild)->Arg(250)->Arg(1000)->Arg(4000)->Arg(16000)->Unit(benchmark::kMillisecond)->Complexity();
// Second argument: the skin in hundredths of a, 0 for the default (BM_Evaluation/N/0 is the table's).
BENCHMARK(BM_Evaluation)
    ->ArgsProduct({{250, 1000, 4000, 16000}, {0}})
    ->ArgsProduct({{1000, 4000}, {10, 20, 30}})
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_StressBreakdown)->Arg(250)->Arg(1000)->Arg(4000)->Arg(16000)->Unit(benchmark::kMillisecond)->Complexity();
BENCHMARK(BM_NewtonSetup)
    ->ArgsProduct({{250, 1000, 4000, 16000}, {0}})
    ->ArgsProduct({{1000, 4000}, {10, 20, 30}})
    ->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace shearjam

BENCHMARK_MAIN();
