#include "ompl_kino_ro/core/real_roots.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ompl_kino_ro::core {
namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();

// Rounding-level magnitude of p(t): sum |c_i| |t|^i.
double evaluationScale(const Polynomial& p, double t) {
  const int d = p.degree();
  double s = std::abs(p.coefficient(d));
  const double at = std::abs(t);
  for (int i = d - 1; i >= 0; --i) s = s * at + std::abs(p.coefficient(i));
  return s;
}

// The single root of p in (a, b), where p is monotone and p(a), p(b) have opposite signs.
// Safeguarded Newton: a Newton step that leaves the bracket is replaced by bisection.
double monotoneRoot(const Polynomial& p, double a, double b, double fa) {
  double x = 0.5 * (a + b);
  for (int it = 0; it < 200; ++it) {
    double f, df;
    p.evaluateWithDerivative(x, f, df);
    if (f == 0.0) return x;
    if ((f < 0.0) == (fa < 0.0)) {
      a = x;
      fa = f;
    } else {
      b = x;
    }
    double next = (df != 0.0) ? x - f / df : 0.5 * (a + b);
    if (!(next > a && next < b)) next = 0.5 * (a + b);
    const double tol = 2.0 * kEps * std::max(1.0, std::abs(next));
    if (std::abs(next - x) <= tol || (b - a) <= tol) return next;
    x = next;
  }
  return x;
}

void solveQuadratic(double c0, double c1, double c2, double lo, double hi, RootSet& out) {
  const double disc = c1 * c1 - 4.0 * c2 * c0;
  if (disc < 0.0) return;
  const double sq = std::sqrt(disc);
  // Numerically stable pair (no cancellation).
  const double q = -0.5 * (c1 + std::copysign(sq, c1));
  double r1 = q / c2;
  double r2 = (q != 0.0) ? c0 / q : r1;
  if (r1 > r2) std::swap(r1, r2);
  if (r1 > lo && r1 < hi) out.push(r1);
  if (r2 > lo && r2 < hi && r2 != r1) out.push(r2);
}

}  // namespace

RootSet realRootsInInterval(const Polynomial& p, double lo, double hi) {
  RootSet out;
  if (!(lo < hi)) return out;
  const int d = p.degree();
  if (d == 0) return out;
  if (d == 1) {
    const double r = -p.coefficient(0) / p.coefficient(1);
    if (r > lo && r < hi) out.push(r);
    return out;
  }
  if (d == 2) {
    solveQuadratic(p.coefficient(0), p.coefficient(1), p.coefficient(2), lo, hi, out);
    return out;
  }
  // Critical points split (lo, hi) into intervals on which p is monotone.
  const RootSet crit = realRootsInInterval(p.derivative(), lo, hi);
  double a = lo;
  double fa = p(lo);
  for (int k = 0; k <= crit.count; ++k) {
    const bool isCritical = k < crit.count;
    const double b = isCritical ? crit.value[static_cast<std::size_t>(k)] : hi;
    const double fb = p(b);
    if ((fa < 0.0 && fb > 0.0) || (fa > 0.0 && fb < 0.0)) {
      out.push(monotoneRoot(p, a, b, fa));
    } else if (isCritical && std::abs(fb) <= 16.0 * kEps * evaluationScale(p, b)) {
      // A (numerically) multiple root sitting on a critical point.
      if (out.count == 0 || out.value[static_cast<std::size_t>(out.count - 1)] != b) out.push(b);
    }
    a = b;
    fa = fb;
  }
  return out;
}

double cauchyRootBound(const Polynomial& p) {
  const int d = p.degree();
  if (d == 0) return p.coefficient(0) == 0.0 ? std::numeric_limits<double>::infinity() : 0.0;
  double m = 0.0;
  for (int i = 0; i < d; ++i) m = std::max(m, std::abs(p.coefficient(i) / p.coefficient(d)));
  return 1.0 + m;
}

}  // namespace ompl_kino_ro::core
