// The independent validator accepts free, feasible, continuous trajectories and names the failure
// of the others; the Benchmark log line carries the real OMPL version.
#include <gtest/gtest.h>

#include "adapters_test_util.h"
#include "ompl_kino_ro/adapters/kino_benchmark.h"
#include "ompl_kino_ro/dynamics/bvp_steer.h"
#include "ompl_kino_ro/evaluation/trajectory_metrics.h"
#include "ompl_kino_ro/evaluation/trajectory_validator.h"

using namespace ompl_kino_ro;

namespace {
core::PolySegment straight(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return dynamics::steer(dynamics::KinoState::atRest(a), dynamics::KinoState::atRest(b), {}).segment;
}
}  // namespace

TEST(TrajectoryValidator, AcceptsAFreeFeasibleTrajectory) {
  auto world = okr_test::wallWithGap();
  const evaluation::TrajectoryValidator v(world, {});
  const core::PiecewiseTrajectory t({straight({3, 0, 1.5}, {17, 0, 1.5})});  // through the gap
  const auto r = v.validate(t, dynamics::KinoState::atRest({3, 0, 1.5}), dynamics::KinoState::atRest({17, 0, 1.5}));
  EXPECT_TRUE(r.valid) << r.message;
  EXPECT_GT(r.samples, static_cast<std::size_t>(t.length() / 1e-3));  // <= 1 mm apart
  EXPECT_FALSE(r.first_collision_s.has_value());
}

TEST(TrajectoryValidator, FindsCollisionsLimitsAndDiscontinuities) {
  auto world = okr_test::wallWithGap();
  const evaluation::TrajectoryValidator v(world, {});
  // Through the wall.
  const core::PiecewiseTrajectory hit({straight({1, 3, 1.5}, {19, 3, 1.5})});
  auto r = v.validate(hit);
  EXPECT_FALSE(r.valid);
  EXPECT_FALSE(r.collision_free);
  ASSERT_TRUE(r.first_collision_s.has_value());
  EXPECT_NEAR(hit.position(*r.first_collision_s).x(), 10.0 - 0.5 - 0.3, 0.01);
  // Over the speed limit: a tight limit on the same free trajectory.
  const core::PiecewiseTrajectory ok({straight({3, 0, 1.5}, {17, 0, 1.5})});
  dynamics::DynamicLimits slow;
  slow.v_max = 1.0;
  r = evaluation::TrajectoryValidator(world, slow).validate(ok);
  EXPECT_FALSE(r.within_limits);
  EXPECT_NE(r.message.find("limits"), std::string::npos);
  // Discontinuous joint.
  const core::PiecewiseTrajectory jump({straight({1, 0, 1.5}, {5, 0, 1.5}), straight({5, 0.5, 1.5}, {8, 0, 1.5})});
  r = v.validate(jump);
  EXPECT_FALSE(r.continuous);
  // Wrong end state.
  r = v.validate(ok, dynamics::KinoState::atRest({3, 0, 1.5}), dynamics::KinoState::atRest({16, 0, 1.5}));
  EXPECT_FALSE(r.valid);
  EXPECT_NE(r.message.find("goal"), std::string::npos);
  EXPECT_FALSE(v.validate(core::PiecewiseTrajectory{}).valid);
}

TEST(TrajectoryMetrics, AgreeWithTheirDefinitions) {
  auto world = okr_test::wallWithGap();
  const core::PiecewiseTrajectory t({straight({3, 0, 1.5}, {17, 0, 1.5})});
  const evaluation::TrajectoryMetrics m = evaluation::computeMetrics(t, 50.0, world);
  EXPECT_NEAR(m.cost, 50.0 * t.duration() + 0.5 * t.jerkIntegral(), 1e-9);
  EXPECT_NEAR(m.cost_over_rho, m.cost / 50.0, 1e-12);
  EXPECT_NEAR(m.length_m, 14.0, 1e-6);
  EXPECT_NEAR(m.min_clearance_m, 1.0 - 0.3, 0.01);  // the gap's edges are 1 m from the centre line
  EXPECT_LE(m.max_speed, 7.0 + 1e-9);
}

TEST(KinoBenchmark, VersionLineIsNotEmpty) { EXPECT_EQ(adapters::omplVersionLine(), "OMPL version 1.5.2"); }
