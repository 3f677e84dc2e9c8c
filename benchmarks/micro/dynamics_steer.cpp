// Micro benchmarks of the triple-integrator steer (issue 2): steer per boundary variant, steerCost,
// the exact limit check on the steer segment, steer + limit check, and -- as the reference -- the
// same τ* solve done the straightforward way with Eigen's companion-matrix PolynomialSolver.
//
// All timed loops cycle through the same 10^5 pre-generated random state pairs (seeded): positions
// in a 30 m box, |v| <= 7 m/s, |a| <= 5 m/s^2, ρ = 50, T_max = 100 s. Before timing, main() checks
// that the Eigen path and ours give the same τ* on every pair and prints the disagreements.
//
// Run: bench_dynamics_steer --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <Eigen/Core>
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <unsupported/Eigen/Polynomials>
#include <vector>

#include "ompl_kino_ro/dynamics/bvp_steer.h"
#include "ompl_kino_ro/dynamics/derivative_limits.h"

namespace {

using ompl_kino_ro::dynamics::BoundaryVariant;
using ompl_kino_ro::dynamics::KinoState;
using ompl_kino_ro::dynamics::SteerOptions;
using ompl_kino_ro::dynamics::SteerResult;
using ompl_kino_ro::dynamics::SteerStatus;

constexpr std::size_t kPairs = 100000;
constexpr std::uint64_t kSeed = 20240602;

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
    std::uniform_real_distribution<double> box(0.0, 30.0);
    std::vector<Pair> out(kPairs);
    for (auto& q : out) {
      for (KinoState* s : {&q.from, &q.to}) {
        s->p = Eigen::Vector3d(box(rng), box(rng), box(rng));
        s->v = uniformInBall(rng, 7.0);
        s->a = uniformInBall(rng, 5.0);
      }
    }
    return out;
  }();
  return p;
}

SteerOptions optionsFor(int variant) {
  SteerOptions o;
  o.variant = static_cast<BoundaryVariant>(variant);
  return o;
}

// The straightforward τ*: all complex roots of the degree-6 stationarity polynomial from the
// companion matrix (Eigen's PolynomialSolver), keep the real ones in (0, T_max], take min J.
// Returns NaN if there is no candidate.
double eigenTauStar(const KinoState& from, const KinoState& to, const SteerOptions& o, double* cost) {
  const ompl_kino_ro::core::Polynomial p = ompl_kino_ro::dynamics::stationarityPolynomial(from, to, o.rho, o.variant);
  Eigen::Matrix<double, 7, 1> c;
  for (int i = 0; i <= 6; ++i) c[i] = p.coefficient(i);
  Eigen::PolynomialSolver<double, 6> solver(c);
  double bestT = std::numeric_limits<double>::quiet_NaN(), bestJ = std::numeric_limits<double>::infinity();
  for (Eigen::Index i = 0; i < solver.roots().size(); ++i) {
    const std::complex<double> z = solver.roots()[i];
    if (std::abs(z.imag()) > 1e-8 * std::max(1.0, std::abs(z.real()))) continue;
    const double T = z.real();
    if (!(T > 0.0 && T <= o.max_duration_s)) continue;
    const double J = ompl_kino_ro::dynamics::costForDuration(from, to, T, o.rho, o.variant);
    if (J < bestJ) {
      bestJ = J;
      bestT = T;
    }
  }
  if (cost) *cost = bestJ;
  return bestT;
}

void BM_Steer(benchmark::State& state) {
  const auto& P = pairs();
  const SteerOptions o = optionsFor(static_cast<int>(state.range(0)));
  std::size_t i = 0;
  for (auto _ : state) {
    const Pair& q = P[i];
    i = (i + 1 == P.size()) ? 0 : i + 1;
    SteerResult r = ompl_kino_ro::dynamics::steer(q.from, q.to, o);
    benchmark::DoNotOptimize(r);
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()));
}

void BM_SteerCost(benchmark::State& state) {
  const auto& P = pairs();
  const SteerOptions o = optionsFor(static_cast<int>(state.range(0)));
  std::size_t i = 0;
  for (auto _ : state) {
    const Pair& q = P[i];
    i = (i + 1 == P.size()) ? 0 : i + 1;
    SteerResult r = ompl_kino_ro::dynamics::steerCost(q.from, q.to, o);
    benchmark::DoNotOptimize(r);
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()));
}

