#include "ompl_kino_ro/optimization/proposed_refiner.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "ompl_kino_ro/collision/incremental_checker.h"
#include "ompl_kino_ro/collision/sampled_collision_search.h"
#include "ompl_kino_ro/dynamics/derivative_limits.h"
#include "optimization/attracting_points.h"
#include "optimization/clearance_step.h"
#include "optimization/refine_support.h"
#include "optimization/rest_time_scaling.h"
#include "optimization/solve_loop.h"

namespace ompl_kino_ro::optimization {
namespace {

collision::TrajectoryCheckOptions iterateCheckOptions(const ProposedRefinerOptions& o) {
  collision::TrajectoryCheckOptions c;
  c.exit_step_m = o.exit_step_m;
  return c;
}

}  // namespace

ProposedRefiner::ProposedRefiner(std::shared_ptr<const collision::World> world, const dynamics::DynamicLimits& limits,
                                 double rho, const ProposedRefinerOptions& options)
    : world_(std::move(world)),
      checker_(
          (checkRefinerArguments("ProposedRefiner", world_, limits, rho, options.loop), options.validate(), world_),
          iterateCheckOptions(options)),
      limits_(limits),
      rho_(rho),
      options_(options) {}

void ProposedRefinerOptions::validate() const {
  loop.validate();
  clearance.validate();
  if (!(window_s > 0.0) || !(sample_dt_s > 0.0))
    throw std::invalid_argument("ProposedRefiner: window_s and sample_dt_s must be > 0");
  if (!(max_piece_s >= 0.0) || !std::isfinite(max_piece_s) || !(exit_step_m >= 0.0) || !std::isfinite(exit_step_m))
    throw std::invalid_argument("ProposedRefiner: max_piece_s and exit_step_m must be finite and >= 0");
  if (!(normal_push_m >= 0.0) || !std::isfinite(normal_push_m))
    throw std::invalid_argument("ProposedRefiner: normal_push_m must be finite and >= 0");
  if (!(weights.resemblance > 0.0) || !(weights_after_collision.resemblance > 0.0))
    throw std::invalid_argument("ProposedRefiner: the resemblance weights must be > 0 (the QP needs them)");
}

RefineResult ProposedRefiner::refine(const core::PiecewiseTrajectory& front_end) const { return refine(front_end, {}); }

RefineResult ProposedRefiner::refine(const core::PiecewiseTrajectory& front_end,
                                     const std::function<bool()>& should_stop) const {
  const RefineClock clock;
  RefineResult result;
  result.trajectory = front_end;
  auto finish = [&]() {
    clock.stop(result);
    return result;
  };
  result.status = checkRefineInput(front_end);
  if (result.status != RefineStatus::kSuccess) return finish();
  const ProposedRefinerOptions& o = options_;
  const core::PiecewiseTrajectory split = o.max_piece_s > 0.0 ? subdivided(front_end, o.max_piece_s) : front_end;
  const std::vector<core::PolySegment>& front = split.segments();

  SplineQP qp;
  qp.reset(front);  // §8.1: one piece per segment, front-end durations, target = front-end
  qp.setWeights(o.weights);
  bool switched = false;

  // Consecutive iterates differ little away from their new attracting points: those segments are
  // certified by their distance to the last marched free one (same intervals as a full march).
  collision::IncrementalChecker incremental(checker_, o.half_space_certificate);
  if (o.incremental_check && o.remember_front_end) incremental.collisionIntervals(split);
  collision::SampledSearchMemory sampled_memory;
  auto intervals_of = [&](const core::PiecewiseTrajectory& c) {
    if (o.sampled_collision_search) {
      std::vector<collision::CollisionInterval> found =
          collision::sampledCollisionIntervals(*world_, c, o.sample_dt_s, &sampled_memory);
      if (!found.empty()) return found;  // proven colliding: no certified march needed
      // Over the limits it is enlarged and re-solved anyway; only an iterate that can be returned is certified.
      if (o.certify_only_within_limits && !dynamics::withinLimits(c, limits_)) return found;
    }
    return o.incremental_check ? incremental.collisionIntervals(c) : checker_.collisionIntervals(c);
  };

  core::PiecewiseTrajectory candidate;
  bool interrupted = false;
  auto on_collision = [&](const core::PiecewiseTrajectory& traj,
                          const std::vector<collision::CollisionInterval>& intervals, SplineQP& q) {
    if (should_stop && should_stop()) {
      interrupted = true;
      return false;
    }
    if (!switched) {
      q.setWeights(o.weights_after_collision);
      switched = true;
    }
    // docs/reference.md §8.2: P_r = the front-end at the same normalized time of the same piece.
    return addMirroredPoints(traj, intervals, front, o.window_s, o.sample_dt_s, q,
                             {o.later_mirror_rule, o.carry_windows, world_.get(), o.normal_push_m}) > 0;
  };
  SolveLoopResult r;
  try {
    auto repair_limits = [&](core::PiecewiseTrajectory& c) {
      if (!o.time_scale_at_rest || !timeScaleAtRest(c, limits_)) return false;
      // The slowed iterate is returned as it is: certify its path, which intervals_of skipped when
      // it only sampled an iterate over the limits.
      return !(o.sampled_collision_search && o.certify_only_within_limits) || checker_.collisionIntervals(c).empty();
    };
    r = solveUntilFeasibleWith(qp, intervals_of, limits_, o.loop, candidate, on_collision, repair_limits);
  } catch (const std::runtime_error&) {
    // The checker refuses an absurd iterate (more than 10^7 samples on one segment): no refinement.
    r.status = SolveLoopStatus::kSolveFailed;
  }
  result.iterations = r.iterations;
  result.enlargements = r.enlargements;
  result.attracting_points = static_cast<int>(qp.attractingPoints().size());
  result.status = interrupted ? RefineStatus::kInterrupted : toRefineStatus(r.status);
  if (r.status == SolveLoopStatus::kFeasible) {
    result.success = true;
    result.trajectory = std::move(candidate);
  }
  ClearanceStepInput clearance_input{&checker_, limits_, rho_, o.loop, o.window_s, o.sample_dt_s, &should_stop};
  applyClearanceStep(result, clearance_input, o.clearance);
  return finish();
}

}  // namespace ompl_kino_ro::optimization
