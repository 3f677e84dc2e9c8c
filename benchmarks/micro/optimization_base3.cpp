// Base 3 kernels: the distance-field build per scene (the paper charges about 150 ms for it), one
// cost-and-gradient evaluation, and one whole refine() on a front-end-like trajectory
// (tests/optimization/front_end_generator.h) in the forest, per control-point count.
//
//   bench_optimization_base3 --benchmark_repetitions=5 --benchmark_report_aggregates_only=true

#include <benchmark/benchmark.h>

#include <random>

#include "../../tests/optimization/front_end_generator.h"
#include "ompl_kino_ro/optimization/base3_bspline.h"
#include "ompl_kino_ro/scenes/scene_generators.h"
#include "optimization/bspline_cost.h"
#include "optimization/clearance_field.h"
#include "optimization/uniform_bspline.h"

namespace {

using namespace ompl_kino_ro;

const char* kScenes[] = {"forest", "cave", "corridor"};

std::shared_ptr<const collision::World> sceneWorld(int index) {
  static std::shared_ptr<const collision::World> cache[3];
  auto& w = cache[index];
  if (!w) w = scenes::buildWorld(scenes::makeScene(kScenes[index], 1));
  return w;
}

core::PiecewiseTrajectory forestFrontEnd() {
  const auto w = sceneWorld(0);
  const scenes::Scene scene = scenes::makeScene("forest", 1);
  std::mt19937_64 rng(1);
  for (;;) {
    const auto t = okr_test::makeFrontEnd(w, scene.start, scene.goal, rng);
    if (t) return *t;
  }
}

void BM_DistanceFieldBuild(benchmark::State& state) {
  const auto w = sceneWorld(static_cast<int>(state.range(0)));
  state.SetLabel(kScenes[state.range(0)]);
  for (auto _ : state) {
    const optimization::detail::ClearanceField field(*w, 0.1, 30'000'000);
    benchmark::DoNotOptimize(field.bytes());
  }
}

void BM_CostAndGradient(benchmark::State& state) {
  const auto w = sceneWorld(0);
  const optimization::detail::ClearanceField field(*w, 0.1, 30'000'000);
  const optimization::detail::BsplineCost cost(field, {});
  const optimization::detail::UniformBspline b =
      optimization::detail::fitUniformBspline(forestFrontEnd(), static_cast<int>(state.range(0)));
  std::vector<Eigen::Vector3d> gradient;
  for (auto _ : state) {
    benchmark::DoNotOptimize(cost.evaluate(b.control_points, b.knot_span_s, &gradient));
    benchmark::ClobberMemory();
  }
  state.SetLabel(std::to_string(b.control_points.size()) + " control points");
}

void BM_Refine(benchmark::State& state) {
  const auto w = sceneWorld(0);
  const optimization::Base3Refiner refiner(w, {}, 50.0);
  const core::PiecewiseTrajectory in = forestFrontEnd();
  int evaluations = 0;
  bool success = false;
  for (auto _ : state) {
    const optimization::RefineResult r = refiner.refine(in);
    evaluations = r.iterations;
    success = r.success;
    benchmark::DoNotOptimize(r.trajectory.size());
  }
  state.SetLabel(std::to_string(evaluations) + " evaluations, " + (success ? "success" : "failure") + ", " +
                 std::to_string(in.duration()) + " s input");
}

BENCHMARK(BM_DistanceFieldBuild)->DenseRange(0, 2)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_CostAndGradient)->Arg(100)->Arg(300)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Refine)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
