// Exact maxima of |v|, |a|, |j| against dense sampling (10^5 points), and withinLimits against the
// exact maxima, on steer edges, fixed-duration quintics, constant-jerk pieces and random quintics.
#include "ompl_kino_ro/dynamics/derivative_limits.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "ompl_kino_ro/dynamics/bvp_steer.h"
#include "random_states.h"

namespace ompl_kino_ro::dynamics {
namespace {

// A mix of segments: steer edges of each variant, quintics at off-optimal durations, constant-jerk
// cubics and quintics with random coefficients.
std::vector<core::PolySegment> mixedSegments(std::uint64_t seed, int per_kind) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0), ue(0.0, 1.0);
  std::vector<core::PolySegment> out;
  for (int i = 0; i < per_kind; ++i) {
    const KinoState a = test::randomState(rng), b = test::randomState(rng);
    const BoundaryVariant v = test::kAllVariants[i % 3];
    const SteerResult r = steer(a, b, {50.0, 100.0, v});
    out.push_back(r.segment);
    out.push_back(minimumJerkSegment(a, b, r.duration * (0.3 + 3.0 * ue(rng)), v));
    out.push_back(constantJerkSegment(a, test::uniformInBall(rng, 20.0), 0.1 + 3.0 * ue(rng)));
    core::PolySegment s;
    s.duration = 0.05 + 5.0 * ue(rng);
    for (int k = 0; k < 3; ++k)
      for (int c = 0; c < 6; ++c) s.coeffs(k, c) = 3.0 * u(rng) / std::pow(s.duration, c);
    out.push_back(s);
  }
  return out;
}

SegmentMaxima sampledMaxima(const core::PolySegment& s, int samples) {
  SegmentMaxima m;
  for (int k = 0; k <= samples; ++k) {
    const double t = s.duration * k / samples;
    m.max_speed = std::max(m.max_speed, s.velocity(t).norm());
    m.max_acc = std::max(m.max_acc, s.acceleration(t).norm());
    m.max_jerk = std::max(m.max_jerk, s.jerk(t).norm());
  }
  return m;
}

TEST(DerivativeLimits, ExactMaximaAgreeWithDenseSamplingAndAreNeverBelow) {
  const auto segs = mixedSegments(401, static_cast<int>(test::sampleCount(60)));
  for (std::size_t i = 0; i < segs.size(); ++i) {
    const core::PolySegment& s = segs[i];
    const SegmentMaxima e = segmentMaxima(s), d = sampledMaxima(s, 100000);
    const double exact[3] = {e.max_speed, e.max_acc, e.max_jerk}, dense[3] = {d.max_speed, d.max_acc, d.max_jerk};
    for (int k = 0; k < 3; ++k) {
      // Never below any sample (up to rounding of the samples themselves), and within 1e-9.
      EXPECT_GE(exact[k], dense[k] * (1.0 - 1e-13)) << "segment " << i << " derivative " << k + 1;
      EXPECT_LE(exact[k] - dense[k], 1e-9 * std::max(1.0, exact[k])) << "segment " << i << " derivative " << k + 1;
      EXPECT_EQ(exact[k], maxDerivativeNorm(s, k + 1));
    }
    if (HasFailure()) return;
  }
}

TEST(DerivativeLimits, WithinLimitsAgreesWithExactMaxima) {
  // Limits drawn around the exact maxima (x0.7 .. x1.3 each), so that every branch of the test
  // (hull inside, end point outside, subdivision, exact fall-back) is exercised both ways.
  const auto segs = mixedSegments(402, static_cast<int>(test::sampleCount(2500)));
  std::mt19937_64 rng(403);
  std::uniform_real_distribution<double> u(0.7, 1.3);
  int within = 0, violated = 0, skipped_ties = 0;
  for (const auto& s : segs) {
    const SegmentMaxima m = segmentMaxima(s);
    for (int trial = 0; trial < 4; ++trial) {
      DynamicLimits l;
      l.v_max = m.max_speed * u(rng);
      l.a_max = m.max_acc * u(rng);
      l.j_max = m.max_jerk * u(rng);
      // A limit within 1e-9 of the maximum is a tie that rounding may decide either way.
      const auto tie = [](double max, double lim) { return std::abs(max - lim) <= 1e-9 * std::max(1.0, lim); };
      if (tie(m.max_speed, l.v_max) || tie(m.max_acc, l.a_max) || tie(m.max_jerk, l.j_max)) {
        ++skipped_ties;
        continue;
      }
      const bool expected = m.max_speed <= l.v_max && m.max_acc <= l.a_max && m.max_jerk <= l.j_max;
      ASSERT_EQ(withinLimits(s, l), expected) << "maxima " << m.max_speed << " " << m.max_acc << " " << m.max_jerk
                                              << " limits " << l.v_max << " " << l.a_max << " " << l.j_max;
      (expected ? within : violated)++;
    }
  }
  EXPECT_GT(within, static_cast<int>(test::sampleCount(1500)));
  EXPECT_GT(violated, static_cast<int>(test::sampleCount(10000)));
  EXPECT_LT(skipped_ties, 5);
}

TEST(DerivativeLimits, NearTiesAreDecidedByTheExactMaximum) {
  // Limits within 1e-8 .. 1e-3 relative of the maximum: the closer ones cannot be decided by 6
  // subdivisions, so they exercise the exact fall-back.
  const auto segs = mixedSegments(404, static_cast<int>(test::sampleCount(500)));
  std::mt19937_64 rng(405);
  std::uniform_real_distribution<double> u(-1.0, 1.0), ue(3.0, 8.0);
  for (const auto& s : segs) {
    const SegmentMaxima m = segmentMaxima(s);
    for (int k = 0; k < 3; ++k) {
      DynamicLimits l{1e100, 1e100, 1e100};
      const double rel = (u(rng) < 0 ? -1.0 : 1.0) * std::pow(10.0, -ue(rng));
      const double maxima[3] = {m.max_speed, m.max_acc, m.max_jerk};
      double* lim[3] = {&l.v_max, &l.a_max, &l.j_max};
      *lim[k] = maxima[k] * (1.0 + rel);
      EXPECT_EQ(withinLimits(s, l), rel > 0) << "derivative " << k + 1 << " rel " << rel;
    }
  }
}

