#pragma once
// Back-end baseline "Base 2" (paper §IV-D, Table II): Liu / Bry et al. — minimum-jerk spline
// through the front-end's waypoints with its time allocation. Every internal junction
// position is fixed to the front-end's, v and a are free, λs = 1, no resemblance, no attracting
// points. If the result collides, every colliding piece is split in half and the new waypoint is
// the front-end's position at the split time; repeated within `max_iterations` solves. A
// collision-free result over the limits gets its durations enlarged with fixed boundary states.
//
// @par External documentation
// C. Richter, A. Bry, N. Roy, "Polynomial Trajectory Planning for Aggressive Quadrotor Flight in
// Dense Indoor Environments", ISRR 2013; S. Liu et al., "Search-based motion planning for quadrotors
// using linear quadratic minimum time control", IROS 2017.

#include <memory>

#include "ompl_kino_ro/collision/trajectory_checker.h"
#include "ompl_kino_ro/collision/world.h"
#include "ompl_kino_ro/dynamics/triple_integrator.h"
#include "ompl_kino_ro/optimization/refine_result.h"
#include "ompl_kino_ro/optimization/solve_loop_options.h"
#include "ompl_kino_ro/optimization/trajectory_refiner.h"

namespace ompl_kino_ro::optimization {

struct Base2Options {
  /// QP solves at most 30, splits and enlargements included (the authors' value, docs/reference.md).
  SolveLoopOptions loop{30};
  /// A piece shorter than this (s) is not split again: with waypoints ever closer together the
  /// minimum-jerk spline can oscillate, collide in more places and make the piece count explode.
  /// When no colliding piece can be split, the method gives up (kNoImprovement).
  double min_piece_s = 0.1;

  /// Throws std::invalid_argument unless the loop is valid and min_piece_s > 0.
  void validate() const;
};

class Base2Refiner : public TrajectoryRefiner {
 public:
  Base2Refiner(std::shared_ptr<const collision::World> world, const dynamics::DynamicLimits& limits, double rho,
               const Base2Options& options = {});
  RefineResult refine(const core::PiecewiseTrajectory& front_end) const override;
  std::string name() const override;
  const Base2Options& options() const { return options_; }

 private:
  std::shared_ptr<const collision::World> world_;
  collision::TrajectoryChecker checker_;
  dynamics::DynamicLimits limits_;
  Base2Options options_;
};

}  // namespace ompl_kino_ro::optimization
