#pragma once
// Real roots of a polynomial of degree <= 7 inside an interval.
//
// Method: closed forms for degree <= 2; above, recursive isolation by the roots of the derivative
// (between two consecutive critical points a polynomial is monotone, so each such interval holds
// at most one simple root, found by safeguarded Newton/bisection). This is as robust as a Sturm
// sequence for the simple roots we need (the minimizer of J(T), extrema of |v|^2 ...), exact to
// ~1e-14 relative, and allocation-free. A root of even multiplicity (no sign change) is reported
// only when it coincides with a critical point where |p| is at rounding level.

#include "ompl_kino_ro/core/polynomial.h"

namespace ompl_kino_ro::core {

/// Up to 7 roots in ascending order.
struct RootSet {
  std::array<double, Polynomial::kMaxDegree> value{};
  int count = 0;
  void push(double r) { value[static_cast<std::size_t>(count++)] = r; }
  const double* begin() const { return value.data(); }
  const double* end() const { return value.data() + count; }
};

/// Real roots of p in the open interval (lo, hi), ascending. lo < hi, both finite.
/// The zero polynomial has no isolated roots: the result is empty.
RootSet realRootsInInterval(const Polynomial& p, double lo, double hi);

/// Upper bound on the absolute value of every real root (Cauchy bound); +inf for p == 0.
double cauchyRootBound(const Polynomial& p);

}  // namespace ompl_kino_ro::core
