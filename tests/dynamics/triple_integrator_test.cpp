// Exact constant-jerk propagation: composition, reversal, agreement with constantJerkSegment and
// with numerical integration of p''' = j.
#include "ompl_kino_ro/dynamics/triple_integrator.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "random_states.h"

namespace ompl_kino_ro::dynamics {
namespace {

double stateError(const KinoState& a, const KinoState& b) {
  return std::max({test::relativeError(a.p, b.p), test::relativeError(a.v, b.v), test::relativeError(a.a, b.a)});
}

TEST(TripleIntegrator, PropagationComposes) {
  std::mt19937_64 rng(501);
  std::uniform_real_distribution<double> ut(-3.0, 3.0);
  for (std::size_t trial = 0; trial < test::sampleCount(20000); ++trial) {
    const KinoState x = test::randomState(rng);
    const Eigen::Vector3d j = test::uniformInBall(rng, 20.0);
    const double t1 = ut(rng), t2 = ut(rng);  // either sign: backward propagation too
    const KinoState a = propagate(propagate(x, j, t1), j, t2);
    const KinoState b = propagate(x, j, t1 + t2);
    ASSERT_LE(stateError(a, b), 1e-12) << "t1 = " << t1 << " t2 = " << t2;
  }
}

TEST(TripleIntegrator, PropagationReversesAndZeroIsIdentity) {
  std::mt19937_64 rng(502);
  std::uniform_real_distribution<double> ut(-5.0, 5.0);
  for (std::size_t trial = 0; trial < test::sampleCount(5000); ++trial) {
    const KinoState x = test::randomState(rng);
    const Eigen::Vector3d j = test::uniformInBall(rng, 20.0);
    const double t = ut(rng);
    EXPECT_LE(stateError(propagate(propagate(x, j, t), j, -t), x), 1e-12);
    const KinoState same = propagate(x, j, 0.0);
    EXPECT_EQ(same.p, x.p);
    EXPECT_EQ(same.v, x.v);
    EXPECT_EQ(same.a, x.a);
  }
}

TEST(TripleIntegrator, ConstantJerkSegmentAgreesWithPropagate) {
  std::mt19937_64 rng(503);
  std::uniform_real_distribution<double> ut(0.01, 4.0), uf(0.0, 1.0);
  for (std::size_t trial = 0; trial < test::sampleCount(5000); ++trial) {
    const KinoState x = test::randomState(rng);
    const Eigen::Vector3d j = test::uniformInBall(rng, 20.0);
    const double dt = ut(rng);
    const core::PolySegment s = constantJerkSegment(x, j, dt);
    EXPECT_EQ(s.duration, dt);
    for (const double f : {0.0, uf(rng), 1.0}) {
      const double t = f * dt;
      EXPECT_LE(stateError(stateAt(s, t), propagate(x, j, t)), 1e-12);
      EXPECT_LE((s.jerk(t) - j).norm(), 1e-12 * j.norm());
      EXPECT_EQ(s.snap(t), Eigen::Vector3d::Zero());
    }
    EXPECT_NEAR(s.jerkIntegral(), j.squaredNorm() * dt, 1e-12 * j.squaredNorm() * dt);
  }
}

TEST(TripleIntegrator, PropagationMatchesNumericalIntegration) {
  // Classical RK4 on the linear system x' = (v, a, j) is exact to rounding for a cubic solution
  // only up to its truncation error; with 2000 steps it agrees to ~1e-12.
  std::mt19937_64 rng(504);
  for (int trial = 0; trial < 50; ++trial) {
    const KinoState x = test::randomState(rng);
    const Eigen::Vector3d j = test::uniformInBall(rng, 20.0);
    const double T = 2.0;
    const int n = 2000;
    const double h = T / n;
    KinoState y = x;
    const auto f = [&](const KinoState& s) { return KinoState(s.v, s.a, j); };
    const auto axpy = [](const KinoState& s, double c, const KinoState& d) {
      return KinoState(s.p + c * d.p, s.v + c * d.v, s.a + c * d.a);
    };
    for (int k = 0; k < n; ++k) {
      const KinoState k1 = f(y), k2 = f(axpy(y, h / 2, k1)), k3 = f(axpy(y, h / 2, k2)), k4 = f(axpy(y, h, k3));
      y.p += h / 6 * (k1.p + 2 * k2.p + 2 * k3.p + k4.p);
      y.v += h / 6 * (k1.v + 2 * k2.v + 2 * k3.v + k4.v);
      y.a += h / 6 * (k1.a + 2 * k2.a + 2 * k3.a + k4.a);
    }
    EXPECT_LE(stateError(y, propagate(x, j, T)), 1e-11);
  }
}

TEST(TripleIntegrator, StatesAndLimits) {
  const KinoState r = KinoState::atRest({1, 2, 3});
  EXPECT_EQ(r.p, Eigen::Vector3d(1, 2, 3));
  EXPECT_EQ(r.v, Eigen::Vector3d::Zero());
  EXPECT_EQ(r.a, Eigen::Vector3d::Zero());
  EXPECT_TRUE(r.isFinite());
  KinoState bad = r;
  bad.v.y() = std::nan("");
  EXPECT_FALSE(bad.isFinite());
  bad = r;
  bad.a.z() = -INFINITY;
  EXPECT_FALSE(bad.isFinite());
  EXPECT_TRUE(DynamicLimits().isValid());
  EXPECT_FALSE((DynamicLimits{0.0, 5.0, 15.0}).isValid());
  EXPECT_FALSE((DynamicLimits{7.0, -5.0, 15.0}).isValid());
  EXPECT_FALSE((DynamicLimits{7.0, 5.0, std::nan("")}).isValid());
}

}  // namespace
}  // namespace ompl_kino_ro::dynamics
