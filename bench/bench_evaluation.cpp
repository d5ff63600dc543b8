// Micro-benchmarks of one model evaluation and its parts at phi = 0.8 (lubrication, contacts and
// mu = infinity springs): pair-list rebuild, the full evaluation (forces, R assembly, Cholesky,
// both solves, shear rate, rates), the stress breakdown, and one Newton setup (linearisation,
// bordered matrix, KLU factorisation) whole and in its two parts. Run: build/shearjam_bench (see
// docs/performance.md).
#include <benchmark/benchmark.h>

#include <map>
#include <memory>
#include <optional>
#include <utility>

#include "shearjam/dynamics/NewtonSystem.hpp"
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

// One evaluation of the located contact events' excursion (StressControlledModel::modeExcursion)
// at a state not evaluated before: a geometry pass over the pair list, no factorisation (at a
// step's end it reads the gaps of the roots' evaluation instead). A located event calls it once per
// accepted step and ~10-20 times while it bisects; compare with BM_Evaluation at the same N.
void BM_ModeExcursion(benchmark::State& state) {
  Fixture& f = fixture(static_cast<int>(state.range(0)));
  f.model->lockModes(true);
  Real bump = 0;
  for (auto _ : state) {
    f.y[0] += (bump = -bump + 1e-12);  // a state the model has not evaluated: the search's case
    benchmark::DoNotOptimize(f.model->modeExcursion(f.y.data(), 1e-4));
  }
  f.model->lockModes(false);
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
  for (auto _ : state) benchmark::DoNotOptimize(computeStress(f.model->view(), e).total.xy);
  state.SetComplexityN(state.range(0));
}

void BM_NewtonSetup(benchmark::State& state) {
  Fixture& f = fixture(static_cast<int>(state.range(0)), state.range(1));
  countPairs(state, f);
  for (auto _ : state) benchmark::DoNotOptimize(f.model->newtonSetup(0, f.y.data(), 0.01, false));
  state.SetComplexityN(state.range(0));
}

// The Newton setup's two parts on their own: the linearisation (Jacobian data), and the assembly
// and KLU refactorisation for a new gamma (what a setup that reuses the Jacobian data costs). The
// counters say how big the LU is, to set against BlockCholesky's work on R (bench_cholesky.cpp).
// A Newton system linearised and factorised once at the fixture's state: the pattern, KLU's
// ordering and its first, pivoting factorisation (once per pair-list rebuild in a run) stay
// outside the timings, as in a run between rebuilds.
NewtonSystem preparedNewton(Fixture& f) {
  NewtonSystem newton;
  newton.linearise(f.model->view(), f.model->evaluate(f.y.data()), 0);
  newton.factorize(0.01);
  return newton;
}

void BM_NewtonLinearise(benchmark::State& state) {
  Fixture& f = fixture(static_cast<int>(state.range(0)));
  NewtonSystem newton = preparedNewton(f);
  const Evaluation& e = f.model->evaluate(f.y.data());
  for (auto _ : state) newton.linearise(f.model->view(), e, 0);
}

void BM_NewtonFactorize(benchmark::State& state) {
  Fixture& f = fixture(static_cast<int>(state.range(0)));
  NewtonSystem newton = preparedNewton(f);
  for (auto _ : state) newton.factorize(0.01);
  const linalg::KluSolver& klu = newton.solver();
  state.counters["unknowns"] = static_cast<double>(newton.matrix().cols);
  state.counters["matrix_Mentries"] = static_cast<double>(newton.matrix().nonZeros()) * 1e-6;
  state.counters["LU_Mentries"] = static_cast<double>(klu.factorNonZeros()) * 1e-6;
  state.counters["Mflop"] = klu.factorFlops() * 1e-6;
}

BENCHMARK(BM_PairListRebuild)->Arg(250)->Arg(1000)->Arg(4000)->Arg(16000)->Unit(benchmark::kMillisecond)->Complexity();
BENCHMARK(BM_ModeExcursion)->Arg(250)->Arg(1000)->Arg(4000)->Unit(benchmark::kMillisecond);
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
BENCHMARK(BM_NewtonLinearise)->Arg(250)->Arg(1000)->Arg(4000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_NewtonFactorize)->Arg(250)->Arg(1000)->Arg(4000)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace shearjam

BENCHMARK_MAIN();
