#pragma once
// Internal: the iterative process shared by the regional optimizer, the refiner and the baselines
// (paper Alg. 3 and §III-D "Iterative Optimization Process"):
//
//   repeat: closed-form solve -> check collisions (continuous checker) ->
//     colliding:          ask the caller to adjust the problem (add attracting points, split, ...)
//     free, over limits:  enlarge every duration by `enlarge_factor`, boundary states kept, re-solve
//     free, within limits: done (the first feasible iterate is returned; the authors' later code differs here,
//     docs/reference.md)
//
// Each solve counts as one iteration (the reference's getIterationTimes()).

#include <utility>
#include <vector>

#include "ompl_kino_ro/collision/trajectory_checker.h"
#include "ompl_kino_ro/core/piecewise_trajectory.h"
#include "ompl_kino_ro/dynamics/derivative_limits.h"
#include "ompl_kino_ro/optimization/solve_loop_options.h"
#include "ompl_kino_ro/optimization/spline_qp.h"

namespace ompl_kino_ro::optimization {

enum class SolveLoopStatus {
  kFeasible,       ///< collision-free and within the limits
  kMaxIterations,  ///< the iteration budget ran out
  kStopped,        ///< the caller declined to adjust a colliding iterate
  kSolveFailed,    ///< the QP was not positive definite
  kLimitsNotMet,   ///< collision-free, but still over the limits after max_enlargements
};

const char* toString(SolveLoopStatus s);

struct SolveLoopResult {
  SolveLoopStatus status = SolveLoopStatus::kMaxIterations;
  int iterations = 0;
  int enlargements = 0;
};

/// Runs the loop on a configured `qp`. `candidate` receives the last iterate.
/// `intervals_of(const core::PiecewiseTrajectory& candidate) -> std::vector<collision::CollisionInterval>`
/// gives the collision intervals of an iterate (global times; empty = free).
/// `on_collision(const core::PiecewiseTrajectory& candidate,
///               const std::vector<collision::CollisionInterval>& intervals /* global times */,
///               SplineQP& qp) -> bool` adjusts the problem and returns false to stop.
/// `repair_limits(core::PiecewiseTrajectory& candidate) -> bool` may first try to bring a free
/// iterate over the limits within them without a re-solve (true: `candidate` is now feasible and
/// returned; counts as an enlargement); false falls back to enlarging the durations.
template <class IntervalsOf, class OnCollision, class RepairLimits>
SolveLoopResult solveUntilFeasibleWith(SplineQP& qp, IntervalsOf&& intervals_of, const dynamics::DynamicLimits& limits,
                                       const SolveLoopOptions& options, core::PiecewiseTrajectory& candidate,
                                       OnCollision&& on_collision, RepairLimits&& repair_limits) {
  SolveLoopResult r;
  while (r.iterations < options.max_iterations) {
    ++r.iterations;
    if (!qp.solve()) {
      r.status = SolveLoopStatus::kSolveFailed;
      return r;
    }
    candidate = qp.trajectory();
    const std::vector<collision::CollisionInterval> intervals =
        intervals_of(static_cast<const core::PiecewiseTrajectory&>(candidate));
    if (intervals.empty()) {
      if (dynamics::withinLimits(candidate, limits)) {
        r.status = SolveLoopStatus::kFeasible;
        return r;
      }
      if (r.enlargements >= options.max_enlargements) {
        r.status = SolveLoopStatus::kLimitsNotMet;
        return r;
      }
      if (repair_limits(candidate)) {
        ++r.enlargements;
        r.status = SolveLoopStatus::kFeasible;
        return r;
      }
      qp.scaleDurations(options.enlarge_factor);
      ++r.enlargements;
      continue;
    }
    if (!on_collision(static_cast<const core::PiecewiseTrajectory&>(candidate), intervals, qp)) {
      r.status = SolveLoopStatus::kStopped;
      return r;
    }
  }
  r.status = SolveLoopStatus::kMaxIterations;
  return r;
}

/// The loop with plain duration enlargement on a limit violation.
template <class IntervalsOf, class OnCollision>
SolveLoopResult solveUntilFeasibleWith(SplineQP& qp, IntervalsOf&& intervals_of, const dynamics::DynamicLimits& limits,
                                       const SolveLoopOptions& options, core::PiecewiseTrajectory& candidate,
                                       OnCollision&& on_collision) {
  return solveUntilFeasibleWith(qp, std::forward<IntervalsOf>(intervals_of), limits, options, candidate,
                                std::forward<OnCollision>(on_collision),
                                [](const core::PiecewiseTrajectory&) { return false; });
}

/// The loop with every iterate marched by `checker` (TrajectoryChecker::collisionIntervals).
template <class OnCollision>
SolveLoopResult solveUntilFeasible(SplineQP& qp, const collision::TrajectoryChecker& checker,
                                   const dynamics::DynamicLimits& limits, const SolveLoopOptions& options,
                                   core::PiecewiseTrajectory& candidate, OnCollision&& on_collision) {
  return solveUntilFeasibleWith(
      qp, [&checker](const core::PiecewiseTrajectory& c) { return checker.collisionIntervals(c); }, limits, options,
      candidate, std::forward<OnCollision>(on_collision));
}

}  // namespace ompl_kino_ro::optimization
