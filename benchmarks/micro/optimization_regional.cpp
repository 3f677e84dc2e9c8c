// One regional optimizer call on forest edges (scene "forest", seed 1), harvested the way the
// eval study does (tests/optimization/edge_harvest.h: colliding, worthOptimizing).
//   BM_RegionalOptimize/i     : the i-th edge the RO repairs (a "typical" successful call)
//   BM_RegionalOptimizeRepairable : cycles through all repairable edges (mean over them)
//   BM_RegionalOptimizeAny    : cycles through all harvested edges, failures included
//
//   bench_optimization_regional --benchmark_repetitions=5 --benchmark_report_aggregates_only=true

#include <benchmark/benchmark.h>

#include <random>

#include "../../tests/optimization/edge_harvest.h"
#include "ompl_kino_ro/optimization/regional_optimizer.h"
#include "ompl_kino_ro/scenes/scene_generators.h"

namespace {

using namespace ompl_kino_ro;

struct Fixture {
  std::shared_ptr<const collision::World> world;
  std::vector<okr_test::HarvestedEdge> all, repairable;
  std::unique_ptr<optimization::RegionalOptimizer> ro;
  Fixture() {
    world = scenes::buildWorld(scenes::makeScene("forest", 1));
    std::mt19937_64 rng(7919u + 13u);
    all = okr_test::harvestEdges(world, rng, 200);
    ro = std::make_unique<optimization::RegionalOptimizer>(world, dynamics::DynamicLimits{}, 50.0);
    for (const auto& e : all)
      if (ro->optimize(e.edge, e.collisions).success) repairable.push_back(e);
  }
};

const Fixture& fixture() {
  static const Fixture f;
  return f;
}

void BM_RegionalOptimize(benchmark::State& state) {
  const Fixture& f = fixture();
  const auto& e = f.repairable.at(static_cast<std::size_t>(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(f.ro->optimize(e.edge, e.collisions));
  state.counters["iterations"] = f.ro->optimize(e.edge, e.collisions).iterations;
}

void cycle(benchmark::State& state, const std::vector<okr_test::HarvestedEdge>& edges) {
  const Fixture& f = fixture();
  std::size_t i = 0;
  for (auto _ : state) {
    const auto& e = edges[i++ % edges.size()];
    benchmark::DoNotOptimize(f.ro->optimize(e.edge, e.collisions));
  }
  state.counters["edges"] = static_cast<double>(edges.size());
}

void BM_RegionalOptimizeRepairable(benchmark::State& state) { cycle(state, fixture().repairable); }
void BM_RegionalOptimizeAny(benchmark::State& state) { cycle(state, fixture().all); }

BENCHMARK(BM_RegionalOptimize)->DenseRange(0, 8)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_RegionalOptimizeRepairable)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_RegionalOptimizeAny)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
