#pragma once
// Seeded random states and pairs for the dynamics tests, and a quadrature rule that is independent
// of the closed forms under test.

#include <Eigen/Core>
#include <cmath>
#include <cstddef>
#include <random>
#include <vector>

#include "ompl_kino_ro/dynamics/bvp_steer.h"
#include "ompl_kino_ro/dynamics/triple_integrator.h"

namespace ompl_kino_ro::dynamics::test {

/// Sample counts of the randomized tests: as written in optimized builds (NDEBUG, the Release
/// build the suite's time budget is for), 1/50 in unoptimized ones (Debug, sanitizers), where
/// Eigen code runs ~50x slower. Thresholds on counts are scaled the same way.
constexpr std::size_t sampleCount(std::size_t n) {
#ifdef NDEBUG
  return n;
#else
  return n / 50 > 0 ? n / 50 : 1;
#endif
}

inline Eigen::Vector3d uniformInBall(std::mt19937_64& rng, double radius) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (;;) {
    const Eigen::Vector3d x(u(rng), u(rng), u(rng));
    if (x.squaredNorm() <= 1.0) return radius * x;
  }
}

/// Position uniform in [0, box]^3 (m), |v| <= v_max, |a| <= a_max (uniform in the balls).
inline KinoState randomState(std::mt19937_64& rng, double box = 30.0, double v_max = 7.0, double a_max = 5.0) {
  std::uniform_real_distribution<double> u(0.0, box);
  KinoState s;
  s.p = Eigen::Vector3d(u(rng), u(rng), u(rng));
  s.v = uniformInBall(rng, v_max);
  s.a = uniformInBall(rng, a_max);
  return s;
}

struct StatePair {
  KinoState from, to;
};

inline std::vector<StatePair> randomPairs(std::uint64_t seed, std::size_t n) {
  std::mt19937_64 rng(seed);
  std::vector<StatePair> out(n);
  for (auto& q : out) {
    q.from = randomState(rng);
    q.to = randomState(rng);
  }
  return out;
}

constexpr BoundaryVariant kAllVariants[3] = {BoundaryVariant::kFullyConstrained, BoundaryVariant::kEndAccelerationFree,
                                             BoundaryVariant::kStartAccelerationFree};

inline const char* variantName(BoundaryVariant v) {
  switch (v) {
    case BoundaryVariant::kFullyConstrained:
      return "fully constrained";
    case BoundaryVariant::kEndAccelerationFree:
      return "end acceleration free";
    case BoundaryVariant::kStartAccelerationFree:
      return "start acceleration free";
  }
  return "?";
}

/// Composite 5-point Gauss-Legendre quadrature of f on [a, b] (exact for degree <= 9 per cell).
/// Nodes: 0 and ±sqrt(5 ∓ 2 sqrt(10/7)) / 3, the roots of the Legendre polynomial P5.
template <class F>
double gaussLegendre(const F& f, double a, double b, int cells) {
  const double x1 = std::sqrt(5.0 - 2.0 * std::sqrt(10.0 / 7.0)) / 3.0;
  const double x2 = std::sqrt(5.0 + 2.0 * std::sqrt(10.0 / 7.0)) / 3.0;
  const double w1 = (322.0 + 13.0 * std::sqrt(70.0)) / 900.0, w2 = (322.0 - 13.0 * std::sqrt(70.0)) / 900.0;
  const double x[5] = {-x2, -x1, 0.0, x1, x2}, w[5] = {w2, w1, 128.0 / 225.0, w1, w2};
  const double h = (b - a) / cells;
  double sum = 0.0;
  for (int c = 0; c < cells; ++c) {
    const double m = a + (c + 0.5) * h;
    for (int i = 0; i < 5; ++i) sum += w[i] * f(m + 0.5 * h * x[i]);
  }
  return 0.5 * h * sum;
}

/// Componentwise relative error |a - b| / max(1, |b|) (the "relative to magnitude" of the tests).
inline double relativeError(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return (a - b).norm() / std::max(1.0, b.norm());
}

}  // namespace ompl_kino_ro::dynamics::test
