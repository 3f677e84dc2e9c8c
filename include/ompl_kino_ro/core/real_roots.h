#pragma once
// Real roots of a polynomial of degree <= 7 inside an interval.
//
// Method: closed forms for degree <= 2; above, the interval is first narrowed to Lagrange-type
// bounds on the roots (of p, of p(-t) and of the reversed polynomial, so tiny and huge roots are
// treated alike), then roots are isolated recursively by the roots of the derivative (between
// two consecutive critical points a polynomial is monotone, so each such piece holds at most one
// simple root), each found by Halley's method safeguarded by its bracket (split at the geometric
// mean when the bracket spans orders of magnitude). As robust as a Sturm sequence for the simple
// roots we need (the minimiser of J(T), extrema of |v|^2 ...), accurate to the root's condition
// number (~1e-15 relative for well-separated roots, at any scale), allocation-free. A root of even
// multiplicity (no sign change) is reported only when it coincides with a critical point where
// |p| is at rounding level; inside a cluster of nearly equal roots the count is what the double
// coefficients determine, every returned root being an exact root of a nearby polynomial.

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

/// Bounds on the positive real roots of p: every positive root r has lower <= r <= upper.
/// Lagrange-type bounds on p and on its reversal t^d p(1/t), each within a small factor (<= ~6)
/// of the extreme positive root. upper == 0: p has no positive root (Descartes' rule of signs);
/// lower == 0 when p(0) == 0. For p of degree 0 both are 0.
struct RootBounds {
  double lower = 0.0;
  double upper = 0.0;
};
RootBounds positiveRootBounds(const Polynomial& p);

/// A root of p in (a, b), given that p(a) and p(b) are nonzero and of opposite signs: Newton's
/// method safeguarded by the bracket, to ~2 eps relative. Throws std::invalid_argument if there is
/// no such sign change (or a >= b).
double rootInBracket(const Polynomial& p, double a, double b);
/// The same with the signs of p(a) and p(b) already known (fa, fb: p(a), p(b) or any values of
/// the same signs), which saves two evaluations on hot paths.
double rootInBracket(const Polynomial& p, double a, double b, double fa, double fb);

/// Certificate that `root` (a root of p, e.g. from rootInBracket) is the only real root of p in
/// [lo, hi]: true if p provably has no root in [lo, hi] farther than relative_tolerance |root|
/// from `root`. Method: p(t) = (t - root) q(t) + p(root); q's Bernstein coefficients on [lo, hi]
/// all of one sign bound |q| from below there, with margins for every rounding error, so p can
/// vanish only where |t - root| <= (|p(root)| + its rounding bound) / min |q|. That radius is at
/// least the root's own rounding uncertainty (~eps sum|c_i||root|^i / |p'(root)|), so an
/// ill-conditioned root needs a looser tolerance. False means undecided (another root, a
/// near-multiple root, q too close to zero on the interval, or the tolerance too tight), not
/// that another root exists.
bool isOnlyRootIn(const Polynomial& p, double root, double lo, double hi, double relative_tolerance = 1e-12);

}  // namespace ompl_kino_ro::core
