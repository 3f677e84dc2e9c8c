// core::realRootsInInterval against polynomials built from chosen roots (degrees 1..7): well
// separated, close pairs, clusters, complex pairs, wide scales; plus known exact cases and a
// sign-change scan of random polynomials. Tolerances come from the root condition number
// eps * sum|c_i||r|^i / |p'(r)|, the accuracy any method working on double coefficients can reach.
#include "ompl_kino_ro/core/real_roots.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

namespace ompl_kino_ro::core {
namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();

double magnitude(const Polynomial& p, double t) {
  double s = 0.0;
  for (int i = Polynomial::kMaxDegree; i >= 0; --i) s = s * std::abs(t) + std::abs(p.coefficient(i));
  return s;
}

// lead * prod (t - r_i) * prod (t^2 - 2 alpha t + alpha^2 + beta^2).
struct BuiltPolynomial {
  Polynomial p;
  std::vector<double> real_roots;                   // ascending
  std::vector<std::pair<double, double>> complex_;  // (alpha, beta), beta > 0
};

BuiltPolynomial build(double lead, std::vector<double> roots, const std::vector<std::pair<double, double>>& pairs) {
  BuiltPolynomial b;
  b.p = Polynomial({lead});
  for (const double r : roots) b.p = b.p * Polynomial({-r, 1.0});
  for (const auto& [al, be] : pairs) b.p = b.p * Polynomial({al * al + be * be, -2.0 * al, 1.0});
  std::sort(roots.begin(), roots.end());
  b.real_roots = roots;
  b.complex_ = pairs;
  return b;
}

// First-order error bound of root r from rounding the coefficients (safety factor included).
double conditionBound(const Polynomial& p, double r) {
  const double slope = std::abs(p.derivative()(r));
  const double scale = magnitude(p, r);
  if (slope == 0.0) return std::numeric_limits<double>::infinity();
  return 256.0 * kEps * scale / slope + 4.0 * kEps * std::abs(r);
}

// Distance from real root i to the nearest other root (real or complex).
double separation(const BuiltPolynomial& b, std::size_t i) {
  double s = std::numeric_limits<double>::infinity();
  for (std::size_t j = 0; j < b.real_roots.size(); ++j)
    if (j != i) s = std::min(s, std::abs(b.real_roots[i] - b.real_roots[j]));
  for (const auto& [al, be] : b.complex_) s = std::min(s, std::hypot(b.real_roots[i] - al, be));
  return s;
}

// Every returned root is ascending, inside (lo, hi) and an exact root of a nearby polynomial.
void expectBackwardStable(const Polynomial& p, const RootSet& found, double lo, double hi) {
  for (int k = 0; k < found.count; ++k) {
    const double r = found.value[static_cast<std::size_t>(k)];
    EXPECT_GT(r, lo);
    EXPECT_LT(r, hi);
    if (k > 0) {
      EXPECT_GT(r, found.value[static_cast<std::size_t>(k - 1)]);
    }
    EXPECT_LE(std::abs(p(r)), 64.0 * kEps * magnitude(p, r)) << "r = " << r;
  }
}

// Well-conditioned roots: all found, matched in order, to the condition bound.
void expectAllWellConditionedRootsFound(const BuiltPolynomial& b, double lo, double hi, const char* what) {
  const RootSet found = realRootsInInterval(b.p, lo, hi);
  expectBackwardStable(b.p, found, lo, hi);
  std::vector<double> expected;
  for (std::size_t i = 0; i < b.real_roots.size(); ++i) {
    const double r = b.real_roots[i];
    if (r > lo && r < hi) expected.push_back(r);
  }
  ASSERT_EQ(found.count, static_cast<int>(expected.size())) << what;
  for (std::size_t i = 0; i < expected.size(); ++i)
    EXPECT_NEAR(found.value[i], expected[i], conditionBound(b.p, expected[i])) << what << " root " << i;
}

TEST(RealRoots, KnownExactCases) {
  // (t-1)(t-2)(t-3)
  const Polynomial cubic({-6, 11, -6, 1});
  RootSet r = realRootsInInterval(cubic, 0.0, 10.0);
  ASSERT_EQ(r.count, 3);
  EXPECT_NEAR(r.value[0], 1.0, 1e-14);
  EXPECT_NEAR(r.value[1], 2.0, 1e-14);
  EXPECT_NEAR(r.value[2], 3.0, 1e-14);
  // Open interval: the end points are excluded.
  EXPECT_EQ(realRootsInInterval(cubic, 1.0, 2.0).count, 0);
  r = realRootsInInterval(cubic, 0.5, 2.0);
  ASSERT_EQ(r.count, 1);
  EXPECT_NEAR(r.value[0], 1.0, 1e-14);
  // Degree 1 and 2 closed forms.
  r = realRootsInInterval(Polynomial({-3.0, 2.0}), -10, 10);
  ASSERT_EQ(r.count, 1);
  EXPECT_DOUBLE_EQ(r.value[0], 1.5);
  r = realRootsInInterval(Polynomial({1e-8, -(1.0 + 1e-8), 1.0}), -10, 10);  // (t - 1)(t - 1e-8)
  ASSERT_EQ(r.count, 2);
  EXPECT_NEAR(r.value[0], 1e-8, 1e-22);  // no cancellation in the small root
  EXPECT_NEAR(r.value[1], 1.0, 1e-15);
  EXPECT_EQ(realRootsInInterval(Polynomial({1.0, 0.0, 1.0}), -10, 10).count, 0);  // t^2 + 1
  // Wilkinson-type: roots 1..7, integer coefficients (exact in double).
  const BuiltPolynomial w = build(1.0, {1, 2, 3, 4, 5, 6, 7}, {});
  expectAllWellConditionedRootsFound(w, 0.0, 8.0, "roots 1..7");
  // A double root on a critical point is reported once: (t-1)^2 (t-3).
  r = realRootsInInterval(Polynomial({-3, 7, -5, 1}), 0.0, 5.0);
  ASSERT_EQ(r.count, 2);
  EXPECT_NEAR(r.value[0], 1.0, 1e-7);
  EXPECT_NEAR(r.value[1], 3.0, 1e-14);
}

TEST(RealRoots, DegenerateArguments) {
  EXPECT_EQ(realRootsInInterval(Polynomial(), 0.0, 1.0).count, 0);         // zero polynomial
  EXPECT_EQ(realRootsInInterval(Polynomial({2.0}), 0.0, 1.0).count, 0);    // nonzero constant
  EXPECT_EQ(realRootsInInterval(Polynomial({-1, 1}), 2.0, 0.0).count, 0);  // lo > hi
  EXPECT_EQ(realRootsInInterval(Polynomial({-1, 1}), 1.0, 1.0).count, 0);  // empty interval
  // Leading zeros are trimmed: 0 t^7 + ... + (t - 2) has the single root 2.
  Polynomial p({-2, 1});
  EXPECT_EQ(realRootsInInterval(p, 0.0, 5.0).count, 1);
}

TEST(RealRoots, RandomWellSeparatedRootsAllDegrees) {
  std::mt19937_64 rng(21);
  std::uniform_real_distribution<double> u(-1.0, 1.0), ulead(0.1, 10.0), uscale(-3.0, 3.0);
  for (int degree = 1; degree <= 7; ++degree) {
    int tested = 0;
    for (int trial = 0; trial < 3000; ++trial) {
      const double scale = std::pow(10.0, uscale(rng));
      const int n_pairs = (trial % 3 == 0) ? (degree / 2) * (trial % 2) : 0;
      std::vector<double> roots;
      for (int i = 0; i < degree - 2 * n_pairs; ++i) roots.push_back(10.0 * scale * u(rng));
      std::vector<std::pair<double, double>> pairs;
      for (int i = 0; i < n_pairs; ++i) pairs.emplace_back(10.0 * scale * u(rng), scale * (0.5 + std::abs(u(rng))));
      const BuiltPolynomial b = build((u(rng) < 0 ? -1.0 : 1.0) * ulead(rng), roots, pairs);
      const double lo = 12.0 * scale * u(rng), hi = lo + 15.0 * scale * (1.0 + u(rng));
      // Only well-conditioned cases here: every root is far (relative to its error bound)
      // from the others and from the interval ends. Close and clustered roots are tested below.
      bool ok = true;
      for (std::size_t i = 0; i < b.real_roots.size(); ++i) {
        const double r = b.real_roots[i], e = conditionBound(b.p, r);
        ok = ok && 100.0 * e < separation(b, i) && std::abs(r - lo) > 100.0 * e && std::abs(r - hi) > 100.0 * e;
      }
      if (!ok) continue;
      ++tested;
      expectAllWellConditionedRootsFound(b, lo, hi, "random separated");
      if (HasFailure()) return;
    }
    EXPECT_GT(tested, 2000) << "degree " << degree;
  }
}

TEST(RealRoots, ClosePairsAreResolved) {
  // Two roots at relative distance 1e-3 .. 1e-7 plus well-separated others. The pair's roots are
  // conditioned by 1/separation; wherever the bound allows, both must be found.
  std::mt19937_64 rng(22);
  std::uniform_real_distribution<double> u(-1.0, 1.0), ugap(3.0, 7.0);
  int resolved = 0;
  for (int trial = 0; trial < 4000; ++trial) {
    const int degree = 2 + trial % 6;  // 2..7
    const double center = 5.0 * u(rng);
    const double gap = std::max(1.0, std::abs(center)) * std::pow(10.0, -ugap(rng));
    std::vector<double> roots = {center, center + gap};
    while (static_cast<int>(roots.size()) < degree) {
      const double r = 8.0 * u(rng);
      if (std::abs(r - center) > 0.5) roots.push_back(r);
    }
    const BuiltPolynomial b = build(1.0 + std::abs(u(rng)), roots, {});
    bool ok = true;
    for (std::size_t i = 0; i < b.real_roots.size(); ++i)
      ok = ok && 4.0 * conditionBound(b.p, b.real_roots[i]) < separation(b, i);
    if (ok) {
      ++resolved;
      expectAllWellConditionedRootsFound(b, -10.0, 10.0, "close pair");
    } else {
      expectBackwardStable(b.p, realRootsInInterval(b.p, -10.0, 10.0), -10.0, 10.0);
    }
    if (HasFailure()) return;
  }
  EXPECT_GT(resolved, 3000);
}

TEST(RealRoots, ClustersGiveBackwardStableRootsNearTheCluster) {
  // k = 2..4 roots within a relative spread of 1e-9 .. 1e-4 (numerically a multiple root): the
  // exact count is not determined by the double coefficients, so every returned root must be
  // backward stable and lie near a true root, and the well-separated outside roots are all found.
  std::mt19937_64 rng(23);
  std::uniform_real_distribution<double> u(-1.0, 1.0), uspread(4.0, 9.0);
  for (int trial = 0; trial < 3000; ++trial) {
    const int k = 2 + trial % 3;
    const int degree = std::min(7, k + 1 + trial % 4);
    const double center = 1.0 + 4.0 * std::abs(u(rng));
    const double spread = center * std::pow(10.0, -uspread(rng));
    std::vector<double> roots;
    for (int i = 0; i < k; ++i) roots.push_back(center + spread * (i + 0.3 * u(rng)));
    std::vector<double> outside;
    while (static_cast<int>(roots.size()) < degree) {
      const double r = -2.0 - 6.0 * std::abs(u(rng));  // negative: well away from the cluster
      bool far = true;
      for (const double o : outside) far = far && std::abs(o - r) > 0.3;
      if (!far) continue;
      outside.push_back(r);
      roots.push_back(r);
    }
    const BuiltPolynomial b = build(1.0, roots, {});
    const RootSet found = realRootsInInterval(b.p, -10.0, 10.0);
    expectBackwardStable(b.p, found, -10.0, 10.0);
    // Perturbation radius of a k-fold cluster: (eps * scale / |p^(k)/k!|)^(1/k), with margin.
    double cluster_radius = spread * (k + 1);
    {
      Polynomial dk = b.p;
      double fact = 1.0;
      for (int i = 0; i < k; ++i) {
        dk = dk.derivative();
        fact *= (i + 1);
      }
      cluster_radius += 4.0 * std::pow(256.0 * kEps * magnitude(b.p, center) / (std::abs(dk(center)) / fact), 1.0 / k);
    }
    int near_outside = 0;
    for (const double r : found) {
      double nearest = std::numeric_limits<double>::infinity();
      for (const double t : b.real_roots) nearest = std::min(nearest, std::abs(r - t));
      const bool in_cluster = std::abs(r - center) <= cluster_radius + spread * k;
      bool matches_outside = false;
      for (const double o : outside) matches_outside = matches_outside || std::abs(r - o) <= conditionBound(b.p, o);
      near_outside += matches_outside ? 1 : 0;
      EXPECT_TRUE(in_cluster || matches_outside) << "root " << r << " nearest true root at " << nearest;
    }
    EXPECT_EQ(near_outside, static_cast<int>(outside.size()));
    if (HasFailure()) return;
  }
}

TEST(RealRoots, EverySignChangeOfRandomPolynomialsIsFound) {
  // Independent of any construction: on a fine grid, every cell with a sign change holds a root.
  std::mt19937_64 rng(24);
  std::normal_distribution<double> n01;
  constexpr int kCells = 2000;
  for (int trial = 0; trial < 600; ++trial) {
    Polynomial p;
    const int degree = 1 + trial % 7;
    for (int i = 0; i <= degree; ++i) p.setCoefficient(i, n01(rng));
    const double lo = -3.0, hi = 3.0;
    const RootSet found = realRootsInInterval(p, lo, hi);
    expectBackwardStable(p, found, lo, hi);
    double prev = p(lo);
    for (int c = 1; c <= kCells; ++c) {
      const double t0 = lo + (hi - lo) * (c - 1) / kCells, t1 = lo + (hi - lo) * c / kCells;
      const double f = p(t1);
      if ((prev < 0) != (f < 0) && prev != 0 && f != 0) {
        bool hit = false;
        for (const double r : found) hit = hit || (r >= t0 - 1e-12 && r <= t1 + 1e-12);
        EXPECT_TRUE(hit) << "sign change in [" << t0 << ", " << t1 << "], degree " << degree;
      }
      prev = f;
    }
    if (HasFailure()) return;
  }
}

TEST(RealRoots, ScaleInvariance) {
  // The same root pattern scaled by 10^-12 .. 10^12 is found to the same relative accuracy.
  for (int e = -12; e <= 12; e += 2) {
    const double s = std::pow(10.0, e);
    const BuiltPolynomial b = build(1.0, {0.3 * s, 1.1 * s, 2.0 * s, 4.5 * s, 7.0 * s}, {{3.0 * s, 0.7 * s}});
    const RootSet r = realRootsInInterval(b.p, 0.0, 10.0 * s);
    ASSERT_EQ(r.count, 5) << "scale 1e" << e;
    for (int i = 0; i < 5; ++i)
      EXPECT_NEAR(r.value[static_cast<std::size_t>(i)], b.real_roots[static_cast<std::size_t>(i)],
                  1e-10 * b.real_roots[static_cast<std::size_t>(i)])
          << "scale 1e" << e;
  }
}

TEST(RealRoots, CauchyBoundHoldsOnEveryRoot) {
  std::mt19937_64 rng(25);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 2000; ++trial) {
    std::vector<double> roots;
    for (int i = 0; i < 1 + trial % 7; ++i) roots.push_back(100.0 * u(rng));
    const BuiltPolynomial b = build(0.5 + std::abs(u(rng)), roots, {});
    const double B = cauchyRootBound(b.p);
    for (const double r : b.real_roots) EXPECT_LE(std::abs(r), B * (1 + 1e-12));
  }
  EXPECT_EQ(cauchyRootBound(Polynomial()), std::numeric_limits<double>::infinity());
}

}  // namespace
}  // namespace ompl_kino_ro::core
