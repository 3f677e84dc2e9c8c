#pragma once
// Test oracle, part 1: polynomials and their certified maxima. Shares no code with the library
// (tests of planner outputs must not re-use what they test): plain std::vector coefficients,
// its own root finding and its own certificate.
//
// certifiedMax(g, a, b): the maximum of a polynomial on [a, b]. Candidates are the ends, a dense
// grid, and the roots of g' (sign changes on the grid, bisected, then Newton-polished inside the
// bracket). Then a branch-and-bound pass proves no point exceeds the best candidate: on a piece
// with midpoint m and half-width h, g(m + s) = Σ e_k s^k (Taylor coefficients, exact for a
// polynomial), so g <= e_0 + Σ_{k>=1} |e_k| h^k there; pieces whose bound exceeds the candidate
// by more than a relative 1e-12 are split. Roots missed by the grid (a close pair) are thereby
// still accounted for.
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

namespace oracle {

/// Ascending coefficients: p(t) = Σ c[i] t^i.
using Poly = std::vector<double>;

inline double evaluate(const Poly& p, double t) {
  double v = 0.0;
  for (auto it = p.rbegin(); it != p.rend(); ++it) v = v * t + *it;
  return v;
}

inline Poly derivative(const Poly& p) {
  Poly d;
  for (std::size_t i = 1; i < p.size(); ++i) d.push_back(static_cast<double>(i) * p[i]);
  return d;
}

inline Poly multiply(const Poly& a, const Poly& b) {
  if (a.empty() || b.empty()) return {};
  Poly c(a.size() + b.size() - 1, 0.0);
  for (std::size_t i = 0; i < a.size(); ++i)
    for (std::size_t j = 0; j < b.size(); ++j) c[i + j] += a[i] * b[j];
  return c;
}

inline Poly add(const Poly& a, const Poly& b) {
  Poly c(std::max(a.size(), b.size()), 0.0);
  for (std::size_t i = 0; i < a.size(); ++i) c[i] += a[i];
  for (std::size_t i = 0; i < b.size(); ++i) c[i] += b[i];
  return c;
}

/// Coefficients of s -> p(m + s): e_k = p^(k)(m) / k!, by repeated synthetic division.
inline Poly taylorAt(const Poly& p, double m) {
  Poly e = p;
  const std::size_t n = e.size();
  for (std::size_t k = 0; k + 1 < n; ++k)
    for (std::size_t i = n - 1; i > k; --i) e[i - 1] += m * e[i];
  return e;
}

/// Roots of p in [a, b] at its sign changes on a grid of `cells` pieces (plus exact zeros of the
/// grid values): bisection to a bracket of ~1e-15 relative, then one Newton step kept only if it
/// stays in the bracket.
inline std::vector<double> signChangeRoots(const Poly& p, double a, double b, int cells) {
  std::vector<double> roots;
  if (!(b > a)) return roots;
  const Poly dp = derivative(p);
  double x0 = a, f0 = evaluate(p, a);
  if (f0 == 0.0) roots.push_back(a);
  for (int i = 1; i <= cells; ++i) {
    const double x1 = i == cells ? b : a + (b - a) * i / cells;
    const double f1 = evaluate(p, x1);
    if (f1 == 0.0) {
      roots.push_back(x1);
    } else if (f0 != 0.0 && (f0 < 0.0) != (f1 < 0.0)) {
      double lo = x0, hi = x1, flo = f0;
      for (int it = 0; it < 200 && hi - lo > 1e-15 * std::max(1.0, std::abs(lo)); ++it) {
        const double mid = 0.5 * (lo + hi), fm = evaluate(p, mid);
        if (fm == 0.0) {
          lo = hi = mid;
          break;
        }
        if ((fm < 0.0) == (flo < 0.0)) {
          lo = mid;
          flo = fm;
        } else {
          hi = mid;
        }
      }
      double r = 0.5 * (lo + hi);
      const double slope = evaluate(dp, r);
      if (slope != 0.0) {
        const double polished = r - evaluate(p, r) / slope;
        if (polished >= lo && polished <= hi) r = polished;
      }
      roots.push_back(r);
    }
    x0 = x1;
    f0 = f1;
  }
  return roots;
}

/// max of g on [a, b] (a <= b), certified to a relative 1e-12 (see the file comment). Throws
/// std::runtime_error if the certificate does not close (it always should for degree <= 10).
inline double certifiedMax(const Poly& g, double a, double b) {
  constexpr int kGrid = 64;
  constexpr int kMaxDepth = 60;
  double best = std::max(evaluate(g, a), evaluate(g, b));
  if (!(b > a)) return best;
  for (int i = 1; i < kGrid; ++i) best = std::max(best, evaluate(g, a + (b - a) * i / kGrid));
  for (const double r : signChangeRoots(derivative(g), a, b, 8 * kGrid)) best = std::max(best, evaluate(g, r));
  struct Piece {
    double lo, hi;
    int depth;
  };
  std::vector<Piece> stack;
  for (int i = 0; i < kGrid; ++i)
    stack.push_back({a + (b - a) * i / kGrid, i + 1 == kGrid ? b : a + (b - a) * (i + 1) / kGrid, 0});
  while (!stack.empty()) {
    const Piece piece = stack.back();
    stack.pop_back();
    const double m = 0.5 * (piece.lo + piece.hi), h = 0.5 * (piece.hi - piece.lo);
    const Poly e = taylorAt(g, m);
    double bound = e[0], scale = std::abs(e[0]), hk = 1.0;
    for (std::size_t k = 1; k < e.size(); ++k) {
      hk *= h;
      bound += std::abs(e[k]) * hk;
      scale += std::abs(e[k]) * hk;
    }
    best = std::max(best, e[0]);
    if (bound <= best + 1e-12 * std::max(1.0, std::abs(best)) + 1e-14 * scale) continue;
    if (piece.depth >= kMaxDepth) throw std::runtime_error("oracle::certifiedMax: certificate did not close");
    stack.push_back({piece.lo, m, piece.depth + 1});
    stack.push_back({m, piece.hi, piece.depth + 1});
  }
  return best;
}

}  // namespace oracle
