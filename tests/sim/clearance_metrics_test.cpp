// The clearance figures of a flight (min clearance, when and where, time near obstacles), against a
// sphere obstacle whose geometry gives them in closed form.
#include <gtest/gtest.h>

#include <cmath>

#include "ompl_kino_ro/sim/simulator.h"
#include "reference_trajectories.h"

namespace ompl_kino_ro::sim {
namespace {

// 10 m along x in 4 s (rest to rest, symmetric: x = 5 m at t = 2 s, at 4.69 m/s), past a sphere of
// radius 0.57 m at (5, 0.6, 1): the clearance of the path is sqrt((x − 5)² + 0.36) − 0.57, least
// (0.03 m) at x = 5, and below 0.05 m for |x − 5| < sqrt(0.62² − 0.36) = 0.156 m, i.e. for about
// 2 · 0.156 / 4.69 = 0.067 s. The flight tracks to a millimetre, so its figures match to the 5 ms
// position-loop period.
TEST(ClearanceMetrics, MatchTheGeometryOfASphereBesideTheLine) {
  const Eigen::Vector3d centre(5.0, 0.6, 1.0);
  const double radius = 0.57;
  SimOptions o;
  o.yaw.mode = YawMode::kFixed;
  o.clearance = [&](const Eigen::Vector3d& p) { return (p - centre).norm() - radius; };
  const FlightResult r = fly(test::restToRest({0, 0, 1}, {10, 0, 1}, 4.0), o);
  const FlightMetrics& m = r.metrics;
  ASSERT_TRUE(m.clearance_measured);
  EXPECT_NEAR(m.min_clearance_m, 0.03, 2e-3);
  EXPECT_NEAR(m.closest_approach_t_s, 2.0, 0.006);
  EXPECT_LT((m.closest_approach_position - Eigen::Vector3d(5, 0, 1)).norm(), 0.03);
  EXPECT_NEAR(m.time_near_obstacle_s, 2.0 * std::sqrt(0.62 * 0.62 - 0.36) / 4.6875, 0.012);
  EXPECT_NEAR(o.clearance(m.closest_approach_position), m.min_clearance_m, 1e-12);
}

TEST(ClearanceMetrics, AContactIsANonPositiveMinimumAndNoClearanceIsNaN) {
  SimOptions o;
  o.clearance = [](const Eigen::Vector3d& p) { return 1.0 - p.x(); };  // a wall at x = 1
  const FlightResult hit = fly(test::restToRest({0, 0, 1}, {2, 0, 1}, 2.0), o);
  EXPECT_LT(hit.metrics.min_clearance_m, 0.0);
  EXPECT_NEAR(hit.metrics.closest_approach_position.x(), 2.0, 0.01);
  EXPECT_GT(hit.metrics.time_near_obstacle_s, 1.0);  // from x = 0.95 m on, and the settle second
  const FlightResult none = fly(test::restToRest({0, 0, 1}, {2, 0, 1}, 2.0), {});
  EXPECT_FALSE(none.metrics.clearance_measured);
  EXPECT_TRUE(std::isnan(none.metrics.min_clearance_m));
  EXPECT_EQ(none.metrics.time_near_obstacle_s, 0.0);
}

}  // namespace
}  // namespace ompl_kino_ro::sim
