// World query costs (Google Benchmark): point queries and 2 s quintic edge checks, fast path
// against FCL alone in the same run.
//
//   bench_collision_queries --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
//
// Point queries cycle through 65 536 pre-drawn points (uniform in the bounds; "Free" keeps the
// free ones), so caches see a realistic spread. Edge checks use 1000 quintics of 2 s between
// free points 3-8 m apart with |v| <= 3 m/s at both ends (a steer-like mix: some collide and
// stop early). BM_EdgeMedian times every edge on its own (repeated K times) and reports the
// median, mean and 90th percentile over edges as counters; the FCL variant runs the same
// certified marching with FCL queries only (TrajectoryCheckOptions::exact_only), and "FclDt"
// samples every 0.02 s with FCL collide (the authors' fixed-step check, which can tunnel).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <random>

#include "../../tests/collision/collision_test_util.h"
#include "ompl_kino_ro/collision/trajectory_checker.h"
#include "ompl_kino_ro/scenes/scene_generators.h"

using namespace ompl_kino_ro;
using namespace ompl_kino_ro::collision;
using namespace ompl_kino_ro::scenes;

namespace {

struct Fixture {
  Scene scene;
  std::shared_ptr<World> world;
  std::vector<Eigen::Vector3d> any, free;
  std::vector<core::PolySegment> edges;
  double colliding_fraction = 0.0;
};

const Fixture& fixture(const std::string& type) {
  static std::map<std::string, Fixture> cache;
  auto it = cache.find(type);
  if (it != cache.end()) return it->second;
  Fixture f;
  f.scene = makeScene(type, 1);
  f.world = buildWorld(f.scene);
  const World& w = *f.world;
  std::mt19937_64 rng(7);
  while (f.any.size() < 65536) f.any.push_back(okr_test::uniformIn(rng, f.scene.bounds.min, f.scene.bounds.max));
  while (f.free.size() < 65536) {
    const Eigen::Vector3d p = okr_test::uniformIn(rng, f.scene.bounds.min, f.scene.bounds.max);
    if (w.isFreeExact(p)) f.free.push_back(p);
  }
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const Bounds& b = f.scene.bounds;
  const Eigen::Vector3d lo(b.min.x(), b.min.y(), 0.5), hi(b.max.x(), b.max.y(), std::min(b.max.z(), 3.0));
  TrajectoryChecker checker(f.world);
  int colliding = 0;
  while (f.edges.size() < 1000) {
    const Eigen::Vector3d p0 = okr_test::uniformIn(rng, lo, hi);
    const double ang = 6.283185307 * u(rng), len = 3.0 + 5.0 * u(rng);
    const Eigen::Vector3d p1 = p0 + len * Eigen::Vector3d(std::cos(ang), std::sin(ang), 0.3 * (u(rng) - 0.5));
    if (!(p1.array() >= lo.array()).all() || !(p1.array() <= hi.array()).all()) continue;
    if (!w.isFreeExact(p0) || !w.isFreeExact(p1)) continue;
    auto vel = [&] {
      const double a = 6.283185307 * u(rng), s = 3.0 * u(rng);
      return Eigen::Vector3d(s * std::cos(a), s * std::sin(a), 0.0);
    };
    f.edges.push_back(
        okr_test::quinticSegment(p0, vel(), Eigen::Vector3d::Zero(), p1, vel(), Eigen::Vector3d::Zero(), 2.0));
    colliding += !checker.isFree(f.edges.back());
  }
  f.colliding_fraction = colliding / 1000.0;
  return cache.emplace(type, std::move(f)).first->second;
}

template <typename Query>
void pointLoop(benchmark::State& state, const std::vector<Eigen::Vector3d>& pts, Query q) {
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(q(pts[i]));
    i = (i + 1) & 65535;
  }
}

void BM_IsFree(benchmark::State& state, const std::string& type, bool free_only, bool fcl) {
  const Fixture& f = fixture(type);
  const World& w = *f.world;
  const auto& pts = free_only ? f.free : f.any;
  if (fcl)
    pointLoop(state, pts, [&](const Eigen::Vector3d& p) { return w.isFreeExact(p); });
  else
    pointLoop(state, pts, [&](const Eigen::Vector3d& p) { return w.isFree(p); });
}

