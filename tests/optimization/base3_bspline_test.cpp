// Base 3's uniform cubic B-spline: the conversion to our piecewise polynomials against an
// independent Cox-de Boor evaluation (recursive basis functions on the knot vector, derivatives as
// lower-degree B-splines of the difference points), the end conditions, and the fit to a
// front-end trajectory.

#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "ompl_kino_ro/dynamics/bvp_steer.h"
#include "optimization/uniform_bspline.h"
#include "random_problems.h"

namespace {

using namespace ompl_kino_ro;
using optimization::detail::UniformBspline;

// --- The oracle: a general B-spline of degree k on a knot vector (no uniform-case formulas). ---

// N_{i,k}(t) by the Cox-de Boor recursion. Degree-0 functions are 1 on [u_i, u_{i+1}), except at
// the domain's right end, which belongs to the span `last` (the one ending there) alone.
double basis(const std::vector<double>& u, int i, int k, double t, int last) {
  const auto at = [&](int j) { return u[static_cast<std::size_t>(j)]; };
  if (k == 0) return t == at(last + 1) ? (i == last ? 1.0 : 0.0) : (at(i) <= t && t < at(i + 1) ? 1.0 : 0.0);
  const double a = at(i + k) - at(i), b = at(i + k + 1) - at(i + 1);
  double r = 0.0;
  if (a > 0.0) r += (t - at(i)) / a * basis(u, i, k - 1, t, last);
  if (b > 0.0) r += (at(i + k + 1) - t) / b * basis(u, i + 1, k - 1, t, last);
  return r;
}

Eigen::Vector3d evaluate(const std::vector<Eigen::Vector3d>& q, const std::vector<double>& u, int k, double t) {
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  const int last = static_cast<int>(q.size()) - 1;  // domain [u_k, u_n], n = q.size()
  for (std::size_t i = 0; i < q.size(); ++i) p += basis(u, static_cast<int>(i), k, t, last) * q[i];
  return p;
}

// Derivative of a degree-k B-spline: degree k - 1 on the inner knots with points
// k (Q_{i+1} - Q_i) / (u_{i+k+1} - u_{i+1}).
void differentiate(std::vector<Eigen::Vector3d>& q, std::vector<double>& u, int& k) {
  std::vector<Eigen::Vector3d> d;
  for (std::size_t i = 0; i + 1 < q.size(); ++i)
    d.push_back(k * (q[i + 1] - q[i]) / (u[i + static_cast<std::size_t>(k) + 1] - u[i + 1]));
  q = d;
  u = std::vector<double>(u.begin() + 1, u.end() - 1);
  --k;
}

// Position, velocity and acceleration of the uniform spline at global time t by the oracle; the
// domain [u_3, u_N] is [0, M dt].
std::array<Eigen::Vector3d, 3> oracle(const UniformBspline& b, double t) {
  std::vector<Eigen::Vector3d> q = b.control_points;
  std::vector<double> u;
  for (std::size_t j = 0; j < q.size() + 4; ++j) u.push_back((static_cast<double>(j) - 3.0) * b.knot_span_s);
  int k = 3;
  std::array<Eigen::Vector3d, 3> out;
  for (int order = 0; order < 3; ++order) {
    out[static_cast<std::size_t>(order)] = evaluate(q, u, k, t);
    differentiate(q, u, k);
  }
  return out;
}

UniformBspline randomSpline(std::mt19937& rng, int points) {
  UniformBspline b;
  b.knot_span_s = std::uniform_real_distribution<double>(0.05, 0.5)(rng);
  for (int i = 0; i < points; ++i) b.control_points.push_back(okr_test::uniformVector(rng, -5, 5));
  return b;
}

TEST(Base3Bspline, ConversionMatchesCoxDeBoorEvaluation) {
  std::mt19937 rng(5);
  for (int trial = 0; trial < 20; ++trial) {
    const UniformBspline b = randomSpline(rng, 7 + trial);
    const core::PiecewiseTrajectory t = optimization::detail::toPiecewiseTrajectory(b);
    ASSERT_EQ(static_cast<int>(t.size()), b.spans());
    ASSERT_NEAR(t.duration(), b.duration(), 1e-12);
    for (const auto& s : t.segments()) {
      EXPECT_EQ(s.coeffs.col(4).norm(), 0.0);  // degree 3 in the quintic layout
      EXPECT_EQ(s.coeffs.col(5).norm(), 0.0);
    }
    std::uniform_real_distribution<double> when(0.0, b.duration());
    std::vector<double> times = {0.0, b.knot_span_s, b.duration()};
    for (int i = 0; i < 40; ++i) times.push_back(when(rng));
    for (double time : times) {
      const auto ref = oracle(b, time);
      const double dt = b.knot_span_s;
      // Differences relative to the natural scale of each derivative (|Q| <= 5 m).
      EXPECT_LT((t.position(time) - ref[0]).norm(), 1e-9) << "t = " << time;
      EXPECT_LT((t.velocity(time) - ref[1]).norm() * dt, 1e-9) << "t = " << time;
      EXPECT_LT((t.acceleration(time) - ref[2]).norm() * dt * dt, 1e-9) << "t = " << time;
    }
  }
}

TEST(Base3Bspline, ConvertedSplineIsC2AcrossSpans) {
  std::mt19937 rng(6);
  const UniformBspline b = randomSpline(rng, 15);
  const auto segs = optimization::detail::toPiecewiseTrajectory(b).segments();
  for (std::size_t k = 0; k + 1 < segs.size(); ++k) {
    const auto a = dynamics::stateAt(segs[k], segs[k].duration), c = dynamics::stateAt(segs[k + 1], 0.0);
    EXPECT_LT((a.p - c.p).norm(), 1e-9);
    EXPECT_LT((a.v - c.v).norm(), 1e-8);
    EXPECT_LT((a.a - c.a).norm(), 1e-6);
  }
}

TEST(Base3Bspline, EndControlPointsGiveTheEndStates) {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 20; ++trial) {
    UniformBspline b = randomSpline(rng, 9);
    const dynamics::KinoState s = okr_test::randomState(rng), e = okr_test::randomState(rng);
    optimization::detail::imposeEndStates(b, s, e);
    const auto segs = optimization::detail::toPiecewiseTrajectory(b).segments();
    const auto a = dynamics::stateAt(segs.front(), 0.0), z = dynamics::stateAt(segs.back(), segs.back().duration);
    EXPECT_LT((a.p - s.p).norm(), 1e-9);
    EXPECT_LT((a.v - s.v).norm(), 1e-9);
    EXPECT_LT((a.a - s.a).norm(), 1e-8);
    EXPECT_LT((z.p - e.p).norm(), 1e-9);
    EXPECT_LT((z.v - e.v).norm(), 1e-9);
    EXPECT_LT((z.a - e.a).norm(), 1e-8);
    // Imposing again changes nothing.
    EXPECT_EQ(optimization::detail::imposeEndStates(b, s, e), 0.0);
  }
}

