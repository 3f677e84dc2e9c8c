#include "ompl_kino_ro/core/real_roots.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <stdexcept>

namespace ompl_kino_ro::core {
namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();
constexpr double kInvK[8] = {0.0, 1.0, 1.0 / 2, 1.0 / 3, 1.0 / 4, 1.0 / 5, 1.0 / 6, 1.0 / 7};

// An upper bound on x^(1/k) (finite x >= 0, inv_k = 1/k), tight within a factor 1.13 for normal
// x, without pow(): the IEEE-754 bit pattern of a normal x read as an integer is an affine
// under-estimate of log2(x) (x = 2^e (1 + f): bits / 2^52 - 1023 = e + f <= e + log2(1 + f),
// short by at most 0.0861). Scaling that estimate by 1/k and decoding it again under-estimates
// x^(1/k) by at most a factor 2^(0.0861/k) <= 1.0615, which the factor 1.0625 covers. For a
// subnormal x (and 0) the bit pattern over-estimates log2(x) (f - 1 >= log2 f on (0, 1]), so the
// result is still an upper bound, only a loose one.
inline double kthRootUpperBound(double x, double inv_k) {
  std::int64_t bits;
  std::memcpy(&bits, &x, sizeof bits);
  constexpr double kOneBits = 4607182418800017408.0;  // bit pattern of 1.0, (1023 << 52)
  const auto root_bits = static_cast<std::int64_t>((static_cast<double>(bits) - kOneBits) * inv_k + kOneBits);
  double y;
  std::memcpy(&y, &root_bits, sizeof y);
  return 1.0625 * y;
}

// Lagrange-type bound on the positive roots of c[0] + ... + c[D] t^D (c[D] != 0): with k the
// number of coefficients of sign opposite to c[D], every t > max_i (k |c_i / c_D|)^(1/(D-i))
// has k |c_i| t^i < |c_D| t^D for each such i, so the leading term outweighs their sum and
// p(t) != 0. Returns 0 if no coefficient has the opposite sign (Descartes: no positive root).
template <int D>
double positiveUpper(const double* c) {
  const bool lead_negative = std::signbit(c[D]);
  const double inv_lead = 1.0 / std::abs(c[D]);
  double m[D];
  int k = 0;
  for (int i = 0; i < D; ++i) {
    const bool opposite = c[i] != 0.0 && std::signbit(c[i]) != lead_negative;
    m[i] = opposite ? std::abs(c[i]) * inv_lead : 0.0;
    k += opposite ? 1 : 0;
  }
  if (k == 0) return 0.0;
  // The bit-pattern bound is valid for every finite m >= 0 (for subnormals and 0 it over-estimates,
  // which keeps it a bound); only inf and NaN ratios need care.
  bool finite = true;
  double u = 0.0;
  for (int i = 0; i < D; ++i) {
    const double x = m[i] * k;
    finite = finite && x <= std::numeric_limits<double>::max();
    u = std::max(u, kthRootUpperBound(x, kInvK[D - i]));
  }
  return finite ? u : std::numeric_limits<double>::infinity();
}

double positiveUpper(const double* c, int d) {
  switch (d) {
    case 1:
      return positiveUpper<1>(c);
    case 2:
      return positiveUpper<2>(c);
    case 3:
      return positiveUpper<3>(c);
    case 4:
      return positiveUpper<4>(c);
    case 5:
      return positiveUpper<5>(c);
    case 6:
      return positiveUpper<6>(c);
    default:
      return positiveUpper<7>(c);
  }
}

// Power-to-Bernstein weights C(j, i) / C(n, i) for degree n <= 6 (i <= j <= n).
struct BernsteinWeights {
  double w[7][7][7] = {};
  constexpr BernsteinWeights() {
    double binom[7][7] = {};
    for (int m = 0; m < 7; ++m) {
      binom[m][0] = 1.0;
      for (int i = 1; i <= m; ++i) binom[m][i] = binom[m - 1][i - 1] + (i < m ? binom[m - 1][i] : 0.0);
    }
    for (int n = 0; n < 7; ++n)
      for (int j = 0; j <= n; ++j)
        for (int i = 0; i <= j; ++i) w[n][j][i] = binom[j][i] / binom[n][i];
  }
};
constexpr BernsteinWeights kBernstein{};

// Horner evaluation, its first two derivatives, and the rounding scale sum |c_i| |t|^i, for a
// fixed degree D (so that the loops unroll).
template <int D>
inline double horner(const double* c, double t) {
  double v = c[D];
  for (int i = D - 1; i >= 0; --i) v = v * t + c[i];
  return v;
}

// p, p' and p''/2 at t in one pass.
template <int D>
inline void hornerWithSlopes(const double* c, double t, double& v, double& s, double& h) {
  v = c[D];
  s = 0.0;
  h = 0.0;
  for (int i = D - 1; i >= 0; --i) {
    h = h * t + s;
    s = s * t + v;
    v = v * t + c[i];
  }
}

template <int D>
inline double evaluationScale(const double* c, double t) {
  const double at = std::abs(t);
  double s = std::abs(c[D]);
  for (int i = D - 1; i >= 0; --i) s = s * at + std::abs(c[i]);
  return s;
}

// Split point of a bracket: the geometric mean when the bracket is one-signed and spans more than
// a factor 4 (so tiny and huge roots converge in a number of steps independent of their scale),
// the arithmetic mean otherwise.
inline double splitPoint(double lo, double hi) {
  if (lo > 0.0 && hi > 4.0 * lo) return std::sqrt(lo * hi);
  if (hi < 0.0 && lo < 4.0 * hi) return -std::sqrt(lo * hi);
  return 0.5 * (lo + hi);
}

// A root of p in (a, b), where p(a) = fa and p(b) have opposite signs, starting at x0 in (a, b).
// Halley's method (cubically convergent; Newton's step when Halley's correction is not
// moderate) safeguarded by the bracket ("rtsafe"): a step that leaves the bracket, or that does
// not at least halve the step before it (the slow phase far from a root of a high-degree
// polynomial), is replaced by a split of the bracket. Stops at relative accuracy ~2 eps. When p is
// monotone on (a, b) the root is the only one there.
template <int D>
double bracketedRoot(const double* c, double a, double b, double fa, double x0) {
  const double orient = (fa < 0.0) ? 1.0 : -1.0;  // orient * p goes from - to +
  double lo = a, hi = b;
  double x = x0;
  double step_old = hi - lo, step = step_old;
  bool last_was_halley = false;
  for (int it = 0; it < 128; ++it) {
    double f, df, h;
    hornerWithSlopes<D>(c, x, f, df, h);
    f *= orient;
    df *= orient;
    h *= orient;
    if (f == 0.0) return x;
    if (f < 0.0)
      lo = x;
    else
      hi = x;
    double next;
    if (df != 0.0) {
      // Halley: dx = f / (p' - f p'' / (2 p')) = f p' / (p'^2 - f p''/2).
      const double df2 = df * df, den = df2 - f * h;
      const bool halley = den >= 0.5 * df2 && den <= 2.0 * df2;
      const double dx = halley ? f * df / den : f / df;
      next = x - dx;
      if (std::abs(dx) <= 2.0 * kEps * std::abs(x)) return next;  // converged
      // Cubic convergence e' ~ K e^3, with K estimated from this and the previous Halley step:
      // when the predicted next correction |dx| (dx/step)^3 is below rounding, x - dx is final.
      if (halley && last_was_halley) {
        const double r = dx / step;
        if (std::abs(dx * r * r * r) <= 2.0 * kEps * std::abs(x) && next > lo && next < hi) return next;
      }
      last_was_halley = halley;
      if (!(next > lo && next < hi && std::abs(2.0 * dx) <= std::abs(step_old))) {
        next = splitPoint(lo, hi);
        last_was_halley = false;
      }
    } else {
      next = splitPoint(lo, hi);
      last_was_halley = false;
    }
    step_old = step;
    step = next - x;
    if (hi - lo <= 4.0 * kEps * std::max(std::abs(lo), std::abs(hi))) return next;
    x = next;
  }
  return x;
}

void solveLinear(const double* c, double lo, double hi, RootSet& out) {
  const double r = -c[0] / c[1];
  if (r > lo && r < hi) out.push(r);
}

void solveQuadratic(const double* c, double lo, double hi, RootSet& out) {
  const double c0 = c[0], c1 = c[1], c2 = c[2];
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

template <int D>
void isolate(const double* c, double lo, double hi, RootSet& out);

// Roots of p (degree D, leading coefficient != 0) in (lo, hi).
template <int D>
void rootsOfDegree(const double* c, double lo, double hi, RootSet& out) {
  if constexpr (D == 1) {
    solveLinear(c, lo, hi, out);
  } else if constexpr (D == 2) {
    solveQuadratic(c, lo, hi, out);
  } else {
    isolate<D>(c, lo, hi, out);
  }
}

// Degree D >= 3: between consecutive critical points (the roots of p') p is monotone, so each
// such piece holds at most one simple root, found by bracketedRoot. A root of even multiplicity
// (no sign change) is reported when it sits on a critical point where |p| is at rounding level.
template <int D>
void isolate(const double* c, double lo, double hi, RootSet& out) {
  double dc[D];
  for (int i = 1; i <= D; ++i) dc[i - 1] = i * c[i];
  RootSet crit;
  rootsOfDegree<D - 1>(dc, lo, hi, crit);
  double a = lo;
  double fa = horner<D>(c, lo);
  for (int k = 0; k <= crit.count; ++k) {
    const bool is_critical = k < crit.count;
    const double b = is_critical ? crit.value[static_cast<std::size_t>(k)] : hi;
    const double fb = horner<D>(c, b);
    if ((fa < 0.0 && fb > 0.0) || (fa > 0.0 && fb < 0.0)) {
      out.push(bracketedRoot<D>(c, a, b, fa, splitPoint(a, b)));
    } else if (is_critical && std::abs(fb) <= 16.0 * kEps * evaluationScale<D>(c, b)) {
      if (out.count == 0 || out.value[static_cast<std::size_t>(out.count - 1)] != b) out.push(b);
    }
    a = b;
    fa = fb;
  }
}

// Narrows (lo, hi) to the root bounds of p (degree d >= 1, c[0] != 0, c[d] != 0); p has no root
// on the parts cut off. Bounds on the positive roots of p(t) and of t^d p(1/t) (the reversed
// coefficients, whose roots are 1/r) give an upper and a lower bound; p(-t) gives the negative
// side. Returns false if no root can lie in the interval.
bool clampToRootBounds(const double* c, int d, double& lo, double& hi) {
  double flip[Polynomial::kMaxDegree + 1] = {}, rev[Polynomial::kMaxDegree + 1] = {};
  if (lo >= 0.0) {
    const double up = positiveUpper(c, d);
    if (up == 0.0) return false;
    for (int i = 0; i <= d; ++i) rev[i] = c[d - i];
    lo = std::max(lo, (1.0 - 4.0 * kEps) / positiveUpper(rev, d));
    hi = std::min(hi, (1.0 + 4.0 * kEps) * up);
  } else if (hi <= 0.0) {
    for (int i = 0; i <= d; ++i) flip[i] = (i % 2) ? -c[i] : c[i];
    const double up = positiveUpper(flip, d);
    if (up == 0.0) return false;
    for (int i = 0; i <= d; ++i) rev[i] = flip[d - i];
    hi = std::min(hi, -(1.0 - 4.0 * kEps) / positiveUpper(rev, d));
    lo = std::max(lo, -(1.0 + 4.0 * kEps) * up);
  } else {
    for (int i = 0; i <= d; ++i) flip[i] = (i % 2) ? -c[i] : c[i];
    lo = std::max(lo, -(1.0 + 4.0 * kEps) * positiveUpper(flip, d));
    hi = std::min(hi, (1.0 + 4.0 * kEps) * positiveUpper(c, d));
  }
  return lo < hi;
}

void rootsDispatch(const double* c, int d, double lo, double hi, RootSet& out) {
  switch (d) {
    case 1:
      rootsOfDegree<1>(c, lo, hi, out);
      break;
    case 2:
      rootsOfDegree<2>(c, lo, hi, out);
      break;
    case 3:
      rootsOfDegree<3>(c, lo, hi, out);
      break;
    case 4:
      rootsOfDegree<4>(c, lo, hi, out);
      break;
    case 5:
      rootsOfDegree<5>(c, lo, hi, out);
      break;
    case 6:
      rootsOfDegree<6>(c, lo, hi, out);
      break;
    case 7:
      rootsOfDegree<7>(c, lo, hi, out);
      break;
    default:
      break;
  }
}

// isOnlyRootIn for p of degree D >= 2 (see the header for the argument).
template <int D>
bool onlyRootCertificate(const double* c, double root, double lo, double hi, double tol) {
  constexpr int n = D - 1;  // degree of the quotient q
  // Deflation q_{k-1} = c_k + root q_k, and a bound on |q_computed(t) - q_exact(t)| for
  // |t| <= M: the rounding error of step k is <= eps (|c_k| + |root q_k|) and is multiplied by
  // root at each later step, so it contributes <= eps k (|c_k| + |root q_k|) M^(k-1) in total.
  double q[D];
  double acc = 0.0;
  for (int k = D; k >= 1; --k) {
    acc = c[k] + root * acc;
    q[k - 1] = acc;
  }
  const double M = std::max(std::max(std::abs(lo), std::abs(hi)), std::abs(root));
  double err_q = 0.0, Mk = 1.0;
  for (int k = 1; k <= D; ++k, Mk *= M) err_q += k * (std::abs(c[k]) + (k < D ? std::abs(root * q[k]) : 0.0)) * Mk;
  err_q *= 2.0 * kEps;
  // Re-expand around lo (Taylor shift) so that the interval becomes [0, w].
  if (lo != 0.0) {
    err_q += 8.0 * D * kEps * evaluationScale<n>(q, M);
    for (int i = 0; i < n; ++i)
      for (int k = n - 1; k >= i; --k) q[k] += lo * q[k + 1];
  }
  // Power basis in u = (t - lo) / w, then Bernstein coefficients b_j = sum_{i <= j} C(j, i) / C(n, i) a_i:
  // q on [lo, hi] lies in their hull, so min_j |b_j| bounds |q| from below when all share a sign.
  const double w = hi - lo;
  double a[D], wi = 1.0, abs_sum = 0.0;
  for (int i = 0; i <= n; ++i, wi *= w) {
    a[i] = q[i] * wi;
    abs_sum += std::abs(a[i]);
  }
  double bmin = std::numeric_limits<double>::infinity(), bmax = -bmin;
  for (int j = 0; j <= n; ++j) {
    double bj = 0.0;
    for (int i = 0; i <= j; ++i) bj += kBernstein.w[n][j][i] * a[i];
    bmin = std::min(bmin, bj);
    bmax = std::max(bmax, bj);
  }
  const double qmin = (bmin > 0.0) ? bmin : (bmax < 0.0 ? -bmax : 0.0);
  const double margin = err_q + 4.0 * D * kEps * abs_sum;
  if (!(qmin > 2.0 * margin)) return false;
  // |p(root)| including its evaluation error; p can vanish only within |p(root)| / (qmin/2) of root.
  const double pr = std::abs(horner<D>(c, root)) + 2.0 * D * kEps * evaluationScale<D>(c, root);
  return 2.0 * pr / qmin <= tol * std::abs(root);
}

}  // namespace

RootSet realRootsInInterval(const Polynomial& p, double lo, double hi) {
  RootSet out;
  if (!(lo < hi)) return out;
  const int d = p.degree();
  if (d == 0) return out;
  const double* c = p.coefficients().data();
  // Roots at t = 0 (trailing zero coefficients): factor t^m out, report 0 separately.
  int m = 0;
  while (c[m] == 0.0) ++m;
  if (m > 0) {
    const double* q = c + m;
    const int dq = d - m;
    RootSet neg, pos;
    double nlo = lo, nhi = std::min(hi, 0.0), plo = std::max(lo, 0.0), phi = hi;
    if (dq > 0 && nlo < nhi && clampToRootBounds(q, dq, nlo, nhi)) rootsDispatch(q, dq, nlo, nhi, neg);
    if (dq > 0 && plo < phi && clampToRootBounds(q, dq, plo, phi)) rootsDispatch(q, dq, plo, phi, pos);
    for (const double r : neg) out.push(r);
    if (lo < 0.0 && hi > 0.0) out.push(0.0);
    for (const double r : pos) out.push(r);
    return out;
  }
  if (d >= 3 && !clampToRootBounds(c, d, lo, hi)) return out;
  rootsDispatch(c, d, lo, hi, out);
  return out;
}

RootBounds positiveRootBounds(const Polynomial& p) {
  RootBounds b;
  const int d = p.degree();
  if (d == 0) return b;
  const double* c = p.coefficients().data();
  b.upper = positiveUpper(c, d);
  if (b.upper == 0.0 || c[0] == 0.0) return b;
  double rev[Polynomial::kMaxDegree + 1] = {};
  for (int i = 0; i <= d; ++i) rev[i] = c[d - i];
  b.lower = 1.0 / positiveUpper(rev, d);
  return b;
}

double rootInBracket(const Polynomial& p, double a, double b) { return rootInBracket(p, a, b, p(a), p(b)); }

double rootInBracket(const Polynomial& p, double a, double b, double fa, double fb) {
  if (!(a < b) || !((fa < 0.0 && fb > 0.0) || (fa > 0.0 && fb < 0.0)))
    throw std::invalid_argument("rootInBracket: p(a) and p(b) must be nonzero with opposite signs, a < b");
  const double* c = p.coefficients().data();
  const double x0 = splitPoint(a, b);
  switch (p.degree()) {
    case 1:
      return bracketedRoot<1>(c, a, b, fa, x0);
    case 2:
      return bracketedRoot<2>(c, a, b, fa, x0);
    case 3:
      return bracketedRoot<3>(c, a, b, fa, x0);
    case 4:
      return bracketedRoot<4>(c, a, b, fa, x0);
    case 5:
      return bracketedRoot<5>(c, a, b, fa, x0);
    case 6:
      return bracketedRoot<6>(c, a, b, fa, x0);
    default:
      return bracketedRoot<7>(c, a, b, fa, x0);
  }
}

bool isOnlyRootIn(const Polynomial& p, double root, double lo, double hi, double relative_tolerance) {
  if (!(lo <= hi) || !std::isfinite(root) || !std::isfinite(lo) || !std::isfinite(hi)) return false;
  const double* c = p.coefficients().data();
  switch (p.degree()) {
    case 0:
      return false;
    case 1:  // the single root -c0/c1
      return std::abs(root + c[0] / c[1]) <= relative_tolerance * std::abs(root);
    case 2:
      return onlyRootCertificate<2>(c, root, lo, hi, relative_tolerance);
    case 3:
      return onlyRootCertificate<3>(c, root, lo, hi, relative_tolerance);
    case 4:
      return onlyRootCertificate<4>(c, root, lo, hi, relative_tolerance);
    case 5:
      return onlyRootCertificate<5>(c, root, lo, hi, relative_tolerance);
    case 6:
      return onlyRootCertificate<6>(c, root, lo, hi, relative_tolerance);
    default:
      return onlyRootCertificate<7>(c, root, lo, hi, relative_tolerance);
  }
}

double cauchyRootBound(const Polynomial& p) {
  const int d = p.degree();
  if (d == 0) return p.coefficient(0) == 0.0 ? std::numeric_limits<double>::infinity() : 0.0;
  double m = 0.0;
  for (int i = 0; i < d; ++i) m = std::max(m, std::abs(p.coefficient(i) / p.coefficient(d)));
  return 1.0 + m;
}

}  // namespace ompl_kino_ro::core
