// The building blocks of the τ* fast path: positive-root bounds, the bracketed root solver, the
// deflation Polynomial::deflated and the single-root certificate isOnlyRootIn. The certificate
// must be sound: whenever it says "only root", the polynomial (built from known roots) has no
// other real root in the interval.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <vector>

#include "ompl_kino_ro/core/real_roots.h"

namespace ompl_kino_ro::core {
namespace {

Polynomial fromRoots(double lead, const std::vector<double>& roots,
                     const std::vector<std::pair<double, double>>& pairs) {
  Polynomial p({lead});
  for (const double r : roots) p = p * Polynomial({-r, 1.0});
  for (const auto& [a, b] : pairs) p = p * Polynomial({a * a + b * b, -2.0 * a, 1.0});
  return p;
}

TEST(RootCertificate, DeflationRemovesARoot) {
  const Polynomial p = fromRoots(2.0, {1.0, 2.0, 3.0}, {});
  const Polynomial q = p.deflated(2.0);
  ASSERT_EQ(q.degree(), 2);
  EXPECT_DOUBLE_EQ(q.coefficient(2), 2.0);
  EXPECT_DOUBLE_EQ(q.coefficient(1), -8.0);  // 2 (t - 1)(t - 3) = 2t^2 - 8t + 6
  EXPECT_DOUBLE_EQ(q.coefficient(0), 6.0);
  // p(t) = (t - s) q(t) + p(s) for any s.
  std::mt19937_64 rng(801);
  std::uniform_real_distribution<double> u(-3.0, 3.0);
  for (int trial = 0; trial < 500; ++trial) {
    Polynomial r;
    for (int i = 0; i <= 7; ++i) r.setCoefficient(i, u(rng));
    const double s = u(rng), t = u(rng);
    EXPECT_NEAR(r(t), (t - s) * r.deflated(s)(t) + r(s), 1e-10 * (1.0 + std::abs(r(t))));
  }
  EXPECT_EQ(Polynomial({4.0}).deflated(1.0).degree(), 0);
  EXPECT_EQ(Polynomial({4.0}).deflated(1.0).coefficient(0), 0.0);
}

TEST(RootCertificate, PositiveRootBoundsHold) {
  std::mt19937_64 rng(802);
  std::uniform_real_distribution<double> u(-1.0, 1.0), us(-8.0, 8.0);
  int tight = 0, total = 0;
  for (int trial = 0; trial < 5000; ++trial) {
    const double scale = std::pow(10.0, us(rng));
    std::vector<double> roots;
    const int n = 1 + trial % 7;
    for (int i = 0; i < n; ++i) roots.push_back(scale * 10.0 * u(rng));
    const Polynomial p = fromRoots(u(rng) < 0 ? -1.5 : 0.7, roots, {});
    const RootBounds b = positiveRootBounds(p);
    double lo = std::numeric_limits<double>::infinity(), hi = 0.0;
    for (const double r : roots)
      if (r > 0) {
        lo = std::min(lo, r);
        hi = std::max(hi, r);
      }
    if (hi == 0.0) {
      EXPECT_EQ(b.upper, 0.0);  // all roots negative: no sign change (Descartes)
      continue;
    }
    EXPECT_GE(b.upper, hi * (1 - 1e-12));
    EXPECT_LE(b.lower, lo * (1 + 1e-12));
    EXPECT_GT(b.lower, 0.0);
    ++total;
    tight += (b.upper <= 8.0 * hi) ? 1 : 0;
  }
  EXPECT_GT(tight, total * 9 / 10);  // a useful bracket, not just a valid one
  EXPECT_EQ(positiveRootBounds(Polynomial({3.0})).upper, 0.0);
  EXPECT_EQ(positiveRootBounds(Polynomial({0.0, -1.0, 1.0})).lower, 0.0);  // p(0) = 0
  // Extreme coefficients: still valid bounds (the slow exact path for inf ratios).
  const RootBounds e = positiveRootBounds(Polynomial({-1e300, 0.0, 1e-300}));
  EXPECT_GE(e.upper, 1e300);
}

TEST(RootCertificate, RootInBracket) {
  const Polynomial p = fromRoots(1.0, {0.5, 2.0, 7.0}, {{1.0, 0.3}});
  EXPECT_NEAR(rootInBracket(p, 1.0, 3.0), 2.0, 1e-14);
  EXPECT_NEAR(rootInBracket(p, 0.0, 1.0), 0.5, 1e-14);
  EXPECT_NEAR(rootInBracket(p, 3.0, 100.0), 7.0, 1e-13);
  EXPECT_NEAR(rootInBracket(p, 1.0, 3.0, p(1.0), p(3.0)), 2.0, 1e-14);
  EXPECT_THROW(rootInBracket(p, 2.5, 6.0), std::invalid_argument);                            // no sign change
  EXPECT_THROW(rootInBracket(p, 3.0, 1.0), std::invalid_argument);                            // empty
  EXPECT_THROW(rootInBracket(Polynomial({-6, 11, -6, 1}), 2.0, 2.5), std::invalid_argument);  // p(a) == 0
  // Scale invariance: the same pattern at 1e-9 and 1e9.
  for (const double s : {1e-9, 1e9}) {
    const Polynomial q = fromRoots(1.0, {0.5 * s, 2.0 * s, 7.0 * s}, {});
    EXPECT_NEAR(rootInBracket(q, 1.0 * s, 3.0 * s), 2.0 * s, 1e-14 * s);
  }
}

TEST(RootCertificate, CertificateIsSound) {
  // Random polynomials with known roots (some clustered, some complex pairs close to the axis);
  // certify each real root on random intervals. A "true" must never be wrong.
  std::mt19937_64 rng(803);
  std::uniform_real_distribution<double> u(-1.0, 1.0), ue(0.0, 1.0);
  int certified = 0, trials = 0;
  for (int trial = 0; trial < 20000; ++trial) {
    std::vector<double> roots;
    std::vector<std::pair<double, double>> pairs;
    const int degree = 2 + trial % 6;
    int left = degree;
    while (left > 0) {
      if (left >= 2 && ue(rng) < 0.3) {
        pairs.emplace_back(5.0 * u(rng), std::pow(10.0, -6.0 * ue(rng)));  // possibly nearly real
        left -= 2;
      } else if (!roots.empty() && ue(rng) < 0.3) {
        roots.push_back(roots.back() * (1.0 + std::pow(10.0, -9.0 * ue(rng))));  // a near double root
        --left;
      } else {
        roots.push_back(5.0 * u(rng));
        --left;
      }
    }
    if (roots.empty()) continue;
    const Polynomial p = fromRoots(0.5 + ue(rng), roots, pairs);
    const double r0 = roots[static_cast<std::size_t>(trial) % roots.size()];
    const double lo = r0 - 3.0 * ue(rng), hi = r0 + 3.0 * ue(rng);
    // The root as the fast path gets it: from a bracket around r0, when there is a sign change.
    const double a = r0 - 1e-3 * (1.0 + std::abs(r0)), b = r0 + 1e-3 * (1.0 + std::abs(r0));
    if (!((p(a) < 0) != (p(b) < 0)) || p(a) == 0.0 || p(b) == 0.0) continue;
    const double r = rootInBracket(p, a, b);
    ++trials;
    const double tol = (trial % 2) ? 1e-12 : 1e-8;
    if (!isOnlyRootIn(p, r, lo, hi, tol)) continue;
    ++certified;
    for (const double s : roots) {
      if (s < lo || s > hi) continue;
      EXPECT_LE(std::abs(s - r), tol * std::abs(r))
          << "certified " << r << " as the only root in [" << lo << ", " << hi << "] but " << s << " is one too";
    }
    if (HasFailure()) return;
  }
  std::printf("[ info ] certified %d of %d roots\n", certified, trials);
  EXPECT_GT(certified, trials / 10);  // it does certify a fair share
}

TEST(RootCertificate, CertifiesSimpleIsolatedRoots) {
  const Polynomial p = fromRoots(1.0, {1.0, 4.0, 9.0}, {{2.0, 1.0}});
  // The root 4 has a rounding uncertainty of ~1e-11 relative (sum |c_i| 4^i ~ 1e5, |p'(4)| = 255):
  // certified at 1e-9, undecided at the default 1e-12.
  EXPECT_TRUE(isOnlyRootIn(p, rootInBracket(p, 3.0, 5.0), 2.0, 6.0, 1e-9));
  EXPECT_FALSE(isOnlyRootIn(p, rootInBracket(p, 3.0, 5.0), 2.0, 6.0));
  EXPECT_TRUE(isOnlyRootIn(p, rootInBracket(p, 0.0, 2.0), 0.0, 2.5, 1e-9));
  EXPECT_FALSE(isOnlyRootIn(p, rootInBracket(p, 3.0, 5.0), 0.0, 6.0, 1e-3));   // 1 is inside
  EXPECT_FALSE(isOnlyRootIn(p, rootInBracket(p, 3.0, 5.0), 2.0, 10.0, 1e-3));  // 9 is inside
  EXPECT_FALSE(isOnlyRootIn(p, 4.0, std::nan(""), 6.0));
  EXPECT_FALSE(isOnlyRootIn(p, 4.0, 6.0, 2.0));                          // lo > hi
  EXPECT_TRUE(isOnlyRootIn(Polynomial({-3.0, 1.0}), 3.0, -10.0, 10.0));  // degree 1
  // Not a root at all: p(root) is far from zero, so nothing is certified.
  EXPECT_FALSE(isOnlyRootIn(p, 5.0, 4.5, 5.5));
}

}  // namespace
}  // namespace ompl_kino_ro::core