TEST(Base3Bspline, FitFollowsTheFrontEnd) {
  // A smooth two-segment trajectory with moving ends: the fitted spline keeps its end states and
  // stays close to it (a cubic spline with ~14 cm spans reproduces a quintic to well under 1 cm).
  const dynamics::KinoState a(Eigen::Vector3d(0, 0, 1), Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(0, 0.5, 0));
  const dynamics::KinoState m(Eigen::Vector3d(4, 2, 1.5), Eigen::Vector3d(2, 1, 0), Eigen::Vector3d::Zero());
  const dynamics::KinoState z(Eigen::Vector3d(8, 1, 1), Eigen::Vector3d(0.5, -0.5, 0), Eigen::Vector3d(0, 0, -0.3));
  const core::PiecewiseTrajectory in({dynamics::steer(a, m).segment, dynamics::steer(m, z).segment});
  const int spans = 40;
  const UniformBspline b = optimization::detail::fitUniformBspline(in, spans);
  ASSERT_EQ(b.spans(), spans);
  const core::PiecewiseTrajectory out = optimization::detail::toPiecewiseTrajectory(b);
  EXPECT_NEAR(out.duration(), in.duration(), 1e-9);
  const auto s0 = dynamics::stateAt(out.segments().front(), 0.0);
  const auto s1 = dynamics::stateAt(out.segments().back(), out.segments().back().duration);
  EXPECT_LT((s0.p - a.p).norm() + (s0.v - a.v).norm() + (s0.a - a.a).norm(), 1e-9);
  EXPECT_LT((s1.p - z.p).norm() + (s1.v - z.v).norm() + (s1.a - z.a).norm(), 1e-9);
  double dev = 0.0;
  for (double t = 0.0; t <= in.duration(); t += 1e-3) dev = std::max(dev, (out.position(t) - in.position(t)).norm());
  EXPECT_LT(dev, 1e-2);
  EXPECT_THROW(optimization::detail::fitUniformBspline(in, 3), std::invalid_argument);
  EXPECT_THROW(optimization::detail::fitUniformBspline(core::PiecewiseTrajectory(), 8), std::invalid_argument);
}

}  // namespace
