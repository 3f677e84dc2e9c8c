#pragma once
// A back-end refiner (any optimization::TrajectoryRefiner: ProposedRefiner, Base1Refiner, Base2Refiner) as an
// ompl::base::Planner, so that ompl::tools::Benchmark can compare the refiners on one fixed front-end trajectory like
// planners (the `bench --suite backend` study).
//
// solve() refines the input trajectory once (the termination condition is not polled: a refine
// takes milliseconds), re-validates the result independently (evaluation::TrajectoryValidator, with
// the problem's start and goal states) and publishes it as an adapters::TrajectoryPath:
//  - refiner success and validation passed: an exact solution (EXACT_SOLUTION);
//  - refiner success but validation failed: an approximate solution (APPROXIMATE_SOLUTION), never
//    an exact one;
//  - refiner failure (it returns its input): no solution, status ABORT.
// Planner-data properties (Benchmark run columns): "refine time REAL" (s, the refiner's own wall
// time), "iterations INTEGER" (QP solves), "refine success BOOLEAN", "independent check BOOLEAN",
// "refine status TEXT", "input length REAL", "input jerk integral REAL", "input segments INTEGER".

#include <ompl/base/Planner.h>
#include <ompl/control/SpaceInformation.h>
#include <memory>
#include <string>

#include "ompl_kino_ro/collision/world.h"
#include "ompl_kino_ro/core/piecewise_trajectory.h"
#include "ompl_kino_ro/dynamics/derivative_limits.h"
#include "ompl_kino_ro/optimization/refine_result.h"
#include "ompl_kino_ro/optimization/trajectory_refiner.h"

namespace ompl_kino_ro::adapters {

class RefinerPlanner : public ::ompl::base::Planner {
 public:
  /// The planner is named after the refiner (TrajectoryRefiner::name()). `world` and `limits` are
  /// those the result is validated against (the planning world); `rho` is the TrajectoryPath's ρ.
  /// Throws std::invalid_argument for a null refiner or world.
  RefinerPlanner(const ::ompl::control::SpaceInformationPtr& si,
                 std::shared_ptr<const optimization::TrajectoryRefiner> refiner,
                 std::shared_ptr<const collision::World> world, const dynamics::DynamicLimits& limits, double rho);

  /// The fixed front-end trajectory every solve() refines (from the problem's start to its goal).
  void setInput(core::PiecewiseTrajectory input) { input_ = std::move(input); }
  const core::PiecewiseTrajectory& input() const { return input_; }

  ::ompl::base::PlannerStatus solve(const ::ompl::base::PlannerTerminationCondition& ptc) override;
  void clear() override;
  void getPlannerData(::ompl::base::PlannerData& data) const override;

  /// The last solve()'s refiner result and the independent check's verdict.
  const optimization::RefineResult& lastResult() const { return last_; }
  bool lastValidated() const { return last_valid_; }

 private:
  std::shared_ptr<const optimization::TrajectoryRefiner> refiner_;
  std::shared_ptr<const collision::World> world_;
  dynamics::DynamicLimits limits_;
  double rho_;
  core::PiecewiseTrajectory input_;
  optimization::RefineResult last_;
  bool solved_ = false, last_valid_ = false;
};

}  // namespace ompl_kino_ro::adapters
