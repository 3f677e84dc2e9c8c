#include "ompl_kino_ro/optimization/need_optimize.h"

#include <limits>

namespace ompl_kino_ro::optimization {

NeedOptimizeOptions collisionShapeGates() {
  NeedOptimizeOptions o;
  o.min_distance_m = 0.0;
  o.max_distance_m = std::numeric_limits<double>::infinity();
  o.max_collision_duration_s = std::numeric_limits<double>::infinity();
  o.min_progress_m = 0.0;
  return o;
}

bool worthOptimizing(const core::PolySegment& edge, const std::vector<collision::CollisionInterval>& collisions,
                     const NeedOptimizeOptions& o) {
  if (collisions.empty()) return false;
  if (o.require_single_interval && collisions.size() != 1) return false;
  double colliding_s = 0.0;
  for (const collision::CollisionInterval& c : collisions) {
    if (o.require_exit && !c.exits) return false;
    if (o.reject_out_of_bounds && c.out_of_bounds) return false;
    colliding_s += c.t_exit - c.t_entry;
  }
  if (colliding_s > o.max_collision_duration_s) return false;
  const Eigen::Vector3d p0 = edge.position(0.0), p1 = edge.position(edge.duration);
  const double d = (p1 - p0).norm();
  if (!(d > o.min_distance_m && d < o.max_distance_m)) return false;
  if (o.min_progress_m > 0.0 && !((p1 - o.progress_origin).norm() - (p0 - o.progress_origin).norm() > o.min_progress_m))
    return false;
  if (!(edge.acceleration(edge.duration).norm() < o.max_end_acceleration)) return false;
  if (o.reject_velocity_reversal && o.sample_dt_s > 0.0) {
    const Eigen::Vector3d v0 = edge.velocity(0.0), v1 = edge.velocity(edge.duration);
    for (double t = 0.0; t <= edge.duration; t += o.sample_dt_s) {
      const Eigen::Vector3d v = edge.velocity(t);
      if (v.dot(v0) < 0.0 && v.dot(v1) < 0.0) return false;
    }
  }
  return true;
}

}  // namespace ompl_kino_ro::optimization
