// optimization::timeScaleAtRest: a rest-to-rest trajectory over the limits becomes the same curve
// traversed slower, within the limits by the independent oracle (tests/oracle: its own certified
// maxima), with the same end states; moving end states are left alone.
#include "optimization/rest_time_scaling.h"

#include <gtest/gtest.h>

#include <vector>

#include "../oracle/from_library.h"
#include "../oracle/oracle.h"
#include "../support/hermite_segment.h"

using namespace ompl_kino_ro;

namespace {

// Two rest-to-rest-or-moving quintics through a middle waypoint, 10 m in 1.2 s: far over the limits.
core::PiecewiseTrajectory twoPieces(const Eigen::Vector3d& end_velocity) {
  const Eigen::Vector3d p0(0, 0, 1), p1(5, 1, 1.5), p2(10, 0, 1), v1(8, 0, 0), z = Eigen::Vector3d::Zero();
  return core::PiecewiseTrajectory(
      {okr_test::hermiteSegment(p0, z, p1, v1, 0.6), okr_test::hermiteSegment(p1, v1, p2, end_velocity, 0.6)});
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
