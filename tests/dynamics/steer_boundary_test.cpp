// The steer quintic: boundary conditions of each variant (including the natural conditions of the
// free-acceleration variants), the closed-form cost against Gauss-Legendre quadrature, and
// minimality of the jerk energy at fixed T against random admissible perturbations.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "ompl_kino_ro/core/polynomial.h"
#include "ompl_kino_ro/dynamics/bvp_steer.h"
#include "random_states.h"

namespace ompl_kino_ro::dynamics {
namespace {

using test::relativeError;

// ∫_0^T |jerk|² by quadrature (independent of PolySegment::jerkIntegral and of the Laurent form).
double quadratureJerkEnergy(const core::PolySegment& s) {
  return test::gaussLegendre([&](double t) { return s.jerk(t).squaredNorm(); }, 0.0, s.duration, 4);
}

// A rounding-level scale for the jerk of a segment (the natural conditions are checked against it).
double jerkScale(const core::PolySegment& s) {
  return 1.0 + s.jerk(0.0).norm() + s.jerk(0.5 * s.duration).norm() + s.jerk(s.duration).norm();
}

// Magnitude of the power-basis terms of derivative `order` at t, sum_i |c_i| i!/(i-order)! t^(i-order):
// the rounding floor of evaluating it (large for a long hop in a very short time).
double evaluationScale(const core::PolySegment& s, int order, double t) {
  double m = 0.0;
  for (int k = 0; k < 3; ++k) {
    const core::Polynomial p = s.axis(k, order);
    double acc = 0.0;
    for (int i = 5 - order; i >= 0; --i) acc = acc * std::abs(t) + std::abs(p.coefficient(i));
    m = std::max(m, acc);
  }
  return m;
}

// |value - target| <= tol * max(1, |target|), plus the evaluation's own rounding floor when
// `with_rounding_floor` (fixed durations far from τ*).
void expectBoundaryConditions(const KinoState& from, const KinoState& to, const core::PolySegment& s, BoundaryVariant v,
                              const char* what, bool with_rounding_floor) {
  const double T = s.duration;
  constexpr double kTol = 1e-9;
  const auto check = [&](const Eigen::Vector3d& value, const Eigen::Vector3d& target, int order, double t) {
    const double floor = with_rounding_floor ? 64.0 * 2.2e-16 * evaluationScale(s, order, t) : 0.0;
    EXPECT_LE((value - target).norm(), kTol * std::max(1.0, target.norm()) + floor)
        << what << ": derivative " << order << " at t = " << t << " of T = " << T << " (" << test::variantName(v)
        << ")";
  };
  check(s.position(0.0), from.p, 0, 0.0);
  check(s.velocity(0.0), from.v, 1, 0.0);
  check(s.position(T), to.p, 0, T);
  check(s.velocity(T), to.v, 1, T);
  const auto natural = [&](double t) {
    const double floor = with_rounding_floor ? 64.0 * 2.2e-16 * evaluationScale(s, 3, t) : 0.0;
    EXPECT_LE(s.jerk(t).norm(), kTol * jerkScale(s) + floor)
        << what << ": natural condition j(" << t << ") = 0, T = " << T << " (" << test::variantName(v) << ")";
  };
  switch (v) {
    case BoundaryVariant::kFullyConstrained:
      check(s.acceleration(0.0), from.a, 2, 0.0);
      check(s.acceleration(T), to.a, 2, T);
      break;
    case BoundaryVariant::kEndAccelerationFree:  // natural condition j(T) = 0
      check(s.acceleration(0.0), from.a, 2, 0.0);
      natural(T);
      break;
    case BoundaryVariant::kStartAccelerationFree:  // natural condition j(0) = 0
      check(s.acceleration(T), to.a, 2, T);
      natural(0.0);
      break;
  }
}

TEST(SteerBoundary, ConditionsHoldAtTauStarAndAtFixedDurations) {
  // 1e-9 relative at τ* and at T in [τ*/10, 10 τ*]; at T from 1 ms to 100 s whatever the
  // distance, 1e-9 relative plus the rounding floor of the power basis (a 30 m hop in 1 ms has
  // coefficients ~1e15: no double-precision evaluation is better than that).
  const auto pairs = test::randomPairs(301, test::sampleCount(3000));
  std::mt19937_64 rng(302);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (const BoundaryVariant v : test::kAllVariants) {
    SteerOptions o;
    o.variant = v;
    for (const auto& q : pairs) {
      const SteerResult r = steer(q.from, q.to, o);
      ASSERT_TRUE(r.ok()) << toString(r.status);
      EXPECT_EQ(r.segment.duration, r.duration);
      expectBoundaryConditions(q.from, q.to, r.segment, v, "at tau*", false);
      const double T = r.duration * std::pow(10.0, 2.0 * u(rng) - 1.0);
      expectBoundaryConditions(q.from, q.to, minimumJerkSegment(q.from, q.to, T, v), v, "near tau*", false);
      const double Tx = 1e-3 * std::pow(10.0, 5.0 * u(rng));
      expectBoundaryConditions(q.from, q.to, minimumJerkSegment(q.from, q.to, Tx, v), v, "any T", true);
      if (HasFailure()) return;
    }
  }
}

TEST(SteerBoundary, ClosedFormCostEqualsQuadrature) {
  const auto pairs = test::randomPairs(303, test::sampleCount(3000));
  std::mt19937_64 rng(304);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (const BoundaryVariant v : test::kAllVariants) {
    SteerOptions o;
    o.variant = v;
    o.rho = 1.0 + 99.0 * u(rng);
    for (const auto& q : pairs) {
      const SteerResult r = steer(q.from, q.to, o);
      ASSERT_TRUE(r.ok());
      const double E = quadratureJerkEnergy(r.segment);
      EXPECT_NEAR(r.jerk_energy, E, 1e-9 * E);
      EXPECT_NEAR(r.cost, o.rho * r.duration + 0.5 * E, 1e-9 * r.cost);
      EXPECT_NEAR(r.segment.jerkIntegral(), E, 1e-9 * E);
      // At an arbitrary fixed duration too.
      const double T = 0.05 * std::pow(10.0, 2.5 * u(rng));
      const double Et = quadratureJerkEnergy(minimumJerkSegment(q.from, q.to, T, v));
      const double Jt = costForDuration(q.from, q.to, T, o.rho, v);
      EXPECT_NEAR(Jt, o.rho * T + 0.5 * Et, 1e-9 * Jt);
      if (HasFailure()) return;
    }
  }
}

// δ(t) per axis, vanishing at the ends with exactly the derivatives the variant fixes:
// t^a (T - t)^b (α + β t), with (a, b) = (3, 3) fully constrained, (3, 2) end acceleration free,
// (2, 3) start acceleration free. Degree 7.
core::Polynomial admissiblePerturbation(BoundaryVariant v, double T, double alpha, double beta) {
  const int a = (v == BoundaryVariant::kStartAccelerationFree) ? 2 : 3;
  const int b = (v == BoundaryVariant::kEndAccelerationFree) ? 2 : 3;
  core::Polynomial p({alpha, beta});
  for (int i = 0; i < a; ++i) p = p * core::Polynomial({0.0, 1.0});
  for (int i = 0; i < b; ++i) p = p * core::Polynomial({T, -1.0});
  return p;
}

TEST(SteerBoundary, QuinticMinimisesJerkEnergyAmongAdmissiblePerturbations) {
  // E(x + δ) = E(x) + E(δ) for every admissible δ (the first variation of E vanishes at the
  // optimum, natural conditions included): so E(x + δ) >= E(x), and the identity is checked too.
  const auto pairs = test::randomPairs(305, test::sampleCount(600));
  std::mt19937_64 rng(306);
  std::uniform_real_distribution<double> u(-1.0, 1.0), ue(0.0, 1.0);
  for (const BoundaryVariant v : test::kAllVariants) {
    SteerOptions o;
    o.variant = v;
    for (const auto& q : pairs) {
      const SteerResult r = steer(q.from, q.to, o);
      for (const double T : {r.duration, 0.2 + 5.0 * ue(rng)}) {
        const core::PolySegment x = minimumJerkSegment(q.from, q.to, T, v);
        const double Ex = quadratureJerkEnergy(x);
        for (int trial = 0; trial < 5; ++trial) {
          // Per axis, the perturbation's size ranges from 1e-4 m to 10 m (at its peak ~ scale / 64).
          core::Polynomial jerk_axis[3], delta_jerk[3];
          for (int k = 0; k < 3; ++k) {
            const double scale = std::pow(10.0, -4.0 + 5.0 * ue(rng)) / std::pow(T, 6);
            const core::Polynomial d = admissiblePerturbation(v, T, scale * u(rng), scale * u(rng) / T);
            delta_jerk[k] = d.derivative().derivative().derivative();
            jerk_axis[k] = x.axis(k, 3) + delta_jerk[k];
          }
          const auto energy = [&](const core::Polynomial* j) {
            return test::gaussLegendre(
                [&](double t) { return j[0](t) * j[0](t) + j[1](t) * j[1](t) + j[2](t) * j[2](t); }, 0.0, T, 4);
          };
          const double Ep = energy(jerk_axis), Ed = energy(delta_jerk);
          EXPECT_GE(Ep, Ex * (1.0 - 1e-12));
          EXPECT_NEAR(Ep, Ex + Ed, 1e-9 * (Ex + Ed)) << test::variantName(v) << " T = " << T;
        }
        if (HasFailure()) return;
      }
    }
  }
}

TEST(SteerBoundary, InadmissiblePerturbationsAreNotOrthogonal) {
  // The identity above discriminates: a perturbation that moves a fixed value (here v(T), with
  // δ = t^3 (T - t)) has a nonzero first variation ∫ j·δ''' dt, so E(x + δ) != E(x) + E(δ).
  const auto pairs = test::randomPairs(307, 50);
  int not_orthogonal = 0;
  for (const auto& q : pairs) {
    const SteerResult r = steer(q.from, q.to, {50.0, 100.0, BoundaryVariant::kEndAccelerationFree});
    const double T = r.duration;
    // δ = t^3 (T - t): δ(T) = 0 but δ'(T) = -T^3 != 0 (moves the end velocity).
    core::Polynomial bad = core::Polynomial({0, 0, 0, T, -1.0}) * (1.0 / std::pow(T, 4));
    const core::Polynomial dj = bad.derivative().derivative().derivative();
    const auto cross = test::gaussLegendre([&](double t) { return r.segment.jerk(t).x() * dj(t); }, 0.0, T, 4);
    if (std::abs(cross) > 1e-6 * std::sqrt(r.jerk_energy)) ++not_orthogonal;
  }
  EXPECT_GT(not_orthogonal, 40);
}

TEST(SteerBoundary, SegmentStartsAtTheStartState) {
  const auto pairs = test::randomPairs(308, 500);
  for (const BoundaryVariant v : test::kAllVariants) {
    for (const auto& q : pairs) {
      const SteerResult r = steer(q.from, q.to, {50.0, 100.0, v});
      const KinoState s0 = stateAt(r.segment, 0.0), s1 = stateAt(r.segment, r.duration);
      EXPECT_EQ(s0.p, q.from.p);
      EXPECT_EQ(s0.v, q.from.v);
      if (v != BoundaryVariant::kStartAccelerationFree) {
        EXPECT_EQ(s0.a, q.from.a);
      }
      EXPECT_LE(relativeError(s1.p, q.to.p), 1e-9);
      EXPECT_LE(relativeError(s1.v, q.to.v), 1e-9);
    }
  }
}

}  // namespace
}  // namespace ompl_kino_ro::dynamics
