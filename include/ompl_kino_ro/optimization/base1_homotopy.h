#pragma once
// Back-end baseline "Base 1" (paper §IV-D, Table II): TGK-Planner's "homotopy cost" refinement —
// the same free-junction QP with smoothness and resemblance only, no obstacle information
//. Weights (λs, λr) = (100 - w, w) for w = w_first, w_first + w_step, ... < 100: the
// first (smoothest) collision-free iterate is taken, durations enlarged with fixed boundary states
// if it is over the limits. w = 100 would reproduce the input exactly (λs = 0), which is the
// failure fallback, not a refinement, so the sweep stops before it.
//
// @par External documentation
// H. Ye, W. Xu, et al., "TGK-Planner: An Efficient Topology Guided Kinodynamic Planner for
// Autonomous Quadrotors", RA-L 2021; and the paper of this project, §IV-D.

#include <memory>

#include "ompl_kino_ro/collision/trajectory_checker.h"
#include "ompl_kino_ro/collision/world.h"
#include "ompl_kino_ro/dynamics/triple_integrator.h"
#include "ompl_kino_ro/optimization/refine_result.h"
#include "ompl_kino_ro/optimization/solve_loop_options.h"
#include "ompl_kino_ro/optimization/trajectory_refiner.h"

namespace ompl_kino_ro::optimization {

struct Base1Options {
  double w_first = 90.0;  ///< first resemblance weight of the sweep
  double w_step = 1.0;    ///< sweep step: 10 QPs before enlargements
  /// Also try w = 100 last, as the reference does. With λs = 0 that QP
  /// reproduces the input, so a feasible input then always "succeeds" unchanged: the paper's Base 1
  /// success rates count these. Off by default (a refinement that changes nothing is a failure
  /// here); `ompl_kino_ro bench` turns it on to compare with the paper's table.
  bool include_identity = false;
  /// Time enlargement of the first collision-free iterate (loop.max_iterations is not used: each
  /// weight gets one solve, then at most loop.max_enlargements enlargement re-solves).
  SolveLoopOptions loop;

  /// Throws std::invalid_argument unless 0 < w_first < 100, w_step > 0 and the loop is valid.
  void validate() const;
};

class Base1Refiner : public TrajectoryRefiner {
 public:
  Base1Refiner(std::shared_ptr<const collision::World> world, const dynamics::DynamicLimits& limits, double rho,
               const Base1Options& options = {});
  RefineResult refine(const core::PiecewiseTrajectory& front_end) const override;
  std::string name() const override;
  const Base1Options& options() const { return options_; }

 private:
  std::shared_ptr<const collision::World> world_;
  collision::TrajectoryChecker checker_;
  dynamics::DynamicLimits limits_;
  Base1Options options_;
};

}  // namespace ompl_kino_ro::optimization