void BM_Clearance(benchmark::State& state, const std::string& type, int mode) {
  const Fixture& f = fixture(type);
  const World& w = *f.world;
  if (mode == 0) pointLoop(state, f.any, [&](const Eigen::Vector3d& p) { return w.clearance(p); });
  if (mode == 1) pointLoop(state, f.any, [&](const Eigen::Vector3d& p) { return w.clearanceExact(p); });
  if (mode == 2) pointLoop(state, f.any, [&](const Eigen::Vector3d& p) { return w.clearanceLowerBound(p); });
}

// FCL alone, fixed step: the authors' 0.02 s sampling (not tunnelling-proof).
bool fixedStepFree(const World& w, const core::PolySegment& s) {
  for (double t = 0.0; t <= s.duration + 1e-12; t += 0.02)
    if (!w.isFreeExact(s.position(std::min(t, s.duration)))) return false;
  return true;
}

void BM_Edge(benchmark::State& state, const std::string& type, int mode) {
  const Fixture& f = fixture(type);
  TrajectoryCheckOptions o;
  o.exact_only = mode == 1;
  const TrajectoryChecker checker(f.world, o);
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(mode == 2 ? fixedStepFree(*f.world, f.edges[i]) : checker.isFree(f.edges[i]));
    i = (i + 1) % f.edges.size();
  }
  state.counters["colliding_fraction"] = f.colliding_fraction;
}

// Per-edge timing: every edge checked K times in a row; median / mean / p90 over edges.
void BM_EdgeMedian(benchmark::State& state, const std::string& type, int mode) {
  const Fixture& f = fixture(type);
  TrajectoryCheckOptions o;
  o.exact_only = mode == 1;
  const TrajectoryChecker checker(f.world, o);
  const int K = mode == 0 ? 50 : 5;
  std::vector<double> per_edge;
  for (auto _ : state) {
    per_edge.clear();
    for (const auto& e : f.edges) {
      const auto t0 = std::chrono::steady_clock::now();
      for (int k = 0; k < K; ++k) benchmark::DoNotOptimize(mode == 2 ? fixedStepFree(*f.world, e) : checker.isFree(e));
      const auto t1 = std::chrono::steady_clock::now();
      per_edge.push_back(std::chrono::duration<double, std::nano>(t1 - t0).count() / K);
    }
  }
  std::vector<double> sorted = per_edge;
  std::sort(sorted.begin(), sorted.end());
  double mean = 0.0;
  for (const double v : sorted) mean += v / static_cast<double>(sorted.size());
  state.counters["median_ns"] = sorted[sorted.size() / 2];
  state.counters["mean_ns"] = mean;
  state.counters["p90_ns"] = sorted[sorted.size() * 9 / 10];
  state.counters["colliding_fraction"] = f.colliding_fraction;
}

}  // namespace

BENCHMARK_CAPTURE(BM_IsFree, forest_free_fast, std::string("forest"), true, false);
BENCHMARK_CAPTURE(BM_IsFree, forest_free_fcl, std::string("forest"), true, true);
BENCHMARK_CAPTURE(BM_IsFree, forest_any_fast, std::string("forest"), false, false);
BENCHMARK_CAPTURE(BM_IsFree, forest_any_fcl, std::string("forest"), false, true);
BENCHMARK_CAPTURE(BM_IsFree, cave_free_fast, std::string("cave"), true, false);
BENCHMARK_CAPTURE(BM_IsFree, cave_free_fcl, std::string("cave"), true, true);
BENCHMARK_CAPTURE(BM_Clearance, forest_fast, std::string("forest"), 0);
BENCHMARK_CAPTURE(BM_Clearance, forest_fcl, std::string("forest"), 1);
BENCHMARK_CAPTURE(BM_Clearance, forest_lower_bound, std::string("forest"), 2);
BENCHMARK_CAPTURE(BM_Edge, forest_fast, std::string("forest"), 0);
BENCHMARK_CAPTURE(BM_Edge, forest_fcl, std::string("forest"), 1);
BENCHMARK_CAPTURE(BM_Edge, forest_fcl_dt, std::string("forest"), 2);
BENCHMARK_CAPTURE(BM_EdgeMedian, forest_fast, std::string("forest"), 0)->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_EdgeMedian, forest_fcl, std::string("forest"), 1)->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_EdgeMedian, forest_fcl_dt, std::string("forest"), 2)->Iterations(1)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
