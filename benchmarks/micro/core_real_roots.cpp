// Micro benchmarks of core::realRootsInInterval: random polynomials of degree 3, 5 and 7 built
// from random real roots and complex pairs (seeded), all real roots in an interval, against the
// companion-matrix eigenvalues of Eigen's PolynomialSolver filtered to the same interval.
//
// Run: bench_core_real_roots --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <Eigen/Core>
#include <cmath>
#include <random>
#include <unsupported/Eigen/Polynomials>
#include <vector>

#include "ompl_kino_ro/core/real_roots.h"

namespace {

using ompl_kino_ro::core::Polynomial;

constexpr std::size_t kCount = 20000;

// Degree d: about half the roots real in [-5, 5], the rest complex pairs; leading coefficient 1..3.
const std::vector<Polynomial>& polynomials(int degree) {
  static std::vector<Polynomial> cache[8];
  std::vector<Polynomial>& out = cache[degree];
  if (!out.empty()) return out;
  std::mt19937_64 rng(777 + static_cast<std::uint64_t>(degree));
  std::uniform_real_distribution<double> u(-5.0, 5.0), lead(1.0, 3.0);
  for (std::size_t n = 0; n < kCount; ++n) {
    Polynomial p({lead(rng)});
    int left = degree;
    while (left > 0) {
      if (left >= 2 && u(rng) > 0.0) {
        const double a = u(rng), b = 0.1 + std::abs(u(rng));
        p = p * Polynomial({a * a + b * b, -2.0 * a, 1.0});
        left -= 2;
      } else {
        p = p * Polynomial({-u(rng), 1.0});
        left -= 1;
      }
    }
    out.push_back(p);
  }
  return out;
}

void BM_RealRootsInInterval(benchmark::State& state) {
  const auto& P = polynomials(static_cast<int>(state.range(0)));
  std::size_t i = 0;
  for (auto _ : state) {
    const auto r = ompl_kino_ro::core::realRootsInInterval(P[i], -4.0, 4.0);
    benchmark::DoNotOptimize(r);
    i = (i + 1 == P.size()) ? 0 : i + 1;
  }
}

template <int D>
void eigenRealRoots(const Polynomial& p, double lo, double hi, std::vector<double>& out) {
  Eigen::Matrix<double, D + 1, 1> c;
  for (int k = 0; k <= D; ++k) c[k] = p.coefficient(k);
  Eigen::PolynomialSolver<double, D> solver(c);
  out.clear();
  for (Eigen::Index k = 0; k < solver.roots().size(); ++k) {
    const auto z = solver.roots()[k];
    if (std::abs(z.imag()) <= 1e-8 * std::max(1.0, std::abs(z.real())) && z.real() > lo && z.real() < hi)
      out.push_back(z.real());
  }
}

template <int D>
void BM_EigenRealRoots(benchmark::State& state) {
  const auto& P = polynomials(D);
  std::vector<double> roots;
  roots.reserve(8);
  std::size_t i = 0;
  for (auto _ : state) {
    eigenRealRoots<D>(P[i], -4.0, 4.0, roots);
    benchmark::DoNotOptimize(roots.data());
    i = (i + 1 == P.size()) ? 0 : i + 1;
  }
}

BENCHMARK(BM_RealRootsInInterval)->Arg(3)->Arg(5)->Arg(7);
BENCHMARK(BM_EigenRealRoots<3>);
BENCHMARK(BM_EigenRealRoots<5>);
BENCHMARK(BM_EigenRealRoots<7>);

}  // namespace

BENCHMARK_MAIN();
