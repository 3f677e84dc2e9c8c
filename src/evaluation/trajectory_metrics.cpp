#include "ompl_kino_ro/evaluation/trajectory_metrics.h"

#include <limits>

#include "ompl_kino_ro/collision/trajectory_checker.h"
#include "ompl_kino_ro/dynamics/derivative_limits.h"
#include "ompl_kino_ro/dynamics/trajectory_cost.h"

namespace ompl_kino_ro::evaluation {

TrajectoryMetrics computeMetrics(const core::PiecewiseTrajectory& t, double rho,
                                 const std::shared_ptr<const collision::World>& world) {
  TrajectoryMetrics m;
  if (t.empty()) return m;
  m.duration_s = t.duration();
  m.jerk_integral = t.jerkIntegral();
  m.cost = dynamics::trajectoryCost(t, rho);
  m.cost_over_rho = m.cost / rho;
  m.length_m = t.length();
  const dynamics::SegmentMaxima mx = dynamics::trajectoryMaxima(t);
  m.max_speed = mx.max_speed;
  m.max_acc = mx.max_acc;
  m.max_jerk = mx.max_jerk;
  m.min_clearance_m =
      world ? collision::TrajectoryChecker(world).minClearance(t) : std::numeric_limits<double>::quiet_NaN();
  return m;
}

}  // namespace ompl_kino_ro::evaluation
