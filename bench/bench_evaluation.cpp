// Micro-benchmarks of one model evaluation and its parts at phi = 0.8 (lubrication, contacts and
// mu = infinity springs): pair-list rebuild, the full evaluation (forces, R assembly, Cholesky,
// both solves, shear rate, rates), an evaluation next to a factorised state (CG on R), the stress breakdown, and one Newton setup (linearisation,
// bordered matrix, KLU factorisation). Run: build/shearjam_bench (see docs/performance.md).
#include <benchmark/benchmark.h>

#include <map>
#include <memory>

#include "shearjam/dynamics/StressBreakdown.hpp"
#include "shearjam/dynamics/StressControlledModel.hpp"
#include "shearjam/geometry/RandomPacking.hpp"

namespace shearjam {
namespace {

struct Fixture {
  std::unique_ptr<StressControlledModel> model;
  std::vector<Real> y;
  std::vector<Vec2> positions;
};

// lagging = false: R is factorised at every evaluation (the full cost of one evaluation).
Fixture& fixture(int n, bool lagging = false) {
  static std::map<std::pair<int, bool>, Fixture> cache;
  auto it = cache.find({n, lagging});
  if (it != cache.end()) return it->second;
  PackingSettings ps;
  ps.particles = n;
  ps.areaFraction = 0.8;
  ps.seed = 7;
  const Packing p = makeRandomPacking(ps);
  Scene scene;
  scene.lx = p.lx;
  scene.ly = p.ly;
  scene.radius = p.radius;
  scene.lubrication = LubricationParameters{};
  scene.contact = NormalContactParameters{2000};
  scene.friction = TangentialSpringParameters{1000, std::numeric_limits<Real>::infinity(), 1e-3, 2e-4};
  Fixture f;
  linalg::LaggedCholesky::Settings solver;
  solver.lagging = lagging;
  f.model = std::make_unique<StressControlledModel>(scene, solver);
  f.positions = p.position;
  f.y = f.model->makeState(p.position, std::vector<Real>(n, 0.0), 0.0);
  f.model->setImposedStress(1);
  return cache.emplace(std::make_pair(n, lagging), std::move(f)).first->second;
}

void BM_Evaluation(benchmark::State& state) {
  Fixture& f = fixture(static_cast<int>(state.range(0)));
  std::vector<Real> ydot(f.y.size());
  Real bump = 0;
  for (auto _ : state) {
    f.y[0] += (bump = -bump + 1e-12);  // a new state every time: defeats the evaluation cache
    f.model->rhs(0, f.y.data(), ydot.data());
    benchmark::DoNotOptimize(ydot.data());
  }
  state.SetComplexityN(state.range(0));
}

// An evaluation at a state next to the one whose R was factorised (every position moved by 1e-6 a,
// the size of a Newton correction): R is solved by CG preconditioned with the held factorisation.
void BM_EvaluationNearbyState(benchmark::State& state) {
  Fixture& f = fixture(static_cast<int>(state.range(0)), true);
  std::vector<Real> ydot(f.y.size());
  const StateLayout& layout = f.model->layout();
  f.model->rhs(0, f.y.data(), ydot.data());  // factorises R at the reference state
  Real sign = 1;
  const long sweepsBefore = f.model->resistance().solver().iterations();
  for (auto _ : state) {
    for (Index i = 0; i < layout.particles; ++i) f.y[layout.x(i)] += sign * 1e-6 * ((i % 3) - 1.0);
    sign = -sign;
    f.model->rhs(0, f.y.data(), ydot.data());
    benchmark::DoNotOptimize(ydot.data());
  }
  state.counters["cg_sweeps"] = benchmark::Counter(
      static_cast<double>(f.model->resistance().solver().iterations() - sweepsBefore), benchmark::Counter::kAvgIterations);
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
  Fixture& f = fixture(static_cast<int>(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(f.model->newtonSetup(0, f.y.data(), 0.01, false));
  state.SetComplexityN(state.range(0));
}

BENCHMARK(BM_PairListRebuild)->Arg(250)->Arg(1000)->Arg(4000)->Arg(16000)->Unit(benchmark::kMillisecond)->Complexity();
BENCHMARK(BM_Evaluation)->Arg(250)->Arg(1000)->Arg(4000)->Arg(16000)->Unit(benchmark::kMillisecond)->Complexity();
BENCHMARK(BM_EvaluationNearbyState)->Arg(250)->Arg(1000)->Arg(4000)->Arg(16000)->Unit(benchmark::kMillisecond)->Complexity();
BENCHMARK(BM_StressBreakdown)->Arg(250)->Arg(1000)->Arg(4000)->Arg(16000)->Unit(benchmark::kMillisecond)->Complexity();
BENCHMARK(BM_NewtonSetup)->Arg(250)->Arg(1000)->Arg(4000)->Arg(16000)->Unit(benchmark::kMillisecond)->Complexity();

}  // namespace
}  // namespace shearjam

BENCHMARK_MAIN();