TEST(DerivativeLimits, SteerEdgesWithDefaultLimits) {
  // The planner's case: default limits (7, 5, 15) on steer edges of every variant.
  const auto pairs = test::randomPairs(406, test::sampleCount(5000));
  const DynamicLimits l;
  for (const BoundaryVariant v : test::kAllVariants) {
    int feasible = 0;
    for (const auto& q : pairs) {
      const SteerResult r = steer(q.from, q.to, {50.0, 100.0, v});
      const SegmentMaxima m = segmentMaxima(r.segment);
      const bool expected = m.max_speed <= l.v_max && m.max_acc <= l.a_max && m.max_jerk <= l.j_max;
      ASSERT_EQ(withinLimits(r.segment, l), expected);
      feasible += expected ? 1 : 0;
    }
    EXPECT_GE(feasible, static_cast<int>(test::sampleCount(500)) / 50) << test::variantName(v);
  }
}

TEST(DerivativeLimits, TrajectoriesTakeTheMaximumOverSegments) {
  const auto segs = mixedSegments(407, 10);
  const core::PiecewiseTrajectory t(segs);
  const SegmentMaxima m = trajectoryMaxima(t);
  SegmentMaxima expected;
  for (const auto& s : segs) {
    const SegmentMaxima k = segmentMaxima(s);
    expected.max_speed = std::max(expected.max_speed, k.max_speed);
    expected.max_acc = std::max(expected.max_acc, k.max_acc);
    expected.max_jerk = std::max(expected.max_jerk, k.max_jerk);
  }
  EXPECT_EQ(m.max_speed, expected.max_speed);
  EXPECT_EQ(m.max_acc, expected.max_acc);
  EXPECT_EQ(m.max_jerk, expected.max_jerk);
  DynamicLimits l{m.max_speed * 1.01, m.max_acc * 1.01, m.max_jerk * 1.01};
  EXPECT_TRUE(withinLimits(t, l));
  l.a_max = m.max_acc * 0.99;
  EXPECT_FALSE(withinLimits(t, l));
  EXPECT_TRUE(withinLimits(core::PiecewiseTrajectory(), l));
}

TEST(DerivativeLimits, KnownCases) {
  // Constant jerk j from rest for T: |a| max = |j| T, |v| max = |j| T^2 / 2, |j| = |j|.
  const core::PolySegment s = constantJerkSegment(KinoState(), Eigen::Vector3d(3.0, -4.0, 0.0), 2.0);
  EXPECT_NEAR(maxDerivativeNorm(s, 3), 5.0, 1e-14);
  EXPECT_NEAR(maxDerivativeNorm(s, 2), 10.0, 1e-13);
  EXPECT_NEAR(maxDerivativeNorm(s, 1), 10.0, 1e-13);
  // A maximum strictly inside: v(t) = (1 - (t-1)^2, 0, 0) on [0, 2] has max 1 at t = 1, 0 at the ends.
  core::PolySegment hump;
  hump.duration = 2.0;
  hump.coeffs(0, 2) = 1.0;         // p = t^2 - t^3 / 3 -> v = 2t - t^2
  hump.coeffs(0, 3) = -1.0 / 3.0;  // |v| max at t = 1: 1
  EXPECT_NEAR(maxDerivativeNorm(hump, 1), 1.0, 1e-15);
  EXPECT_TRUE(withinLimits(hump, {1.0 + 1e-12, 10, 10}));
  EXPECT_FALSE(withinLimits(hump, {1.0 - 1e-12, 10, 10}));
  // A zero-duration segment: the state itself.
  core::PolySegment point = s;
  point.duration = 0.0;
  EXPECT_EQ(maxDerivativeNorm(point, 2), 0.0);
  EXPECT_EQ(maxDerivativeNorm(point, 3), 5.0);
}

TEST(DerivativeLimits, BadInputIsRejected) {
  const core::PolySegment s = constantJerkSegment(KinoState(), Eigen::Vector3d(1, 2, 3), 1.0);
  EXPECT_THROW(maxDerivativeNorm(s, 0), std::invalid_argument);
  EXPECT_THROW(maxDerivativeNorm(s, 4), std::invalid_argument);
  EXPECT_THROW(withinLimits(s, {-1.0, 5.0, 15.0}), std::invalid_argument);
  EXPECT_THROW(withinLimits(s, {7.0, std::numeric_limits<double>::quiet_NaN(), 15.0}), std::invalid_argument);
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_TRUE(withinLimits(s, {inf, inf, inf}));  // +inf disables a limit
  EXPECT_FALSE(withinLimits(s, {inf, inf, 1.0}));
  core::PolySegment neg = s;
  neg.duration = -1.0;
  EXPECT_THROW(withinLimits(neg, DynamicLimits()), std::invalid_argument);
  EXPECT_THROW(maxDerivativeNorm(neg, 1), std::invalid_argument);
  core::PolySegment nan = s;
  nan.coeffs(2, 4) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(withinLimits(nan, {inf, inf, inf}));
  EXPECT_TRUE(std::isnan(maxDerivativeNorm(nan, 1)));
}

}  // namespace
}  // namespace ompl_kino_ro::dynamics
