// Micro benchmarks of the kinodynamic A*'s heuristic (dynamics/cost_lower_bound.h): the
// limit-aware cost lower bound against the unconstrained steer cost J* it is built on, on search-like
// queries: a state within the limits 0-60 m from a goal at rest (positions in an 18 x 70 x 3.5 m
// box, |v| <= 7 m/s, |a| <= 5 m/s², ρ = 50), 10^5 seeded pairs cycled.
//
// Run: bench_dynamics_cost_lower_bound --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <Eigen/Core>
#include <random>
#include <vector>

#include "ompl_kino_ro/dynamics/bvp_steer.h"
#include "ompl_kino_ro/dynamics/cost_lower_bound.h"

namespace {

using ompl_kino_ro::dynamics::DynamicLimits;
using ompl_kino_ro::dynamics::KinoState;

constexpr std::size_t kPairs = 100000;
constexpr std::uint64_t kSeed = 20240611;

struct Pair {
  KinoState from, to;
};

Eigen::Vector3d uniformInBall(std::mt19937_64& rng, double radius) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (;;) {
    const Eigen::Vector3d x(u(rng), u(rng), u(rng));
    if (x.squaredNorm() <= 1.0) return radius * x;
  }
}

const std::vector<Pair>& pairs() {
  static const std::vector<Pair> p = [] {
    std::mt19937_64 rng(kSeed);
    std::uniform_real_distribution<double> x(-9.0, 9.0), y(-35.0, 35.0), z(0.0, 3.5);
    std::vector<Pair> out(kPairs);
    for (auto& q : out) {
      q.from.p = Eigen::Vector3d(x(rng), y(rng), z(rng));
      q.from.v = uniformInBall(rng, 7.0);
      q.from.a = uniformInBall(rng, 5.0);
      q.to = KinoState::atRest({5.0, 30.0, 1.2});
    }
    return out;
  }();
  return p;
}

void BM_SteerCost(benchmark::State& state) {
  const auto& p = pairs();
  ompl_kino_ro::dynamics::SteerOptions so;
  std::size_t i = 0;
  for (auto _ : state) {
    const Pair& q = p[i++ % kPairs];
    benchmark::DoNotOptimize(ompl_kino_ro::dynamics::steerCost(q.from, q.to, so).cost);
  }
}
BENCHMARK(BM_SteerCost);

void BM_CostLowerBound(benchmark::State& state) {
  const auto& p = pairs();
  const DynamicLimits limits;
  std::size_t i = 0;
  for (auto _ : state) {
    const Pair& q = p[i++ % kPairs];
    benchmark::DoNotOptimize(ompl_kino_ro::dynamics::costLowerBound(q.from, q.to, 50.0, limits));
  }
}
BENCHMARK(BM_CostLowerBound);

}  // namespace

BENCHMARK_MAIN();
