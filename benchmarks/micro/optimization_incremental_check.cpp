// The check of one refiner iterate: the certified march of the whole iterate
// (TrajectoryChecker::collisionIntervals) against collision::IncrementalChecker (same answer) when
// it remembers the previous iterate's march. Inputs per scene (seed 1): a front-end-like trajectory
// (tests/optimization/front_end_generator.h), the Proposed refiner's first iterate on it (its QP
// with weights 3 / 97 / 200) and a second iterate: the same QP with one attracting point added in
// the middle piece, 0.3 m off the first iterate (how a colliding iterate is repaired). Also the
// first iterate checked against the remembered front-end (the `remember_front_end` option).
//
//   bench_optimization_incremental_check --benchmark_repetitions=5 --benchmark_report_aggregates_only=true

#include <benchmark/benchmark.h>

#include <random>

#include "../../tests/optimization/front_end_generator.h"
#include "ompl_kino_ro/collision/incremental_checker.h"
#include "ompl_kino_ro/optimization/proposed_refiner.h"
#include "ompl_kino_ro/optimization/spline_qp.h"
#include "ompl_kino_ro/scenes/scene.h"
#include "ompl_kino_ro/scenes/scene_generators.h"

namespace {

using namespace ompl_kino_ro;

const char* kScenes[] = {"forest", "cave", "corridor"};
constexpr int kSceneCount = 3;

struct Input {
  std::shared_ptr<const collision::World> world;
  core::PiecewiseTrajectory front_end, iterate, next_iterate;
};

const Input& sceneInput(int index) {
  static Input cache[kSceneCount];
  Input& in = cache[index];
  if (in.world) return in;
  const scenes::Scene scene = scenes::makeScene(kScenes[index], 1);
  in.world = scenes::buildWorld(scene);
  std::mt19937_64 rng(1);
  for (;;) {
    const auto t = okr_test::makeFrontEnd(in.world, scene.start, scene.goal, rng);
    if (!t) continue;
    in.front_end = *t;
    break;
  }
  optimization::SplineQP qp;
  qp.reset(in.front_end);
  qp.setWeights(optimization::ProposedRefinerOptions{}.weights);
  qp.solve();
  in.iterate = qp.trajectory();
  const int mid = static_cast<int>(in.iterate.size() / 2);
  const core::PolySegment& piece = in.iterate.segments()[static_cast<std::size_t>(mid)];
  qp.addAttractingPoint({mid, piece.position(0.5 * piece.duration) + Eigen::Vector3d(0.3, 0.0, 0.0),
                         0.3 * piece.duration, 0.7 * piece.duration});
  qp.solve();
  in.next_iterate = qp.trajectory();
  return in;
}

std::string label(int scene, const collision::IncrementalChecker& c) {
  return std::string(kScenes[scene]) + ", " + std::to_string(c.counts().certified_segments) + " certified, " +
         std::to_string(c.counts().marched_segments) + " marched";
}

void BM_MarchIterate(benchmark::State& state) {
  const Input& in = sceneInput(static_cast<int>(state.range(0)));
  const collision::TrajectoryChecker checker(in.world);
  state.SetLabel(std::string(kScenes[state.range(0)]) + ", " + std::to_string(in.next_iterate.size()) + " segments");
  for (auto _ : state) benchmark::DoNotOptimize(checker.collisionIntervals(in.next_iterate));
}

// The second iterate after the first was marched and remembered (the refiner's usual case).
void BM_IncrementalNextIterate(benchmark::State& state) {
  const int scene = static_cast<int>(state.range(0));
  const Input& in = sceneInput(scene);
  const collision::TrajectoryChecker checker(in.world);
  collision::IncrementalChecker warm(checker);
  warm.collisionIntervals(in.iterate);
  {
    collision::IncrementalChecker probe = warm;
    probe.collisionIntervals(in.next_iterate);
    state.SetLabel(label(scene, probe) + " (incl. the first iterate's march)");
  }
  for (auto _ : state) {
    collision::IncrementalChecker c = warm;  // a fresh memory each time (BM_CopyMemory: its cost)
    benchmark::DoNotOptimize(c.collisionIntervals(in.next_iterate));
  }
}

// The certificate alone: certifiesFree() on every segment of the second iterate.
void BM_CertifyNextIterate(benchmark::State& state) {
  const Input& in = sceneInput(static_cast<int>(state.range(0)));
  const collision::TrajectoryChecker checker(in.world);
  collision::IncrementalChecker warm(checker);
  warm.collisionIntervals(in.iterate);
  int certified = 0;
  for (std::size_t k = 0; k < in.next_iterate.size(); ++k)
    certified += warm.certifiesFree(k, in.next_iterate.segments()[k]) ? 1 : 0;
  state.SetLabel(std::string(kScenes[state.range(0)]) + ", " + std::to_string(certified) + " of " +
                 std::to_string(in.next_iterate.size()) + " certified");
  for (auto _ : state)
    for (std::size_t k = 0; k < in.next_iterate.size(); ++k)
      benchmark::DoNotOptimize(warm.certifiesFree(k, in.next_iterate.segments()[k]));
}

void BM_CopyMemory(benchmark::State& state) {
  const Input& in = sceneInput(static_cast<int>(state.range(0)));
  const collision::TrajectoryChecker checker(in.world);
  collision::IncrementalChecker warm(checker);
  warm.collisionIntervals(in.iterate);
  for (auto _ : state) {
    collision::IncrementalChecker c = warm;
    benchmark::DoNotOptimize(c.counts());
  }
}

// The first iterate against the remembered front-end.
void BM_IncrementalFirstIterate(benchmark::State& state) {
  const int scene = static_cast<int>(state.range(0));
  const Input& in = sceneInput(scene);
  const collision::TrajectoryChecker checker(in.world);
  collision::IncrementalChecker warm(checker);
  warm.collisionIntervals(in.front_end);
  {
    collision::IncrementalChecker probe = warm;
    probe.collisionIntervals(in.iterate);
    state.SetLabel(label(scene, probe) + " (incl. the front-end's march)");
  }
  for (auto _ : state) {
    collision::IncrementalChecker c = warm;
    benchmark::DoNotOptimize(c.collisionIntervals(in.iterate));
  }
}

BENCHMARK(BM_MarchIterate)->DenseRange(0, kSceneCount - 1)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_IncrementalNextIterate)->DenseRange(0, kSceneCount - 1)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_CertifyNextIterate)->DenseRange(0, kSceneCount - 1)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_CopyMemory)->DenseRange(0, kSceneCount - 1)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_IncrementalFirstIterate)->DenseRange(0, kSceneCount - 1)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
