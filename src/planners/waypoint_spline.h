#pragma once
// A geometric path (positions) turned into a dynamically feasible piecewise quintic: the second half
// of the geometric pipeline. Each waypoint gets a velocity along the path's bisecting direction (slower
// at sharp turns) and zero acceleration; consecutive waypoint states are joined by the optimal-time
// steer with time enlargement until within the limits (dynamics/time_enlargement.h). A piece that is
// over the limits or collides is replaced by two through the geometric segment's midpoint (the straight
// segment is free, so the pieces converge onto it), up to `max_subdivisions` halvings. If a piece still
// fails, the whole spline is rebuilt with every waypoint speed halved, up to `max_slowdowns` times, and
// last with stops at every waypoint: a rest-to-rest minimum-jerk piece is the straight segment itself,
// so that last attempt succeeds whenever the geometric path is free and the limits allow stopping.

#include <Eigen/Core>
#include <memory>
#include <optional>
#include <vector>

#include "ompl_kino_ro/collision/world.h"
#include "ompl_kino_ro/core/piecewise_trajectory.h"
#include "ompl_kino_ro/dynamics/trajectory_cost.h"
#include "ompl_kino_ro/dynamics/triple_integrator.h"

namespace ompl_kino_ro::planners {

struct WaypointSplineOptions {
  dynamics::DynamicLimits limits;
  double rho = dynamics::kDefaultRho;
  double cruise_speed_fraction = 0.7;  ///< waypoint speed on a straight line, as a share of v_max
  int max_subdivisions = 6;            ///< midpoint halvings of one geometric segment at most
  int max_slowdowns = 4;               ///< halvings of every waypoint speed before stopping at each waypoint
};

struct WaypointSplineResult {
  std::optional<core::PiecewiseTrajectory> trajectory;  ///< empty when no feasible free spline was found
  int subdivisions = 0;                                 ///< midpoints tried in total
  double speed_scale = 0.0;                             ///< the waypoint-speed scale that succeeded (0: stops)
};

/// `path` runs from start.p to goal.p (both included). The returned trajectory starts at `start` and
/// ends at `goal` (p, v, a), is within `limits` and free in `world`.
WaypointSplineResult splineThroughWaypoints(const std::vector<Eigen::Vector3d>& path, const dynamics::KinoState& start,
                                            const dynamics::KinoState& goal,
                                            std::shared_ptr<const collision::World> world,
                                            const WaypointSplineOptions& options);

}  // namespace ompl_kino_ro::planners
