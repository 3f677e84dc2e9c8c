// core::PolySegment / PiecewiseTrajectory: derivatives, locate, arc length against straight lines
// of known length, the exact jerk integral against Gauss-Legendre quadrature, subSegment, sampling.
#include "ompl_kino_ro/core/piecewise_trajectory.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

namespace ompl_kino_ro::core {
namespace {

PolySegment randomSegment(std::mt19937_64& rng, double duration) {
  std::uniform_real_distribution<double> u(-2.0, 2.0);
  PolySegment s;
  s.duration = duration;
  for (int k = 0; k < 3; ++k)
    for (int i = 0; i < 6; ++i) s.coeffs(k, i) = u(rng);
  return s;
}

// Composite 5-point Gauss-Legendre on [0, T] (exact for degree <= 9 per cell): nodes and weights
// from the Legendre polynomial P5 roots, 0 and ±sqrt(5 ∓ 2 sqrt(10/7)) / 3.
template <class F>
double gaussLegendre(const F& f, double T, int cells) {
  const double a = std::sqrt(5.0 - 2.0 * std::sqrt(10.0 / 7.0)) / 3.0;
  const double b = std::sqrt(5.0 + 2.0 * std::sqrt(10.0 / 7.0)) / 3.0;
  const double wa = (322.0 + 13.0 * std::sqrt(70.0)) / 900.0, wb = (322.0 - 13.0 * std::sqrt(70.0)) / 900.0;
  const double x[5] = {-b, -a, 0.0, a, b}, w[5] = {wb, wa, 128.0 / 225.0, wa, wb};
  double sum = 0.0;
  const double h = T / cells;
  for (int c = 0; c < cells; ++c) {
    const double m = (c + 0.5) * h;
    for (int i = 0; i < 5; ++i) sum += w[i] * f(m + 0.5 * h * x[i]);
  }
  return 0.5 * h * sum;
}

TEST(PolySegment, DerivativesMatchAxisPolynomials) {
  std::mt19937_64 rng(31);
  std::uniform_real_distribution<double> ut(0.0, 2.0);
  for (int trial = 0; trial < 200; ++trial) {
    const PolySegment s = randomSegment(rng, 2.0);
    const double t = ut(rng);
    for (int order = 0; order <= 5; ++order) {
      const Eigen::Vector3d d = s.derivative(order, t);
      for (int k = 0; k < 3; ++k) {
        Polynomial p = s.axis(k);
        for (int o = 0; o < order; ++o) p = p.derivative();
        EXPECT_NEAR(d[k], p(t), 1e-11);
        EXPECT_NEAR(d[k], s.axis(k, order)(t), 1e-11);
      }
    }
    EXPECT_EQ(s.position(t), s.derivative(0, t));
    EXPECT_EQ(s.velocity(t), s.derivative(1, t));
    EXPECT_EQ(s.acceleration(t), s.derivative(2, t));
    EXPECT_EQ(s.jerk(t), s.derivative(3, t));
    EXPECT_EQ(s.snap(t), s.derivative(4, t));
  }
}

TEST(PolySegment, JerkIntegralMatchesQuadrature) {
  std::mt19937_64 rng(32);
  std::uniform_real_distribution<double> uT(0.01, 20.0);
  for (int trial = 0; trial < 500; ++trial) {
    const PolySegment s = randomSegment(rng, uT(rng));
    const double q = gaussLegendre([&](double t) { return s.jerk(t).squaredNorm(); }, s.duration, 4);
    EXPECT_NEAR(s.jerkIntegral(), q, 1e-11 * q);
  }
}

TEST(PolySegment, SubSegmentIsTheSameCurve) {
  std::mt19937_64 rng(33);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int trial = 0; trial < 300; ++trial) {
    const PolySegment s = randomSegment(rng, 3.0);
    double t0 = 3.0 * u(rng), t1 = 3.0 * u(rng);
    if (t0 > t1) std::swap(t0, t1);
    const PolySegment sub = s.subSegment(t0, t1);
    EXPECT_DOUBLE_EQ(sub.duration, t1 - t0);
    for (int k = 0; k < 5; ++k) {
      const double tau = (t1 - t0) * k / 4.0;
      for (int order = 0; order <= 5; ++order) {
        const Eigen::Vector3d a = sub.derivative(order, tau), b = s.derivative(order, t0 + tau);
        EXPECT_LE((a - b).norm(), 1e-10 * (1.0 + b.norm())) << "order " << order;
      }
    }
  }
}

TEST(PolySegment, IsFinite) {
  PolySegment s;
  EXPECT_FALSE(s.isFinite());  // zero duration
  s.duration = 1.0;
  EXPECT_TRUE(s.isFinite());
  s.coeffs(1, 3) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(s.isFinite());
  s.coeffs(1, 3) = 0.0;
  s.duration = std::numeric_limits<double>::infinity();
  EXPECT_FALSE(s.isFinite());
  s.duration = -1.0;
  EXPECT_FALSE(s.isFinite());
}

PiecewiseTrajectory threeSegments() {
  std::mt19937_64 rng(34);
  return PiecewiseTrajectory({randomSegment(rng, 1.0), randomSegment(rng, 2.0), randomSegment(rng, 0.5)});
}

TEST(PiecewiseTrajectory, LocateAndStartTimes) {
  const PiecewiseTrajectory tr = threeSegments();
  EXPECT_EQ(tr.size(), 3u);
  EXPECT_DOUBLE_EQ(tr.duration(), 3.5);
  EXPECT_DOUBLE_EQ(tr.segmentStartTime(0), 0.0);
  EXPECT_DOUBLE_EQ(tr.segmentStartTime(1), 1.0);
  EXPECT_DOUBLE_EQ(tr.segmentStartTime(2), 3.0);
  EXPECT_DOUBLE_EQ(tr.segmentStartTime(3), 3.5);
  const auto check = [&](double t, std::size_t i, double lt) {
    const auto [ii, tt] = tr.locate(t);
    EXPECT_EQ(ii, i) << "t = " << t;
    EXPECT_NEAR(tt, lt, 1e-15) << "t = " << t;
  };
  check(0.0, 0, 0.0);
  check(0.25, 0, 0.25);
  check(1.0, 0, 1.0);  // a junction belongs to the segment that ends there
  check(1.5, 1, 0.5);
  check(3.2, 2, 0.2);
  check(3.5, 2, 0.5);
  check(10.0, 2, 0.5);  // clamped
  check(-1.0, 0, 0.0);  // clamped
  check(std::numeric_limits<double>::quiet_NaN(), 0, 0.0);
  EXPECT_THROW(PiecewiseTrajectory().locate(0.0), std::logic_error);
  // Global evaluation equals the segment's local evaluation.
  EXPECT_EQ(tr.position(1.5), tr.segments()[1].position(0.5));
  EXPECT_EQ(tr.velocity(3.2), tr.segments()[2].velocity(3.2 - 3.0));
  EXPECT_EQ(tr.acceleration(0.3), tr.segments()[0].acceleration(0.3));
  EXPECT_EQ(tr.jerk(2.9), tr.segments()[1].jerk(2.9 - 1.0));
}

TEST(PiecewiseTrajectory, AppendAndEmpty) {
  PiecewiseTrajectory a;
  EXPECT_TRUE(a.empty());
  EXPECT_EQ(a.duration(), 0.0);
  const PiecewiseTrajectory b = threeSegments();
  a.append(b.segments()[0]);
  a.append(b);
  EXPECT_EQ(a.size(), 4u);
  EXPECT_DOUBLE_EQ(a.duration(), 4.5);
}

// A straight line p(t) = p0 + u s(t) with scalar quintic s: |v| = |s'|, so the length is the
// total variation of s, known in closed form from its turning points.
PolySegment lineSegment(const Eigen::Vector3d& p0, const Eigen::Vector3d& u, const Polynomial& s, double T) {
  PolySegment seg;
  seg.duration = T;
  for (int i = 0; i < 6; ++i) seg.coeffs.col(i) = u * s.coefficient(i);
  seg.coeffs.col(0) += p0;
  return seg;
}

TEST(PiecewiseTrajectory, LengthOfStraightLines) {
  const Eigen::Vector3d u = Eigen::Vector3d(1.0, -2.0, 0.5).normalized();
  // Monotone s(t) = 3t + t^3 on [0, 2]: length s(2) - s(0) = 14.
  const PolySegment mono = lineSegment({1, 2, 3}, u, Polynomial({0, 3, 0, 1}), 2.0);
  EXPECT_NEAR(PiecewiseTrajectory({mono}).length(), 14.0, 1e-9 * 14.0);
  // Reversal: s(t) = 3t - t^2 on [0, 3] turns at t = 1.5 (s = 2.25): length 2.25 + 2.25 = 4.5.
  const PolySegment rev = lineSegment({0, 0, 0}, u, Polynomial({0, 3, -1}), 3.0);
  EXPECT_NEAR(PiecewiseTrajectory({rev}).length(), 4.5, 1e-9 * 4.5);
  // A quintic with two turning points, s(t) = t^3 (t - 1)(t - 2) on [0, 2.5]: the length is the
  // sum of |s(t_k+1) - s(t_k)| between its turning points, located by plain bisection on the
  // sign changes of s' over a fine grid (not with the library's root finder).
  const Polynomial s5 = Polynomial({0, 2, -3, 1}) * Polynomial({0, 0, 1});
  double expected = 0.0;
  {
    const Polynomial ds = s5.derivative();
    double prev_s = s5(0.0);
    const int n = 20000;
    for (int k = 1; k <= n; ++k) {
      const double a = 2.5 * (k - 1) / n, b = 2.5 * k / n;
      if ((ds(a) < 0) != (ds(b) < 0)) {
        double lo = a, hi = b;
        for (int it = 0; it < 200; ++it) {
          const double m = 0.5 * (lo + hi);
          ((ds(m) < 0) == (ds(lo) < 0) ? lo : hi) = m;
        }
        const double tp = 0.5 * (lo + hi);
        expected += std::abs(s5(tp) - prev_s);
        prev_s = s5(tp);
      }
    }
    expected += std::abs(s5(2.5) - prev_s);
  }
  const PolySegment wig = lineSegment({-1, 4, 2}, u, s5, 2.5);
  EXPECT_NEAR(PiecewiseTrajectory({wig}).length(), expected, 1e-9 * expected);
  // Several segments add up; zero-length (constant) segment contributes 0.
  PolySegment still;
  still.duration = 1.0;
  still.coeffs.col(0) = Eigen::Vector3d(5, 5, 5);
  EXPECT_NEAR(PiecewiseTrajectory({mono, still, rev, wig}).length(), 14.0 + 4.5 + expected, 1e-9 * (18.5 + expected));
  EXPECT_EQ(PiecewiseTrajectory().length(), 0.0);
}

TEST(PiecewiseTrajectory, JerkIntegralSumsSegments) {
  const PiecewiseTrajectory tr = threeSegments();
  double q = 0.0;
  for (const auto& s : tr.segments())
    q += gaussLegendre([&](double t) { return s.jerk(t).squaredNorm(); }, s.duration, 3);
  EXPECT_NEAR(tr.jerkIntegral(), q, 1e-11 * q);
}

TEST(PiecewiseTrajectory, SamplePositions) {
  const PiecewiseTrajectory tr = threeSegments();
  const auto pts = tr.samplePositions(0.25);  // 3.5 / 0.25 = 14 steps exactly: 15 points
  ASSERT_EQ(pts.size(), 15u);
  EXPECT_EQ(pts.front(), tr.position(0.0));
  EXPECT_EQ(pts.back(), tr.position(3.5));
  EXPECT_EQ(pts[6], tr.position(1.5));
  const auto pts2 = tr.samplePositions(0.3);  // 0, 0.3, ..., 3.3, then 3.5
  ASSERT_EQ(pts2.size(), 13u);
  EXPECT_EQ(pts2.back(), tr.position(3.5));
  EXPECT_THROW(tr.samplePositions(0.0), std::invalid_argument);
  EXPECT_THROW(tr.samplePositions(-1.0), std::invalid_argument);
}

}  // namespace
}  // namespace ompl_kino_ro::core
