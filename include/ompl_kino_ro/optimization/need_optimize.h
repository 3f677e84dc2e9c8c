#pragma once
// "NeedOptimize()" (paper Alg. 2): is a colliding edge worth a regional
// optimization call? Every threshold is a parameter; the defaults are the paper version of the
// the authors' code as the paper describes it (docs/reference.md), except the progress test, which needs the planner's
// start and is off unless `min_progress_m` > 0.

#include <Eigen/Core>
#include <limits>
#include <vector>

#include "ompl_kino_ro/collision/trajectory_checker.h"
#include "ompl_kino_ro/core/piecewise_trajectory.h"

namespace ompl_kino_ro::optimization {

struct NeedOptimizeOptions {
  /// Exactly one collision interval on the edge (§3.6.1). A second obstacle makes the reference
  /// give up: one attracting point per interval rarely fixes two at once.
  bool require_single_interval = true;
  /// The edge re-emerges into free space before its end (§3.6.1): the end state is fixed, so an
  /// edge ending inside an obstacle cannot be repaired.
  bool require_exit = true;
  /// Reject a collision with the scene bounds (§3.6.1: "the colliding sample is inside the map").
  bool reject_out_of_bounds = true;
  /// Straight-line distance |p(T) - p(0)| (m) must lie in (min, max) (the paper's version: 2 < d < 5). Short edges
  /// gain little; long ones are better left to the sampler.
  double min_distance_m = 2.0;
  double max_distance_m = 5.0;
  /// Total colliding time (s) at most this (the paper's version: 0.5 s): only a small part may collide.
  double max_collision_duration_s = 0.5;
  /// Progress test (the paper's version: 3 m): |p(T) - origin| - |p(0) - origin| > min_progress_m, with origin the
  /// planner's start. Off when min_progress_m <= 0.
  double min_progress_m = 0.0;
  Eigen::Vector3d progress_origin = Eigen::Vector3d::Zero();
  /// The authors' later "zig-zag" test (docs/reference.md): reject if some sample has v(t)·v(0) < 0 and v(t)·v(T) < 0
  /// (sampled every `sample_dt_s`). Off by default (as in the paper's version).
  bool reject_velocity_reversal = false;
  double sample_dt_s = 0.02;
  /// The authors' later |a(T)| < a_max test (m/s²). Off when infinite (default).
  double max_end_acceleration = std::numeric_limits<double>::infinity();

  /// Throws std::invalid_argument naming the first option out of range: 0 <= min_distance_m <
  /// max_distance_m (max may be +inf), max_collision_duration_s >= 0, min_progress_m and
  /// progress_origin finite, sample_dt_s finite and > 0, max_end_acceleration > 0 (+inf = off).
  void validate() const;
};

/// The collision-shape test alone (one interval that re-emerges, not a bounds collision): no
/// length, colliding-time or progress limit. Both versions of the authors' code gate the goal edge
/// only by this shape (docs/reference.md §3.6), so a goal 7-12 m behind the last obstacle can still
/// be reached through RO.
NeedOptimizeOptions collisionShapeGates();

/// Applies the tests above to `edge` and its collision intervals (edge-local times, as given by
/// TrajectoryChecker::collisionIntervals(edge)). An edge without collisions is not worth it.
bool worthOptimizing(const core::PolySegment& edge, const std::vector<collision::CollisionInterval>& collisions,
                     const NeedOptimizeOptions& options = {});

}  // namespace ompl_kino_ro::optimization
