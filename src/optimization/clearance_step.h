#pragma once
// Internal: the refiner's clearance step (docs/optimizer.md, "Clearance step").
//
// Starting from a feasible trajectory (split into short pieces), each round samples the clearance
// along it, finds for every sample the free place it can reach sideways inside the scene's bounds
// (the local target, localClearanceTarget), and where a sample is short of its target sets up a QP
// whose reference is the trajectory and whose attracting points shift it smoothly (blended
// raised-cosine bumps in time) towards the targets, every point kept 2 cm inside the bounds; then
// solves until feasible again (collisions repaired with the back-end's mirrored rule about the last
// accepted iterate; over the limits, every duration stretched by 1 %, a few times at most). An
// iterate is taken when it is collision-free by the continuous checker, within the limits and the
// cost budget, and better: a least clearance (continuous, to 0.1 mm) not below the input's that
// either rises by 1 mm over the last taken iterate's, or drops by at most 1 mm while the total
// shortfall shrinks. A round that
// yields no such iterate is retried with half the shift, a taken one lets the next ask for twice
// as much (up to the full shift). The last taken iterate is returned, the input if none: the
// returned least clearance is never below the input's (to 0.1 mm).
// Units: m, s. Clearances are for the checker's world.

#include <Eigen/Core>
#include <functional>

#include "ompl_kino_ro/collision/trajectory_checker.h"
#include "ompl_kino_ro/collision/world.h"
#include "ompl_kino_ro/core/piecewise_trajectory.h"
#include "ompl_kino_ro/dynamics/triple_integrator.h"
#include "ompl_kino_ro/optimization/clearance_options.h"
#include "ompl_kino_ro/optimization/refine_result.h"
#include "ompl_kino_ro/optimization/solve_loop_options.h"
#include "ompl_kino_ro/optimization/spline_qp.h"

namespace ompl_kino_ro::optimization {

/// The free place a trajectory point p can reach sideways, and the clearance there.
struct ClearanceTarget {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  double clearance_m = 0.0;  ///< world.clearance(position), <= target_m unless p already had more
};

/// Projected gradient ascent of world.clearance from p in the plane normal to `tangent` (a unit
/// vector, or zero for "any direction"), each step projected into the bounds shrunk by 2 cm, until the clearance
/// reaches target_m or no step of at least 1 mm raises it (the middle of a gap narrower than 2 target_m). The result's
/// clearance is min(target_m, what the local free space gives) to the ascent's resolution, and >= the clearance at p.
/// The ascent moves at most 2 target_m from p.
ClearanceTarget localClearanceTarget(const collision::World& world, const Eigen::Vector3d& p,
                                     const Eigen::Vector3d& tangent, double target_m);

struct ClearanceStepInput {
  const collision::TrajectoryChecker* checker = nullptr;
  dynamics::DynamicLimits limits;
  double rho = 0.0;  ///< for the cost J = ∫(ρ + ½|j|²)dt
  /// The refiner's loop options; the step replaces max_iterations by its own budget and allows no
  /// time enlargement (an iterate over the limits makes the next round ask for half the shift).
  SolveLoopOptions loop;
  /// Collision repair: the back-end rule's window and candidate spacing (ProposedRefinerOptions).
  double window_s = 0.2;
  double sample_dt_s = 0.02;
  /// The caller's budget (null = none): polled before every round and every repair solve; true
  /// ends the step with the best iterate accepted so far.
  const std::function<bool()>* should_stop = nullptr;
};

/// The same curve with every segment split into equal parts of at most max_piece_s (s).
core::PiecewiseTrajectory subdivided(const core::PiecewiseTrajectory& t, double max_piece_s);

/// Runs the step from `trajectory` (feasible). On return `trajectory` holds the best accepted
/// iterate (split into pieces of at most options.max_piece_s), unchanged if none was better; its
/// least clearance is never below the input's (report.min_clearance_after_m >=
/// report.min_clearance_before_m, both TrajectoryChecker::minClearance at 0.1 mm resolution).
ClearanceReport improveClearance(core::PiecewiseTrajectory& trajectory, const ClearanceStepInput& input,
                                 const ClearanceOptions& options);

/// The refiners' use of the step (after their own loop, `result` as they would return it): from the
/// refined trajectory on success, else from the input when it is feasible (then an improved iterate
/// makes the result a success). Sets result.clearance; no-op when the step is off.
void applyClearanceStep(RefineResult& result, const ClearanceStepInput& input, const ClearanceOptions& options);

}  // namespace ompl_kino_ro::optimization