// The exact limit check alone, on the (pre-computed) steer segments of the pairs.
void BM_WithinLimits(benchmark::State& state) {
  const auto& P = pairs();
  const SteerOptions o = optionsFor(static_cast<int>(state.range(0)));
  std::vector<ompl_kino_ro::core::PolySegment> segs;
  segs.reserve(P.size());
  for (const auto& q : P) segs.push_back(ompl_kino_ro::dynamics::steer(q.from, q.to, o).segment);
  const ompl_kino_ro::dynamics::DynamicLimits limits;  // 7 m/s, 5 m/s^2, 15 m/s^3
  std::size_t i = 0, feasible = 0;
  for (auto _ : state) {
    const bool ok = ompl_kino_ro::dynamics::withinLimits(segs[i], limits);
    feasible += ok ? 1 : 0;
    benchmark::DoNotOptimize(ok);
    i = (i + 1 == segs.size()) ? 0 : i + 1;
  }
  state.counters["feasible_fraction"] =
      static_cast<double>(feasible) / static_cast<double>(std::max<int64_t>(1, state.iterations()));
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()));
}

// The exact maxima of |v|, |a|, |j| (the scoring path, not the planner's hot path).
void BM_SegmentMaxima(benchmark::State& state) {
  const auto& P = pairs();
  const SteerOptions o = optionsFor(static_cast<int>(state.range(0)));
  std::vector<ompl_kino_ro::core::PolySegment> segs;
  segs.reserve(P.size());
  for (const auto& q : P) segs.push_back(ompl_kino_ro::dynamics::steer(q.from, q.to, o).segment);
  std::size_t i = 0;
  for (auto _ : state) {
    const auto m = ompl_kino_ro::dynamics::segmentMaxima(segs[i]);
    benchmark::DoNotOptimize(m);
    i = (i + 1 == segs.size()) ? 0 : i + 1;
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()));
}

void BM_SteerAndLimitCheck(benchmark::State& state) {
  const auto& P = pairs();
  const SteerOptions o = optionsFor(static_cast<int>(state.range(0)));
  const ompl_kino_ro::dynamics::DynamicLimits limits;
  std::size_t i = 0;
  for (auto _ : state) {
    const Pair& q = P[i];
    i = (i + 1 == P.size()) ? 0 : i + 1;
    const SteerResult r = ompl_kino_ro::dynamics::steer(q.from, q.to, o);
    const bool ok = r.ok() && ompl_kino_ro::dynamics::withinLimits(r.segment, limits);
    benchmark::DoNotOptimize(ok);
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()));
}

void BM_EigenTauStar(benchmark::State& state) {
  const auto& P = pairs();
  const SteerOptions o = optionsFor(static_cast<int>(state.range(0)));
  std::size_t i = 0;
  for (auto _ : state) {
    const Pair& q = P[i];
    i = (i + 1 == P.size()) ? 0 : i + 1;
    double J = 0.0;
    const double T = eigenTauStar(q.from, q.to, o, &J);
    benchmark::DoNotOptimize(T);
    benchmark::DoNotOptimize(J);
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()));
}

// Arg: 0 = kFullyConstrained, 1 = kEndAccelerationFree, 2 = kStartAccelerationFree.
BENCHMARK(BM_Steer)->DenseRange(0, 2);
BENCHMARK(BM_SteerCost)->DenseRange(0, 2);
BENCHMARK(BM_WithinLimits)->DenseRange(0, 2);
BENCHMARK(BM_SteerAndLimitCheck)->DenseRange(0, 2);
BENCHMARK(BM_SegmentMaxima)->DenseRange(0, 2);
BENCHMARK(BM_EigenTauStar)->DenseRange(0, 2);

// Not timed: both τ* solvers agree on every pair (1e-6 relative), and the statuses match
// (no Eigen candidate <=> kNoRootInRange with the optimum beyond T_max).
int checkAgreement() {
  const char* names[3] = {"fully constrained", "end acc free", "start acc free"};
  int total_bad = 0;
  for (int v = 0; v < 3; ++v) {
    const SteerOptions o = optionsFor(v);
    int bad = 0, no_root = 0;
    for (std::size_t i = 0; i < pairs().size(); ++i) {
      const Pair& q = pairs()[i];
      const SteerResult r = ompl_kino_ro::dynamics::steerCost(q.from, q.to, o);
      double Je = 0.0;
      const double Te = eigenTauStar(q.from, q.to, o, &Je);
      if (r.status == SteerStatus::kNoRootInRange) ++no_root;
      const double Tours = r.ok() ? r.duration : std::numeric_limits<double>::quiet_NaN();
      const bool both_none = std::isnan(Te) && std::isnan(Tours);
      const bool agree = both_none || std::abs(Tours - Te) <= 1e-6 * std::abs(Te);
      if (!agree) {
        if (bad < 10)
          std::printf(
              "  disagreement (%s) pair %zu: ours tau* = %.12g (%s, J = %.12g), Eigen tau* = %.12g (J = %.12g)\n",
              names[v], i, r.duration, ompl_kino_ro::dynamics::toString(r.status), r.cost, Te, Je);
        ++bad;
      }
    }
    std::printf("tau* check (%s): %zu pairs, %d disagreements > 1e-6 relative, %d kNoRootInRange\n", names[v],
                pairs().size(), bad, no_root);
    total_bad += bad;
  }
  std::fflush(stdout);
  return total_bad;
}

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  checkAgreement();
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
