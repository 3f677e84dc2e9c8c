// The limit-aware cost lower bound (cost_lower_bound.h): the 1-D minimum time against an oracle
// built from the reachable-distance envelopes, and the bound never above the cost (nor the
// duration bound above the duration) of trajectories that satisfy the limits.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "ompl_kino_ro/dynamics/bvp_steer.h"
#include "ompl_kino_ro/dynamics/cost_lower_bound.h"
#include "ompl_kino_ro/dynamics/derivative_limits.h"
#include "ompl_kino_ro/dynamics/time_enlargement.h"
#include "random_states.h"

namespace ompl_kino_ro::dynamics {
namespace {

// Oracle for the 1-D minimum time, from first principles: in time T the speed profile lies
// pointwise between the envelopes max(s0 - At, -V, s1 - A(T - t)) and min(s0 + At, V,
// s1 + A(T - t)), and every distance between their integrals is reachable (the reachable set is
// convex). The minimum time is the first T at which d falls between them, found by a scan and
// bisection with the envelopes integrated numerically.
double envelopeDistance(double T, double s0, double s1, double V, double A, bool upper) {
  constexpr int kSteps = 4000;
  double sum = 0.0;
  for (int k = 0; k <= kSteps; ++k) {
    const double t = T * k / kSteps;
    const double v = upper ? std::min({s0 + A * t, V, s1 + A * (T - t)}) : std::max({s0 - A * t, -V, s1 - A * (T - t)});
    sum += (k == 0 || k == kSteps ? 0.5 : 1.0) * v;
  }
  return sum * T / kSteps;
}

bool reachable(double T, double d, double s0, double s1, double V, double A) {
  if (std::abs(s1 - s0) > A * T) return false;
  return envelopeDistance(T, s0, s1, V, A, false) <= d && d <= envelopeDistance(T, s0, s1, V, A, true);
}

double oracleMinimumTime(double d, double s0, double s1, double V, double A) {
  double lo = 0.0, hi = 1e-3;
  while (!reachable(hi, d, s0, s1, V, A)) {
    lo = hi;
    hi *= 1.5;
  }
  for (int i = 0; i < 60; ++i) {
    const double mid = 0.5 * (lo + hi);
    (reachable(mid, d, s0, s1, V, A) ? hi : lo) = mid;
  }
  return hi;
}

TEST(MinimumTime1D, ClosedFormsRestToRest) {
  const double V = 7.0, A = 5.0;
  // Short: triangle profile 2 sqrt(d / A); long: d / V + V / A.
  EXPECT_NEAR(minimumTime1D(4.0, 0, 0, V, A), 2.0 * std::sqrt(4.0 / A), 1e-12);
  EXPECT_NEAR(minimumTime1D(60.0, 0, 0, V, A), 60.0 / V + V / A, 1e-12);
  EXPECT_NEAR(minimumTime1D(0.0, 0, 0, V, A), 0.0, 1e-15);
  // Cruising at V already: d / V.
  EXPECT_NEAR(minimumTime1D(21.0, V, V, V, A), 3.0, 1e-12);
  // Reversing: from +3 m/s back to the start at rest.
  EXPECT_GT(minimumTime1D(0.0, 3.0, 0.0, V, A), 3.0 / A);
  EXPECT_THROW(minimumTime1D(1.0, 0, 0, 0.0, A), std::invalid_argument);
  EXPECT_THROW(minimumTime1D(NAN, 0, 0, V, A), std::invalid_argument);
}

TEST(MinimumTime1D, EqualsTheEnvelopeOracle) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> dist(-30.0, 60.0), speed(-7.0, 7.0);
  const double V = 7.0, A = 5.0;
  const std::size_t n = test::sampleCount(150);
  for (std::size_t i = 0; i < n; ++i) {
    const double d = dist(rng), s0 = speed(rng), s1 = speed(rng);
    const double T = minimumTime1D(d, s0, s1, V, A), oracle = oracleMinimumTime(d, s0, s1, V, A);
    EXPECT_NEAR(T, oracle, 2e-3 * std::max(1.0, oracle)) << "d " << d << " s0 " << s0 << " s1 " << s1;
  }
}

// Every edge that satisfies the limits (optimal steer, time-enlarged where needed) lasts at least
// the duration bound and costs at least the cost bound; the bound is never below J*.
TEST(CostLowerBound, NeverAboveFeasibleEdges) {
  const DynamicLimits limits;  // 7 / 5 / 15
  const double rho = 50.0;
  std::size_t feasible = 0, above_jstar = 0;
  const auto pairs = test::randomPairs(5, test::sampleCount(3000));
  for (const auto& pr : pairs) {
    KinoState from = pr.from, to = pr.to;
    from.v *= 0.8;  // inside the limits
    to.v *= 0.8;
    from.a *= 0.8;
    to.a *= 0.8;
    const double h = costLowerBound(from, to, rho, limits);
    SteerOptions so;
    so.rho = rho;
    const double jstar = steerCost(from, to, so).cost;
    EXPECT_GE(h, jstar * (1 - 1e-12));
    if (h > jstar * (1 + 1e-6)) ++above_jstar;
    TimeEnlargementOptions more;
    more.max_steps = 30;
    bool ok = false;
    const SteerResult r = steerWithinLimits(from, to, so, limits, more, ok);
    if (!ok) continue;
    ++feasible;
    EXPECT_GE(r.duration, minimumDurationLowerBound(from, to, limits) * (1 - 1e-12));
    EXPECT_GE(r.cost, h * (1 - 1e-12));
  }
  EXPECT_GT(feasible, pairs.size() / 2);
  // The bound is informative: for a good share of pairs (15 % in this 30 m box) it is above J*.
  EXPECT_GT(above_jstar, pairs.size() / 10);
}

// Random constant-jerk chains within the limits: their durations and costs bound the bounds.
TEST(CostLowerBound, NeverAboveConstantJerkChains) {
  const DynamicLimits limits;
  const double rho = 50.0;
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::size_t checked = 0;
  for (std::size_t trial = 0; trial < test::sampleCount(400); ++trial) {
    const KinoState start = KinoState::atRest({0, 0, 0});
    KinoState x = start;
    double T = 0.0, J = 0.0;
    for (int k = 0; k < 30; ++k) {
      const Eigen::Vector3d j = Eigen::Vector3d(u(rng), u(rng), u(rng)).normalized() * 15.0 * std::abs(u(rng));
      const double dt = 0.2 + 0.3 * std::abs(u(rng));
      const core::PolySegment s = constantJerkSegment(x, j, dt);
      if (!withinLimits(s, limits)) continue;
      x = propagate(x, j, dt);
      T += dt;
      J += (rho + 0.5 * j.squaredNorm()) * dt;
      ++checked;
      EXPECT_GE(T, minimumDurationLowerBound(start, x, limits) * (1 - 1e-12));
      EXPECT_GE(J, costLowerBound(start, x, rho, limits) * (1 - 1e-12));
    }
  }
  EXPECT_GT(checked, test::sampleCount(400) * 5);
}

TEST(CostLowerBound, TightForALongRestToRestFlight) {
  // 60 m at rest to rest: the unconstrained optimum flies at ~16 m/s (J*/ρ ~ 8.5 s), while any
  // trajectory within 7 m/s, 5 m/s² takes at least 60/7 + 7/5 s.
  const KinoState a = KinoState::atRest({0, 0, 1}), b = KinoState::atRest({0, 60, 1});
  const DynamicLimits limits;
  const double h = costLowerBound(a, b, 50.0, limits);
  EXPECT_GE(h / 50.0, 60.0 / 7.0 + 7.0 / 5.0);
  SteerOptions so;
  EXPECT_LT(steerCost(a, b, so).cost / 50.0, 9.0);
  EXPECT_EQ(costLowerBound(a, a, 50.0, limits), 0.0);
  EXPECT_THROW(costLowerBound(a, b, 0.0, limits), std::invalid_argument);
  EXPECT_THROW(costLowerBound(a, b, 50.0, DynamicLimits{-1.0, 5.0, 15.0}), std::invalid_argument);
}

}  // namespace
}  // namespace ompl_kino_ro::dynamics
