#include "ompl_kino_ro/optimization/base1_homotopy.h"

#include <stdexcept>

#include "ompl_kino_ro/optimization/spline_qp.h"
#include "optimization/refine_support.h"

namespace ompl_kino_ro::optimization {

Base1Refiner::Base1Refiner(std::shared_ptr<const collision::World> world, const dynamics::DynamicLimits& limits,
                           double rho, const Base1Options& options)
    : world_(std::move(world)),
      checker_((checkRefinerArguments("Base1Refiner", world_, limits, rho, options.loop), options.validate(), world_)),
      limits_(limits),
      options_(options) {}

void Base1Options::validate() const {
  loop.validate();
  if (!(w_first > 0.0 && w_first < 100.0) || !(w_step > 0.0))
    throw std::invalid_argument("Base1Refiner: need 0 < w_first < 100 and w_step > 0");
}

std::string Base1Refiner::name() const { return options_.include_identity ? "Base1_ref" : "Base1"; }

RefineResult Base1Refiner::refine(const core::PiecewiseTrajectory& front_end) const {
  const RefineClock clock;
  RefineResult result;
  result.trajectory = front_end;
  result.status = checkRefineInput(front_end);
  if (result.status == RefineStatus::kSuccess) {
    result.status = RefineStatus::kNoImprovement;
    SolveLoopOptions loop = options_.loop;
    loop.max_iterations = 1 + loop.max_enlargements;  // one solve, then enlargements only
    SplineQP qp;
    core::PiecewiseTrajectory candidate;
    const double w_end = options_.include_identity ? 100.0 + 1e-9 : 100.0 - 1e-9;
    for (double w = options_.w_first; w < w_end; w += options_.w_step) {
      qp.reset(front_end);
      qp.setWeights({100.0 - w, w, 0.0});
      const SolveLoopResult r =
          solveUntilFeasible(qp, checker_, limits_, loop, candidate,
                             [](const core::PiecewiseTrajectory&, const std::vector<collision::CollisionInterval>&,
                                SplineQP&) { return false; });  // no obstacle information
      result.iterations += r.iterations;
      if (r.status == SolveLoopStatus::kFeasible) {
        result.success = true;
        result.status = RefineStatus::kSuccess;
        result.enlargements = r.enlargements;
        result.trajectory = std::move(candidate);
        break;
      }
      if (r.status == SolveLoopStatus::kSolveFailed) {
        result.status = RefineStatus::kSolveFailed;
        break;
      }
    }
  }
  clock.stop(result);
  return result;
}

}  // namespace ompl_kino_ro::optimization
