// core::Polynomial: evaluation, derivative, arithmetic, product limits and the Taylor shift, each
// checked against direct evaluation of the power sum on random polynomials (seeded).
#include "ompl_kino_ro/core/polynomial.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace ompl_kino_ro::core {
namespace {

// Direct power-sum evaluation: the independent reference for Horner.
double powerSum(const Polynomial& p, double t) {
  double s = 0.0;
  for (int i = 0; i <= Polynomial::kMaxDegree; ++i) s += p.coefficient(i) * std::pow(t, i);
  return s;
}

// Rounding scale of the power sum at t: sum |c_i| |t|^i.
double magnitude(const Polynomial& p, double t) {
  double s = 0.0;
  for (int i = 0; i <= Polynomial::kMaxDegree; ++i) s += std::abs(p.coefficient(i)) * std::pow(std::abs(t), i);
  return s;
}

Polynomial randomPolynomial(std::mt19937_64& rng, int degree) {
  std::uniform_real_distribution<double> u(-3.0, 3.0);
  Polynomial p;
  for (int i = 0; i <= degree; ++i) p.setCoefficient(i, u(rng));
  if (p.coefficient(degree) == 0.0) p.setCoefficient(degree, 1.0);
  return p;
}

TEST(Polynomial, ConstructionAndDegree) {
  EXPECT_EQ(Polynomial().degree(), 0);
  EXPECT_EQ(Polynomial({1.0}).degree(), 0);
  EXPECT_EQ(Polynomial({1.0, 2.0, 0.0, 0.0}).degree(), 1);  // trailing zero powers trimmed
  EXPECT_EQ(Polynomial({0, 0, 0, 0, 0, 0, 0, 1}).degree(), 7);
  const double c[3] = {4.0, -1.0, 2.0};
  const Polynomial p(c, 3);
  EXPECT_EQ(p.degree(), 2);
  EXPECT_EQ(p.coefficient(0), 4.0);
  EXPECT_EQ(p.coefficient(2), 2.0);
  EXPECT_EQ(p.coefficient(3), 0.0);
  EXPECT_THROW(Polynomial({1, 2, 3, 4, 5, 6, 7, 8, 9}), std::invalid_argument);
  EXPECT_THROW(Polynomial(c, -1), std::invalid_argument);
}

TEST(Polynomial, HornerMatchesPowerSumAndSlope) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> ut(-4.0, 4.0);
  for (int trial = 0; trial < 2000; ++trial) {
    const Polynomial p = randomPolynomial(rng, trial % 8);
    const Polynomial dp = p.derivative();
    const double t = ut(rng);
    EXPECT_NEAR(p(t), powerSum(p, t), 1e-13 * magnitude(p, t));
    double v = 0.0, s = 0.0;
    p.evaluateWithDerivative(t, v, s);
    EXPECT_NEAR(v, p(t), 1e-13 * magnitude(p, t));
    EXPECT_NEAR(s, powerSum(dp, t), 1e-13 * (1.0 + magnitude(dp, t)));
  }
}

TEST(Polynomial, DerivativeCoefficients) {
  const Polynomial p({1, 2, 3, 4, 5, 6, 7, 8});
  const Polynomial d = p.derivative();
  for (int i = 0; i < 7; ++i) EXPECT_EQ(d.coefficient(i), (i + 1) * p.coefficient(i + 1));
  EXPECT_EQ(d.coefficient(7), 0.0);
  EXPECT_EQ(d.degree(), 6);
  EXPECT_EQ(Polynomial({5.0}).derivative().degree(), 0);
  EXPECT_EQ(Polynomial({5.0}).derivative().coefficient(0), 0.0);
}

TEST(Polynomial, ArithmeticMatchesPointwise) {
  std::mt19937_64 rng(12);
  std::uniform_real_distribution<double> ut(-2.0, 2.0), us(-5.0, 5.0);
  for (int trial = 0; trial < 1000; ++trial) {
    const int da = trial % 5, db = (trial / 5) % 4;  // da + db <= 7
    const Polynomial a = randomPolynomial(rng, da), b = randomPolynomial(rng, db);
    const double t = ut(rng), s = us(rng);
    const double tol = 1e-12 * (1.0 + magnitude(a, t)) * (1.0 + magnitude(b, t)) * (1.0 + std::abs(s));
    EXPECT_NEAR((a + b)(t), a(t) + b(t), tol);
    EXPECT_NEAR((a - b)(t), a(t) - b(t), tol);
    EXPECT_NEAR((a * s)(t), a(t) * s, tol);
    const Polynomial ab = a * b;
    EXPECT_EQ(ab.degree(), da + db);
    EXPECT_NEAR(ab(t), a(t) * b(t), tol);
  }
}

TEST(Polynomial, ProductBeyondDegreeSevenThrows) {
  const Polynomial a({0, 0, 0, 0, 1});  // t^4
  const Polynomial b({1, 0, 0, 1});     // 1 + t^3
  EXPECT_NO_THROW(a * b);
  EXPECT_THROW(a * a, std::invalid_argument);
  // Degree is what counts, not the storage: t^4 * 5 is fine.
  EXPECT_NO_THROW(a * Polynomial({5.0}));
}

TEST(Polynomial, ShiftedIsTaylorShift) {
  std::mt19937_64 rng(13);
  std::uniform_real_distribution<double> ut(-2.0, 2.0);
  for (int trial = 0; trial < 2000; ++trial) {
    const Polynomial p = randomPolynomial(rng, trial % 8);
    const double s = ut(rng);
    const Polynomial q = p.shifted(s);
    EXPECT_EQ(q.degree(), p.degree());
    for (int k = 0; k < 3; ++k) {
      const double t = ut(rng);
      EXPECT_NEAR(q(t), p(t + s), 1e-12 * (1.0 + magnitude(p, std::abs(t) + std::abs(s))));
    }
  }
  // Exact small case: (t + 1)^2 = t^2 + 2t + 1.
  const Polynomial sq = Polynomial({0, 0, 1}).shifted(1.0);
  EXPECT_EQ(sq.coefficient(0), 1.0);
  EXPECT_EQ(sq.coefficient(1), 2.0);
  EXPECT_EQ(sq.coefficient(2), 1.0);
  // A zero shift is the identity.
  const Polynomial p({1, -2, 3, -4, 5, -6, 7, -8});
  const Polynomial same = p.shifted(0.0);
  for (int i = 0; i <= 7; ++i) EXPECT_EQ(same.coefficient(i), p.coefficient(i));
}

}  // namespace
}  // namespace ompl_kino_ro::core
