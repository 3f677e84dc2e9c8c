#include "ompl_kino_ro/dynamics/derivative_limits.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "ompl_kino_ro/core/real_roots.h"

namespace ompl_kino_ro::dynamics {
namespace {

// Power coefficients (ascending, local time) of derivative `order` of each axis: degree 5 - order.
using Coeffs = Eigen::Matrix<double, 3, 6>;

Coeffs derivativeCoefficients(const core::PolySegment& s, int order) {
  Coeffs d = Coeffs::Zero();
  for (int i = order; i <= 5; ++i) {
    double f = 1.0;
    for (int k = 0; k < order; ++k) f *= (i - k);
    d.col(i - order) = s.coeffs.col(i) * f;
  }
  return d;
}

Eigen::Vector3d evaluate(const Coeffs& q, int n, double t) {
  Eigen::Vector3d r = q.col(n);
  for (int i = n - 1; i >= 0; --i) r = r * t + q.col(i);
  return r;
}

// Exact max |q(t)| on [0, T]: endpoints and the roots of d/dt |q|² / 2 = q·q' (degree 2n - 1).
double exactMaxNorm(const Coeffs& q, int n, double T) {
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

// Power-to-Bernstein weights C(j, i) / C(n, i), n <= 4.
struct BernsteinWeights {
  double w[5][5][5] = {};
  constexpr BernsteinWeights() {
    double binom[5][5] = {};
    for (int m = 0; m < 5; ++m) {
      binom[m][0] = 1.0;
      for (int i = 1; i <= m; ++i) binom[m][i] = binom[m - 1][i - 1] + (i < m ? binom[m - 1][i] : 0.0);
    }
    for (int n = 0; n < 5; ++n)
      for (int j = 0; j <= n; ++j)
        for (int i = 0; i <= j; ++i) w[n][j][i] = binom[j][i] / binom[n][i];
  }
};
constexpr BernsteinWeights kBernstein{};

// Bernstein control points (columns 0..n) of q on [0, T].
Coeffs bernsteinPoints(const Coeffs& q, int n, double T) {
  Coeffs a, b = Coeffs::Zero();
  double Ti = 1.0;
  for (int i = 0; i <= n; ++i, Ti *= T) a.col(i) = q.col(i) * Ti;  // power basis in u = t / T
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= j; ++i) b.col(j) += kBernstein.w[n][j][i] * a.col(i);
  return b;
}

enum class Decision { kWithin, kViolated, kUndecided };

// Is |q| <= limit on the piece with control points b? The curve lies in the convex hull of its
// control points (all within the ball: yes), and the end control points are curve points (one
// outside: no). Otherwise split the piece (de Casteljau) at the parameter of its largest control
// point, clamped to [1/4, 3/4] -- the split point is a curve point, usually near the maximum, so
// a violation is mostly found at the first split -- and decide both halves. After `depth` splits
// the piece is left undecided (its maximum is within ~1e-3 of the limit, or the curve grazes it)
// for the exact check.
Decision decide(const Coeffs& b, int n, double l2, int depth) {
  double hull = 0.0;
  int arg = 0;
  for (int j = 0; j <= n; ++j) {
    const double m = b.col(j).squaredNorm();
    if (m > hull) {
      hull = m;
      arg = j;
    }
  }
  if (hull <= l2) return Decision::kWithin;
  if (b.col(0).squaredNorm() > l2 || b.col(n).squaredNorm() > l2) return Decision::kViolated;
  if (depth == 0) return Decision::kUndecided;
  const double u = std::min(0.75, std::max(0.25, static_cast<double>(arg) / n));
  Coeffs left, right, w = b;
  for (int r = 0; r <= n; ++r) {
    left.col(r) = w.col(0);
    right.col(n - r) = w.col(n - r);
    for (int j = 0; j < n - r; ++j) w.col(j) += u * (w.col(j + 1) - w.col(j));
  }
  if (left.col(n).squaredNorm() > l2) return Decision::kViolated;  // the split point
  const Decision l = decide(left, n, l2, depth - 1);
  if (l == Decision::kViolated) return l;
  const Decision r = decide(right, n, l2, depth - 1);
  if (r != Decision::kWithin) return r;
  return l;
}

void checkSegment(const core::PolySegment& s) {
  if (!(s.duration >= 0.0)) throw std::invalid_argument("derivative limits: segment duration must be >= 0");
}

void checkLimit(double limit) {
  if (!(limit >= 0.0)) throw std::invalid_argument("derivative limits: a limit must be >= 0 (or +inf)");
}

bool derivativeWithin(const core::PolySegment& s, int order, double limit) {
  if (limit == std::numeric_limits<double>::infinity()) return true;
  const int n = 5 - order;
  const Coeffs q = derivativeCoefficients(s, order);
  const Decision d = decide(bernsteinPoints(q, n, s.duration), n, limit * limit, 6);
  if (d != Decision::kUndecided) return d == Decision::kWithin;
  return exactMaxNorm(q, n, s.duration) <= limit;
}

}  // namespace

double maxDerivativeNorm(const core::PolySegment& s, int order) {
  if (order < 1 || order > 3) throw std::invalid_argument("maxDerivativeNorm: order must be 1, 2 or 3");
  checkSegment(s);
  if (!s.coeffs.allFinite()) return std::numeric_limits<double>::quiet_NaN();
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
  checkSegment(s);
  checkLimit(limits.v_max);
  checkLimit(limits.a_max);
  checkLimit(limits.j_max);
  if (!s.coeffs.allFinite()) return false;
  // Acceleration first: on random steer edges (30 m box, |v| <= 7, |a| <= 5) it is the limit
  // violated most often; then jerk, then velocity.
  return derivativeWithin(s, 2, limits.a_max) && derivativeWithin(s, 3, limits.j_max) &&
         derivativeWithin(s, 1, limits.v_max);
}

bool withinLimits(const core::PiecewiseTrajectory& t, const DynamicLimits& limits) {
  for (const auto& s : t.segments())
    if (!withinLimits(s, limits)) return false;
  return true;
}

}  // namespace ompl_kino_ro::dynamics
