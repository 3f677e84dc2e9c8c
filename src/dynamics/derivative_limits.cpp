#include "ompl_kino_ro/dynamics/derivative_limits.h"

#include <algorithm>
#include <cmath>

#include "ompl_kino_ro/core/real_roots.h"

namespace ompl_kino_ro::dynamics {
namespace {

constexpr double binomial(int n, int k) {
  double r = 1.0;
  for (int i = 1; i <= k; ++i) r = r * (n - k + i) / i;
  return r;
}

// Coefficients (ascending, in local time) of derivative `order` of each axis: degree 5 - order.
Eigen::Matrix<double, 3, 6> derivativeCoefficients(const core::PolySegment& s, int order) {
  Eigen::Matrix<double, 3, 6> d = Eigen::Matrix<double, 3, 6>::Zero();
  for (int i = order; i <= 5; ++i) {
    double f = 1.0;
    for (int k = 0; k < order; ++k) f *= (i - k);
    d.col(i - order) = s.coeffs.col(i) * f;
  }
  return d;
}

// Upper bound on max |q(t)| over [0, T] for the 3-D polynomial q of degree n: the curve lies in
// the convex hull of its Bernstein control points, so max_j |β_j| bounds it.
double bernsteinBound(const Eigen::Matrix<double, 3, 6>& q, int n, double T) {
  Eigen::Matrix<double, 3, 6> b;
  double Ti = 1.0;
  for (int i = 0; i <= n; ++i, Ti *= T) b.col(i) = q.col(i) * Ti;  // power basis on u = t/T
  double best = 0.0;
  for (int j = 0; j <= n; ++j) {
    Eigen::Vector3d beta = Eigen::Vector3d::Zero();
    for (int i = 0; i <= j; ++i) beta += b.col(i) * (binomial(j, i) / binomial(n, i));
    best = std::max(best, beta.squaredNorm());
  }
  return std::sqrt(best);
}

Eigen::Vector3d evaluate(const Eigen::Matrix<double, 3, 6>& q, int n, double t) {
  Eigen::Vector3d r = q.col(n);
  for (int i = n - 1; i >= 0; --i) r = r * t + q.col(i);
  return r;
}

// Exact max |q(t)| on [0, T]: endpoints and the roots of d/dt |q|² / 2 = q·q'.
double exactMaxNorm(const Eigen::Matrix<double, 3, 6>& q, int n, double T) {
  core::Polynomial dot;
  for (int k = 0; k < 3; ++k) {
    core::Polynomial qk, dk;
    for (int i = 0; i <= n; ++i) qk.setCoefficient(i, q(k, i));
    for (int i = 1; i <= n; ++i) dk.setCoefficient(i - 1, i * q(k, i));
    dot = dot + qk * dk;  // degree 2n - 1 <= 7
  }
  double best = std::max(evaluate(q, n, 0.0).squaredNorm(), evaluate(q, n, T).squaredNorm());
  for (const double t : core::realRootsInInterval(dot, 0.0, T)) best = std::max(best, evaluate(q, n, t).squaredNorm());
  return std::sqrt(best);
}

bool derivativeWithin(const core::PolySegment& s, int order, double limit) {
  const int n = 5 - order;
  const auto q = derivativeCoefficients(s, order);
  if (bernsteinBound(q, n, s.duration) <= limit) return true;
  const double l2 = limit * limit;
  if (evaluate(q, n, 0.0).squaredNorm() > l2 || evaluate(q, n, s.duration).squaredNorm() > l2 ||
      evaluate(q, n, 0.5 * s.duration).squaredNorm() > l2)
    return false;
  return exactMaxNorm(q, n, s.duration) <= limit;
}

}  // namespace

double maxDerivativeNorm(const core::PolySegment& s, int order) {
  if (order < 1 || order > 3) throw std::invalid_argument("maxDerivativeNorm: order must be 1, 2 or 3");
  return exactMaxNorm(derivativeCoefficients(s, order), 5 - order, s.duration);
}

SegmentMaxima segmentMaxima(const core::PolySegment& s) {
  return {maxDerivativeNorm(s, 1), maxDerivativeNorm(s, 2), maxDerivativeNorm(s, 3)};
}

SegmentMaxima trajectoryMaxima(const core::PiecewiseTrajectory& t) {
  SegmentMaxima m;
  for (const auto& s : t.segments()) {
    const SegmentMaxima k = segmentMaxima(s);
    m.max_speed = std::max(m.max_speed, k.max_speed);
    m.max_acc = std::max(m.max_acc, k.max_acc);
    m.max_jerk = std::max(m.max_jerk, k.max_jerk);
  }
  return m;
}

bool withinLimits(const core::PolySegment& s, const DynamicLimits& limits) {
  // Jerk first: cheapest (degree 3) and the most often violated by short steer edges.
  return derivativeWithin(s, 3, limits.j_max) && derivativeWithin(s, 2, limits.a_max) &&
         derivativeWithin(s, 1, limits.v_max);
}

bool withinLimits(const core::PiecewiseTrajectory& t, const DynamicLimits& limits) {
  for (const auto& s : t.segments())
    if (!withinLimits(s, limits)) return false;
  return true;
}

}  // namespace ompl_kino_ro::dynamics
