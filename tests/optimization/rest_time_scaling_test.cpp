// optimization::timeScaleAtRest: a rest-to-rest trajectory over the limits becomes the same curve
// traversed slower, within the limits by the independent oracle (tests/oracle: its own certified
// maxima), with the same end states; moving end states are left alone.
#include "optimization/rest_time_scaling.h"

#include <gtest/gtest.h>

#include <vector>

#include "../oracle/from_library.h"
#include "../oracle/oracle.h"

using namespace ompl_kino_ro;

namespace {

// Two rest-to-rest-or-moving quintics through a middle waypoint, 10 m in 1.2 s: far over the limits.
core::PiecewiseTrajectory twoPieces(const Eigen::Vector3d& end_velocity) {
  core::PolySegment a, b;
  a.duration = 0.6;
  b.duration = 0.6;
  const Eigen::Vector3d p0(0, 0, 1), p1(5, 1, 1.5), p2(10, 0, 1), v1(8, 0, 0), z = Eigen::Vector3d::Zero();
  for (int k = 0; k < 3; ++k) {
    auto fill = [k](core::PolySegment& s, double q0, double u0, double q1, double u1) {
      const double T = s.duration;
      s.coeffs(k, 0) = q0;
      s.coeffs(k, 1) = u0;
      s.coeffs(k, 2) = 0.0;
      s.coeffs(k, 3) = (20 * (q1 - q0) - (8 * u1 + 12 * u0) * T) / (2 * T * T * T);
      s.coeffs(k, 4) = (30 * (q0 - q1) + (14 * u1 + 16 * u0) * T) / (2 * T * T * T * T);
      s.coeffs(k, 5) = (12 * (q1 - q0) - 6 * (u1 + u0) * T) / (2 * T * T * T * T * T);
    };
    fill(a, p0[k], z[k], p1[k], v1[k]);
    fill(b, p1[k], v1[k], p2[k], end_velocity[k]);
  }
  return core::PiecewiseTrajectory({a, b});
}

}  // namespace

TEST(RestTimeScaling, SameCurveSlowerWithinTheLimitsByTheOracle) {
  const dynamics::DynamicLimits limits;  // 7 m/s, 5 m/s², 15 m/s³
  const core::PiecewiseTrajectory original = twoPieces(Eigen::Vector3d::Zero());
  core::PiecewiseTrajectory t = original;
  ASSERT_TRUE(optimization::timeScaleAtRest(t, limits));
  const double s = t.duration() / original.duration();
  EXPECT_GT(s, 1.5);  // it was far over the limits
  // The same curve: p̃(s t) = p(t) at every time.
  for (int i = 0; i <= 200; ++i) {
    const double time = original.duration() * i / 200.0;
    EXPECT_LT((t.position(s * time) - original.position(time)).norm(), 1e-9) << time;
  }
  const oracle::State start = oracle::fromLibrary(dynamics::KinoState::atRest(original.position(0.0)));
  const oracle::State goal = oracle::fromLibrary(dynamics::KinoState::atRest(original.position(original.duration())));
  oracle::Scene empty;
  empty.bounds_min = {-100, -100, -100};
  empty.bounds_max = {100, 100, 100};
  const oracle::Report r = oracle::check(empty, oracle::fromLibrary(t), oracle::fromLibrary(limits), start, goal);
  EXPECT_TRUE(r.valid) << r.message;
  // Not much slower than needed: the oracle's maxima sit at the limits (within the 1e-6 margin).
  const double tightest = std::max({r.max_speed / limits.v_max, r.max_acc / limits.a_max, r.max_jerk / limits.j_max});
  EXPECT_GT(tightest, 1.0 - 1e-5);
}

TEST(RestTimeScaling, MovingEndStatesAreLeftAlone) {
  const core::PiecewiseTrajectory original = twoPieces(Eigen::Vector3d(1, 0, 0));
  core::PiecewiseTrajectory t = original;
  EXPECT_FALSE(optimization::timeScaleAtRest(t, dynamics::DynamicLimits{}));
  ASSERT_EQ(t.size(), original.size());
  for (std::size_t k = 0; k < t.size(); ++k) {
    EXPECT_EQ(t.segments()[k].duration, original.segments()[k].duration);
    EXPECT_EQ(t.segments()[k].coeffs, original.segments()[k].coeffs);
  }
  core::PiecewiseTrajectory none;
  EXPECT_FALSE(optimization::timeScaleAtRest(none, dynamics::DynamicLimits{}));
}
