#include "ompl_kino_ro/optimization/proposed_refiner.h"

#include <algorithm>
#include <chrono>
#include <stdexcept>
#include <vector>

#include "ompl_kino_ro/collision/incremental_checker.h"
#include "optimization/attracting_points.h"
#include "optimization/clearance_step.h"
#include "optimization/refine_support.h"

namespace ompl_kino_ro::optimization {

ProposedRefiner::ProposedRefiner(std::shared_ptr<const collision::World> world, const dynamics::DynamicLimits& limits,
                                 double rho, const ProposedRefinerOptions& options)
    : world_(std::move(world)),
      checker_(
          (checkRefinerArguments("ProposedRefiner", world_, limits, rho, options.loop), options.validate(), world_)),
      limits_(limits),
      rho_(rho),
      options_(options) {}

void ProposedRefinerOptions::validate() const {
  loop.validate();
  clearance.validate();
  if (!(window_s > 0.0) || !(sample_dt_s > 0.0))
    throw std::invalid_argument("ProposedRefiner: window_s and sample_dt_s must be > 0");
  if (!(weights.resemblance > 0.0) || !(weights_after_collision.resemblance > 0.0))
    throw std::invalid_argument("ProposedRefiner: the resemblance weights must be > 0 (the QP needs them)");
}

RefineResult ProposedRefiner::refine(const core::PiecewiseTrajectory& front_end) const { return refine(front_end, {}); }

RefineResult ProposedRefiner::refine(const core::PiecewiseTrajectory& front_end,
                                     const std::function<bool()>& should_stop) const {
  const auto t0 = std::chrono::steady_clock::now();
  RefineResult result;
  result.trajectory = front_end;
  auto finish = [&]() {
    result.time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return result;
  };
  result.status = checkRefineInput(front_end);
  if (result.status != RefineStatus::kSuccess) return finish();
  const ProposedRefinerOptions& o = options_;
  const std::vector<core::PolySegment>& front = front_end.segments();

  SplineQP qp;
  qp.reset(front);  // §8.1: one piece per segment, front-end durations, target = front-end
  qp.setWeights(o.weights);
  bool switched = false;

  // Consecutive iterates differ little away from their new attracting points: those segments are
  // certified by their distance to the last marched free one (same intervals as a full march).
  collision::IncrementalChecker incremental(checker_);
  if (o.incremental_check && o.remember_front_end) incremental.collisionIntervals(front_end);
  auto intervals_of = [&](const core::PiecewiseTrajectory& c) {
    return o.incremental_check ? incremental.collisionIntervals(c) : checker_.collisionIntervals(c);
  };

  core::PiecewiseTrajectory candidate;
  bool interrupted = false;
  const SolveLoopResult r =
      solveUntilFeasibleWith(qp, intervals_of, limits_, o.loop, candidate,
                             [&](const core::PiecewiseTrajectory& traj,
                                 const std::vector<collision::CollisionInterval>& intervals, SplineQP& q) {
                               if (should_stop && should_stop()) {
                                 interrupted = true;
                                 return false;
                               }
                               if (!switched) {
                                 q.setWeights(o.weights_after_collision);
                                 switched = true;
                               }
                               // docs/reference.md §8.2: P_r = the front-end at the same normalized time of the same
                               // piece.
                               return addMirroredPoints(traj, intervals, front, o.window_s, o.sample_dt_s, q) > 0;
                             });
  result.iterations = r.iterations;
  result.enlargements = r.enlargements;
  result.attracting_points = static_cast<int>(qp.attractingPoints().size());
  result.status = interrupted ? RefineStatus::kInterrupted : toRefineStatus(r.status);
  if (r.status == SolveLoopStatus::kFeasible) {
    result.success = true;
    result.trajectory = std::move(candidate);
  }
  ClearanceStepInput clearance_input{&checker_, limits_, rho_, o.loop, o.window_s, o.sample_dt_s};
  applyClearanceStep(result, clearance_input, o.clearance);
  return finish();
}

}  // namespace ompl_kino_ro::optimization
