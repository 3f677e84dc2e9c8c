#pragma once
// Continuous collision checking along polynomial trajectories. Steps along the curve by a
// distance certified by the clearance (clearance / max speed on the segment), never by a fixed
// dt, so no obstacle between samples is skipped (thin walls included).
//
// Free at p(t) with clearance c >= 0 means every point within c of p(t) is free, and
// |p(t') - p(t)| <= V |t' - t| for the Bernstein speed bound V of the piece, so [t, t + c / V] is
// free. Symmetrically, a colliding sample with depth r - d certifies a colliding stretch. Leaving
// the bounds is found exactly from the roots of p_k(t) - bound_k (core/real_roots.h).
//
// isFree() gathers the same certificates by interval covering (a first batch of evenly spread,
// independent samples, then bisection of the uncovered gaps), which lets the grid lookups overlap
// in memory; firstCollision() and collisionIntervals() march in time order and bisect entry and
// exit times down to time_tolerance_s.
//
// Invalid input (non-finite coefficients or duration, duration < 0) throws
// std::invalid_argument; a zero-duration segment is checked as its single point; a segment that
// would need more than 10^7 samples (absurd speeds) throws std::runtime_error. All queries are
// const and thread-safe.

#include <optional>
#include <vector>

#include "ompl_kino_ro/collision/world.h"
#include "ompl_kino_ro/core/piecewise_trajectory.h"

namespace ompl_kino_ro::collision {

/// One contiguous colliding part of a trajectory (times are segment-local for a PolySegment,
/// global for a PiecewiseTrajectory).
struct CollisionInterval {
  double t_entry = 0.0;        ///< first colliding time (to the checker's resolution)
  double t_exit = 0.0;         ///< first free time after the collision (= t_end if it never exits)
  Eigen::Vector3d p_entry;     ///< last free position before the collision
  Eigen::Vector3d p_exit;      ///< first free position after the collision
  bool exits = true;           ///< false if the trajectory ends inside the obstacle
  bool out_of_bounds = false;  ///< the collision is with the scene bounds, not an obstacle
};

struct TrajectoryCheckOptions {
  /// Time resolution (s) of the reported entry/exit times: intervals are bracketed to this.
  double time_tolerance_s = 1e-3;
  /// Smallest step (m) the marcher takes where the clearance is ~0 but positive. A grazing
  /// contact shallower than min_step_m / 2 between two free samples can go unseen; anything
  /// deeper (and any obstacle thicker than that) cannot. Also the tolerance of minClearance().
  double min_step_m = 1e-3;
  /// Smallest step (m) inside a collision while its exit is searched (0 = min_step_m). Larger
  /// values make the exit of a shallow contact cheaper to find, at the price of intervals that may
  /// run on past the exit by up to this distance (and swallow free gaps shorter than it). Whether a
  /// trajectory is free does not depend on it.
  double exit_step_m = 0.0;
  /// Use only FCL queries (World::isFreeExact / clearanceExact) instead of the fast grid: the
  /// same certified marching, as a ground-truth reference (10-100x slower).
  bool exact_only = false;
};

class TrajectoryChecker {
 public:
  explicit TrajectoryChecker(std::shared_ptr<const World> world, const TrajectoryCheckOptions& options = {});

  const World& world() const { return *world_; }
  const TrajectoryCheckOptions& options() const { return options_; }

  /// True iff every point of the segment is free.
  bool isFree(const core::PolySegment& s) const;
  bool isFree(const core::PiecewiseTrajectory& t) const;
  /// Local time of the first collision, or nullopt if the segment is free.
  std::optional<double> firstCollision(const core::PolySegment& s) const;
  /// Global time of the first collision, or nullopt if the trajectory is free.
  std::optional<double> firstCollision(const core::PiecewiseTrajectory& t) const;
  /// All collision intervals of the segment, in time order (local times).
  std::vector<CollisionInterval> collisionIntervals(const core::PolySegment& s) const;
  /// All collision intervals of the trajectory, in time order (global times).
  std::vector<CollisionInterval> collisionIntervals(const core::PiecewiseTrajectory& t) const;
  /// Minimum clearance (m) along the trajectory, exact to the checker's resolution: the result
  /// is an exact clearance at some time of the trajectory and at most min_step_m above the true
  /// minimum. Clearance ignores the bounds (World::clearance). +inf without obstacles.
  double minClearance(const core::PiecewiseTrajectory& t) const;
  double minClearance(const core::PolySegment& s) const;

 private:
  std::shared_ptr<const World> world_;
  TrajectoryCheckOptions options_;
};

}  // namespace ompl_kino_ro::collision
