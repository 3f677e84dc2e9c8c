#include "ompl_kino_ro/optimization/need_optimize.h"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace ompl_kino_ro::optimization {

void NeedOptimizeOptions::validate() const {
  const auto bad = [](const char* what) { throw std::invalid_argument(std::string("NeedOptimizeOptions: ") + what); };
  if (!(std::isfinite(min_distance_m) && min_distance_m >= 0)) bad("min_distance_m must be finite and >= 0");
  if (!(max_distance_m > min_distance_m)) bad("max_distance_m must be > min_distance_m (+inf allowed)");
  if (!(max_collision_duration_s >= 0)) bad("max_collision_duration_s must be >= 0 (+inf allowed)");
  if (!std::isfinite(min_progress_m)) bad("min_progress_m must be finite (<= 0 turns the test off)");
  if (!progress_origin.allFinite()) bad("progress_origin must be finite");
  if (!(std::isfinite(sample_dt_s) && sample_dt_s > 0)) bad("sample_dt_s must be finite and > 0");
  if (!(max_end_acceleration > 0)) bad("max_end_acceleration must be > 0 (+inf turns the test off)");
}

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
