// Degenerate steer inputs: identical states, zero or negative durations, huge and tiny distances,
// non-finite entries, bad ρ. Each gets a defined status or a clear exception, never NaN in a kOk
// result.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include "ompl_kino_ro/dynamics/bvp_steer.h"
#include "random_states.h"

namespace ompl_kino_ro::dynamics {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

void expectFiniteOk(const SteerResult& r, const char* what) {
  ASSERT_EQ(r.status, SteerStatus::kOk) << what << ": " << toString(r.status);
  EXPECT_TRUE(std::isfinite(r.duration) && r.duration > 0.0) << what;
  EXPECT_TRUE(std::isfinite(r.cost) && r.cost > 0.0) << what;
  EXPECT_TRUE(std::isfinite(r.jerk_energy) && r.jerk_energy >= 0.0) << what;
}

TEST(SteerDegenerate, IdenticalStates) {
  std::mt19937_64 rng(601);
  for (int trial = 0; trial < 200; ++trial) {
    const KinoState x = test::randomState(rng);  // moving: v, a != 0
    for (const BoundaryVariant v : test::kAllVariants) {
      const SteerOptions o{50.0, 100.0, v};
      for (const SteerResult& r : {steer(x, x, o), steerCost(x, x, o)}) {
        EXPECT_EQ(r.status, SteerStatus::kIdenticalStates) << test::variantName(v);
        EXPECT_EQ(r.duration, 0.0);
        EXPECT_EQ(r.cost, 0.0);
        EXPECT_EQ(r.jerk_energy, 0.0);
      }
      const SteerResult r = steer(x, x, o);
      EXPECT_EQ(r.segment.duration, 0.0);
      EXPECT_EQ(stateAt(r.segment, 0.0).p, x.p);
      EXPECT_EQ(stateAt(r.segment, 0.0).v, x.v);
      EXPECT_EQ(stateAt(r.segment, 0.0).a, x.a);
    }
    // Only the fixed values count: a different free acceleration is still "identical".
    KinoState y = x;
    y.a = test::uniformInBall(rng, 5.0);
    EXPECT_EQ(steer(x, y, {50.0, 100.0, BoundaryVariant::kEndAccelerationFree}).status, SteerStatus::kIdenticalStates);
    EXPECT_EQ(steer(y, x, {50.0, 100.0, BoundaryVariant::kStartAccelerationFree}).status,
              SteerStatus::kIdenticalStates);
    // ... but not when the acceleration is fixed: the edge must change it.
    expectFiniteOk(steer(x, y, {50.0, 100.0, BoundaryVariant::kFullyConstrained}), "acc differs");
    // Rest-to-rest at one point is identical; a tiny displacement is a tiny, finite edge.
    const KinoState rest = KinoState::atRest(x.p);
    EXPECT_EQ(steer(rest, rest).status, SteerStatus::kIdenticalStates);
    KinoState near = rest;
    near.p.x() += 1e-9;
    const SteerResult tiny = steer(rest, near);
    expectFiniteOk(tiny, "1e-9 m");
    EXPECT_LT(tiny.duration, 0.01);
    EXPECT_NEAR(tiny.segment.position(tiny.duration).x(), near.p.x(), 1e-15);
  }
}

TEST(SteerDegenerate, ZeroAndNegativeDurations) {
  const KinoState a = KinoState::atRest({0, 0, 0}), b = KinoState::atRest({10, 0, 0});
  for (const double t_max : {0.0, -1.0, kNaN, kInf, -kInf}) {
    SteerOptions o;
    o.max_duration_s = t_max;
    EXPECT_EQ(steer(a, b, o).status, SteerStatus::kInvalidInput) << t_max;
    EXPECT_EQ(steerCost(a, b, o).status, SteerStatus::kInvalidInput) << t_max;
  }
  for (const BoundaryVariant v : test::kAllVariants) {
    for (const double T : {0.0, -0.5, kNaN, kInf}) {
      EXPECT_THROW(minimumJerkSegment(a, b, T, v), std::invalid_argument) << T;
      EXPECT_THROW(costForDuration(a, b, T, 50.0, v), std::invalid_argument) << T;
    }
  }
  // A very short T_max: the optimum lies beyond it.
  SteerOptions o;
  o.max_duration_s = 0.1;
  const SteerResult r = steer(a, b, o);
  EXPECT_EQ(r.status, SteerStatus::kNoRootInRange);
  EXPECT_EQ(r.duration, 0.1);
  EXPECT_TRUE(std::isfinite(r.cost));
  EXPECT_EQ(r.segment.duration, 0.1);
  EXPECT_TRUE(r.segment.isFinite());
}

TEST(SteerDegenerate, HugeAndTinyDistances) {
  std::mt19937_64 rng(602);
  for (const BoundaryVariant v : test::kAllVariants) {
    for (const double dist : {1e6, 1e9, 1e-6, 1e-12}) {
      for (int trial = 0; trial < 50; ++trial) {
        KinoState a = test::randomState(rng), b = a;
        b.p += dist * test::uniformInBall(rng, 1.0).normalized();
        b.v = test::uniformInBall(rng, 7.0);
        SteerOptions o{50.0, 1e6, v};
        const SteerResult r = steer(a, b, o);
        expectFiniteOk(r, "distance");
        EXPECT_TRUE(r.segment.isFinite());
        const double scale = std::max(1.0, b.p.norm());
        EXPECT_LE((r.segment.position(r.duration) - b.p).norm(), 1e-9 * scale) << dist;
        // Relative to the edge's own speed scale (mean speed |Δp|/T ~ 5e5 m/s for 1e9 m).
        const double speed = std::max({1.0, b.v.norm(), (b.p - a.p).norm() / r.duration});
        EXPECT_LE((r.segment.velocity(r.duration) - b.v).norm(), 1e-9 * speed) << dist;
        EXPECT_NEAR(r.cost, costForDuration(a, b, r.duration, o.rho, v), 1e-12 * r.cost);
        // Slightly off τ* the cost is higher (τ* is a minimum at every scale).
        EXPECT_GE(costForDuration(a, b, r.duration * 1.001, o.rho, v), r.cost);
        EXPECT_GE(costForDuration(a, b, r.duration * 0.999, o.rho, v), r.cost);
        // With the default T_max = 100 s a 1e6 m hop is out of range: defined status, finite values.
        const SteerResult d = steer(a, b, {50.0, 100.0, v});
        if (d.status == SteerStatus::kNoRootInRange) {
          EXPECT_EQ(d.duration, 100.0);
          EXPECT_TRUE(std::isfinite(d.cost));
        } else {
          expectFiniteOk(d, "default T_max");
        }
      }
    }
  }
  // So far that |Δp|² overflows: a clear status, not NaN.
  const SteerResult o = steer(KinoState::atRest({0, 0, 0}), KinoState::atRest({1e200, 0, 0}));
  EXPECT_EQ(o.status, SteerStatus::kInvalidInput);
}

TEST(SteerDegenerate, NonFiniteEntries) {
  const KinoState a(Eigen::Vector3d(1, 2, 3), Eigen::Vector3d(0.5, -1, 2), Eigen::Vector3d(0.1, 0.2, -0.3));
  const KinoState b(Eigen::Vector3d(10, -4, 6), Eigen::Vector3d(1, 1, 0), Eigen::Vector3d(0, 0.5, 0));
  for (int entry = 0; entry < 18; ++entry) {
    for (const double bad : {kNaN, kInf, -kInf}) {
      KinoState x = a, y = b;
      KinoState& s = entry < 9 ? x : y;
      Eigen::Vector3d& vec = (entry % 9) < 3 ? s.p : ((entry % 9) < 6 ? s.v : s.a);
      vec[entry % 3] = bad;
      for (const BoundaryVariant v : test::kAllVariants) {
        EXPECT_EQ(steer(x, y, {50.0, 100.0, v}).status, SteerStatus::kInvalidInput) << entry;
        EXPECT_EQ(steerCost(x, y, {50.0, 100.0, v}).status, SteerStatus::kInvalidInput) << entry;
      }
    }
  }
}

TEST(SteerDegenerate, BadRho) {
  const KinoState a = KinoState::atRest({0, 0, 0}), b = KinoState::atRest({10, 0, 0});
  for (const double rho : {0.0, -1.0, kNaN, kInf, -kInf}) {
    SteerOptions o;
    o.rho = rho;
    EXPECT_EQ(steer(a, b, o).status, SteerStatus::kInvalidInput) << rho;
    EXPECT_EQ(steerCost(a, b, o).status, SteerStatus::kInvalidInput) << rho;
    EXPECT_THROW(stationarityPolynomial(a, b, rho, o.variant), std::invalid_argument);
  }
  // Extreme but valid ρ: finite results (a huge ρ makes the edge short, a tiny one long).
  for (const double rho : {1e-6, 1e9}) {
    SteerOptions o;
    o.rho = rho;
    o.max_duration_s = 1e6;
    expectFiniteOk(steer(a, b, o), "extreme rho");
  }
}

TEST(SteerDegenerate, StatusStrings) {
  for (const SteerStatus s :
       {SteerStatus::kOk, SteerStatus::kIdenticalStates, SteerStatus::kNoRootInRange, SteerStatus::kInvalidInput})
    EXPECT_GT(std::string(toString(s)).size(), 1u);
}

}  // namespace
}  // namespace ompl_kino_ro::dynamics
