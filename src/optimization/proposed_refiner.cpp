#include "ompl_kino_ro/optimization/proposed_refiner.h"

#include <algorithm>
#include <chrono>
#include <stdexcept>
#include <vector>

#include "optimization/attracting_points.h"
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
  // Last attracting time per piece in the current pass (a new point when the piece has
  // none yet or more than window_s of collision has passed).
  std::vector<double> last_point(front.size());

  core::PiecewiseTrajectory candidate;
  bool interrupted = false;
  const SolveLoopResult r =
      solveUntilFeasible(qp, checker_, limits_, o.loop, candidate,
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
                           std::fill(last_point.begin(), last_point.end(), -1e300);
                           int added = 0;
                           for (const collision::CollisionInterval& c : intervals) {
                             for (double t = c.t_entry; t <= c.t_exit; t += o.sample_dt_s) {
                               const auto [k, local] = traj.locate(t);
                               if (t - last_point[k] <= o.window_s) continue;
                               last_point[k] = t;
                               const double Tk = q.durations()[k];
                               // Same time instance on the front-end (normalized: durations may have been enlarged).
                               const Eigen::Vector3d p_r = front[k].position(local / Tk * front[k].duration);
                               const Eigen::Vector3d p_c = traj.position(t);
                               AttractingPoint ap;
                               ap.piece = static_cast<int>(k);
                               ap.position = mirroredAttractingPosition(p_r, p_c);
                               ap.t_begin = std::max(0.0, local - o.window_s);
                               ap.t_end = std::min(Tk, local + o.window_s);
                               if (!(ap.t_end > ap.t_begin)) continue;
                               q.addAttractingPoint(ap);
                               ++added;
                             }
                           }
                           return added > 0;
                         });
  result.iterations = r.iterations;
  result.enlargements = r.enlargements;
  result.attracting_points = static_cast<int>(qp.attractingPoints().size());
  result.status = interrupted ? RefineStatus::kInterrupted : toRefineStatus(r.status);
  if (r.status == SolveLoopStatus::kFeasible) {
    result.success = true;
    result.trajectory = std::move(candidate);
  }
  return finish();
}

}  // namespace ompl_kino_ro::optimization
