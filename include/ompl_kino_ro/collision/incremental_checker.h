#pragma once
// Collision intervals of a sequence of similar trajectories (the iterates of a refiner), equal to
// TrajectoryChecker::collisionIntervals() of each, marching only the segments it cannot certify.
//
// Remembering. When segment k of a trajectory is marched and found free, the march's samples
// (time t_i, clearance lower bound c_i, speed bound v_i of the step to t_{i+1}) bound the clearance
// along the whole segment: the clearance is 1-Lipschitz in position and the curve moves at most
// v_i |t − t_i| on the step, so on [t_i, t_{i+1}] it is at least
//   L_i = (c_i + c_{i+1} − v_i (t_{i+1} − t_i)) / 2
// (the larger of the two one-sided bounds is at least their mean). The segment (in normalized time
// τ = t / T) and these bounds are remembered for index k.
//
// Certifying. A later segment q of index k, compared at the same normalized time with the
// remembered curve f: the largest Bernstein control point of q̂ − f̂ over [0, 1] bounds
// δ = max |q(τ) − f(τ)| (convex hull). δ < L_i on every step means q's clearance is positive
// everywhere; otherwise each step with L_i <= δ is retried with the control points of the
// difference over that step alone. The position control points of q must also lie in the scene
// bounds (the clearance ignores them). A certified segment is truly free, so the checker's march
// would find no interval on it either; every other segment is marched with the checker's own
// code, so the result is exactly the checker's. Durations may differ (time enlargement scales all
// of them): the comparison is in normalized time.
//
// Half-spaces. A segment that no remembered march certifies is then tried with the separating
// half-spaces of the obstacles near it (Bernstein control points of sub-parts against each
// obstacle's supporting plane, src/collision/half_space_certificate.h): that certificate keeps
// working where the curve passes an obstacle at millimetres, where the march steps by the
// clearance. It also vouches only for truly free segments; the rest is marched.
//
// Bounds are the checker's own lower bounds less kBoundMarginM, which covers the analytic
// clearance's documented agreement with the exact distance (1e-6 m) and rounding. A step forced
// to the checker's min_step_m (a grazing sample) gets a bound <= 0 and never certifies. Not
// thread-safe (it remembers); make one per sequence.

#include <cstddef>
#include <vector>

#include "ompl_kino_ro/collision/trajectory_checker.h"
#include "ompl_kino_ro/core/piecewise_trajectory.h"

namespace ompl_kino_ro::collision {

/// Tallies of IncrementalChecker::collisionIntervals() calls (for studies and tests).
struct IncrementalCheckCounts {
  long certified_segments = 0;             ///< certified free without marching (either certificate)
  long half_space_certified_segments = 0;  ///< of those, by the half-space certificate
  long marched_segments = 0;               ///< marched by the checker
};

class IncrementalChecker {
 public:
  /// Subtracted from every clearance bound (m): see the header comment.
  static constexpr double kBoundMarginM = 1e-5;

  /// Uses the world, options and march of `checker`, which must outlive this object.
  /// `half_space_certificate`: try the half-space certificate before marching (see above).
  explicit IncrementalChecker(const TrajectoryChecker& checker, bool half_space_certificate = false);

  /// Exactly checker.collisionIntervals(t). Throws what the checker throws on invalid input.
  std::vector<CollisionInterval> collisionIntervals(const core::PiecewiseTrajectory& t);

  /// True if segment `k` of a trajectory is certainly free by the remembered segment k (false:
  /// no verdict, e.g. nothing remembered).
  bool certifiesFree(std::size_t k, const core::PolySegment& s) const;

  const IncrementalCheckCounts& counts() const { return counts_; }

 private:
  struct Step {
    double tau_a, tau_b;  ///< normalized time span
    double bound;         ///< m, lower bound on the remembered curve's clearance on the span
  };
  struct Memory {
    bool valid = false;
    core::PolySegment::Coefficients scaled;  ///< coefficients in τ
    std::vector<Step> steps;
    double min_bound = 0.0;
  };
  const TrajectoryChecker& checker_;
  bool half_space_certificate_;
  std::vector<ObstacleHalfSpace> planes_;  ///< the half-space certificate's scratch
  std::vector<Memory> memory_;
  IncrementalCheckCounts counts_;
};

}  // namespace ompl_kino_ro::collision
