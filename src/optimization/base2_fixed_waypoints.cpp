#include "ompl_kino_ro/optimization/base2_fixed_waypoints.h"

#include <algorithm>
#include <stdexcept>
#include <vector>

#include "ompl_kino_ro/optimization/spline_qp.h"
#include "optimization/refine_support.h"

namespace ompl_kino_ro::optimization {
namespace {

// A piece of the QP as a part of a front-end segment: segment index and local time span.
struct Span {
  std::size_t segment;
  double t0, t1;
};

}  // namespace

Base2Refiner::Base2Refiner(std::shared_ptr<const collision::World> world, const dynamics::DynamicLimits& limits,
                           double rho, const Base2Options& options)
    : world_(std::move(world)),
      checker_((checkRefinerArguments("Base2Refiner", world_, limits, rho, options.loop), options.validate(), world_)),
      limits_(limits),
      options_(options) {}

void Base2Options::validate() const {
  loop.validate();
  if (!(min_piece_s > 0.0)) throw std::invalid_argument("Base2Refiner: min_piece_s must be > 0");
}

std::string Base2Refiner::name() const { return "Base2"; }

RefineResult Base2Refiner::refine(const core::PiecewiseTrajectory& front_end) const {
  const RefineClock clock;
  RefineResult result;
  result.trajectory = front_end;
  result.status = checkRefineInput(front_end);
  if (result.status == RefineStatus::kSuccess) {
    const auto& front = front_end.segments();
    std::vector<Span> spans;
    for (std::size_t i = 0; i < front.size(); ++i) spans.push_back({i, 0.0, front[i].duration});
    std::vector<core::PolySegment> reference;
    std::vector<char> split;
    SplineQP qp;
    core::PiecewiseTrajectory candidate;
    result.status = RefineStatus::kMaxIterations;
    while (result.iterations < options_.loop.max_iterations) {
      reference.clear();
      for (const Span& s : spans) reference.push_back(front[s.segment].subSegment(s.t0, s.t1));
      qp.reset(reference);
      qp.setWeights({1.0, 0.0, 0.0});
      for (int i = 1; i < qp.pieces(); ++i) qp.fixJunctionPosition(i, qp.junctionState(i).p);
      SolveLoopOptions loop = options_.loop;
      loop.max_iterations = options_.loop.max_iterations - result.iterations;
      split.assign(spans.size(), 0);
      const SolveLoopResult r =
          solveUntilFeasible(qp, checker_, limits_, loop, candidate,
                             [&](const core::PiecewiseTrajectory& traj,
                                 const std::vector<collision::CollisionInterval>& intervals, SplineQP&) {
                               for (const collision::CollisionInterval& c : intervals) {
                                 const std::size_t a = traj.locate(c.t_entry).first, b = traj.locate(c.t_exit).first;
                                 for (std::size_t k = a; k <= b; ++k) split[k] = 1;
                               }
                               return false;  // re-plan the waypoints outside the loop
                             });
      result.iterations += r.iterations;
      if (r.status != SolveLoopStatus::kStopped) {
        result.status = toRefineStatus(r.status);
        if (r.status == SolveLoopStatus::kFeasible) {
          result.success = true;
          result.enlargements = r.enlargements;
          result.trajectory = std::move(candidate);
        }
        break;
      }
      // Split every colliding piece at its middle; the new waypoint lies on the front-end.
      std::vector<Span> next;
      bool any = false;
      for (std::size_t k = 0; k < spans.size(); ++k) {
        const Span& s = spans[k];
        if (!split[k] || s.t1 - s.t0 < 2.0 * options_.min_piece_s) {
          next.push_back(s);
          continue;
        }
        any = true;
        const double mid = 0.5 * (s.t0 + s.t1);
        next.push_back({s.segment, s.t0, mid});
        next.push_back({s.segment, mid, s.t1});
      }
      if (!any) {
        result.status = RefineStatus::kNoImprovement;
        break;
      }
      spans.swap(next);
    }
  }
  clock.stop(result);
  return result;
}

}  // namespace ompl_kino_ro::optimization
