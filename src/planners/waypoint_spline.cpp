#include "planners/waypoint_spline.h"

#include <algorithm>
#include <cmath>

#include "ompl_kino_ro/collision/trajectory_checker.h"
#include "ompl_kino_ro/dynamics/time_enlargement.h"

namespace ompl_kino_ro::planners {
namespace {

using Eigen::Vector3d;

/// Velocity at waypoint i of `path` (internal waypoints only): along the bisector of the incoming and
/// outgoing directions, at cruise speed scaled by (1 + cos turn) / 2 and by what the shorter
/// neighbouring segment allows to brake over (v² <= a_max · length).
Vector3d waypointVelocity(const std::vector<Vector3d>& path, std::size_t i, const WaypointSplineOptions& o) {
  const Vector3d in = path[i] - path[i - 1], out = path[i + 1] - path[i];
  const double lin = in.norm(), lout = out.norm();
  if (lin < 1e-9 || lout < 1e-9) return Vector3d::Zero();
  const Vector3d din = in / lin, dout = out / lout;
  const Vector3d bisector = din + dout;
  if (bisector.norm() < 1e-9) return Vector3d::Zero();  // a full reversal: stop there
  const double turn_factor = 0.5 * (1.0 + din.dot(dout));
  const double brake_speed = std::sqrt(o.limits.a_max * std::min(lin, lout));
  const double speed = std::min(o.cruise_speed_fraction * o.limits.v_max * turn_factor, brake_speed);
  return speed * bisector.normalized();
}

class Builder {
 public:
  Builder(std::shared_ptr<const collision::World> world, const WaypointSplineOptions& o)
      : checker_(std::move(world)), o_(o) {
    steer_.rho = o.rho;
  }

  /// One steer from `from` to `to`, appended if it is within the limits and free; else two halves
  /// through the midpoint of the straight segment, recursively (the midpoint's speed is the mean of the
  /// ends', along the segment). Appends nothing on failure.
  bool connect(const dynamics::KinoState& from, const dynamics::KinoState& to, int depth,
               core::PiecewiseTrajectory& out) {
    bool feasible = false;
    const dynamics::SteerResult r = dynamics::steerWithinLimits(from, to, steer_, o_.limits, enlarge_, feasible);
    if (r.ok() && feasible && checker_.isFree(r.segment)) {
      out.append(r.segment);
      return true;
    }
    if (depth >= o_.max_subdivisions) return false;
    ++subdivisions_;
    const Vector3d dir = to.p - from.p;
    const double speed = 0.5 * (from.v.norm() + to.v.norm());
    const dynamics::KinoState mid(0.5 * (from.p + to.p),
                                  dir.norm() > 1e-9 ? Vector3d(speed * dir.normalized()) : Vector3d::Zero(),
                                  Vector3d::Zero());
    core::PiecewiseTrajectory halves;
    if (!connect(from, mid, depth + 1, halves) || !connect(mid, to, depth + 1, halves)) return false;
    out.append(halves);
    return true;
  }

  int subdivisions() const { return subdivisions_; }

 private:
  collision::TrajectoryChecker checker_;
  WaypointSplineOptions o_;
  dynamics::SteerOptions steer_;
  dynamics::TimeEnlargementOptions enlarge_;
  int subdivisions_ = 0;
};

}  // namespace

WaypointSplineResult splineThroughWaypoints(const std::vector<Vector3d>& path, const dynamics::KinoState& start,
                                            const dynamics::KinoState& goal,
                                            std::shared_ptr<const collision::World> world,
                                            const WaypointSplineOptions& options) {
  WaypointSplineResult result;
  if (path.size() < 2 || !world) return result;
  Builder builder(std::move(world), options);
  // Full waypoint speeds first, then halved, ..., then stops at every waypoint (the rest-to-rest
  // minimum-jerk piece is the straight segment itself, free whenever the geometric path is).
  for (int attempt = 0; attempt <= options.max_slowdowns; ++attempt) {
    const double scale = attempt == options.max_slowdowns ? 0.0 : std::pow(0.5, attempt);
    core::PiecewiseTrajectory trajectory;
    dynamics::KinoState from = start;
    bool ok = true;
    for (std::size_t i = 1; ok && i < path.size(); ++i) {
      const dynamics::KinoState to =
          i + 1 == path.size()
              ? goal
              : dynamics::KinoState(path[i], scale * waypointVelocity(path, i, options), Vector3d::Zero());
      ok = builder.connect(from, to, 0, trajectory);
      from = to;
    }
    if (ok) {
      result.trajectory = std::move(trajectory);
      result.speed_scale = scale;
      break;
    }
  }
  result.subdivisions = builder.subdivisions();
  return result;
}

}  // namespace ompl_kino_ro::planners
