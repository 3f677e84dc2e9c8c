#pragma once
// The result type shared by the back-end refiners (Refiner = "Proposed", Base1Refiner,
// Base2Refiner, Base3Refiner): same fields, same meaning, so one study compares them row by row.

#include <memory>

#include "ompl_kino_ro/core/piecewise_trajectory.h"
#include "ompl_kino_ro/dynamics/triple_integrator.h"
#include "ompl_kino_ro/optimization/solve_loop.h"
#include "ompl_kino_ro/world/world.h"

namespace ompl_kino_ro::optimization {

enum class RefineStatus {
  kSuccess,
  kInvalidInput,    ///< empty trajectory, a non-finite coefficient or a duration <= 0
  kTooFewSegments,  ///< one segment: no internal junction to optimize (notes §8.1)
  kMaxIterations,   ///< iteration budget spent without a feasible iterate
  kSolveFailed,     ///< a QP was not positive definite
  kLimitsNotMet,    ///< collision-free, but over the limits after the allowed time enlargements
  kNoImprovement,   ///< the method had nothing left to try (e.g. Base 1's last weight)
};

const char* toString(RefineStatus s);

struct RefineResult {
  bool success = false;
  /// The refined trajectory, collision-free and within the limits; == the input on failure.
  core::PiecewiseTrajectory trajectory;
  int iterations = 0;   ///< QP solves (Base 3: objective evaluations)
  double time_s = 0.0;  ///< wall time of refine()
  RefineStatus status = RefineStatus::kInvalidInput;
  int enlargements = 0;       ///< time enlargements in the returned iterate
  int attracting_points = 0;  ///< attracting-point tuples at the end (Proposed)
  /// Build time (s) of the distance field the refiner needs before it can run, not part of
  /// time_s (Base 3; 0 for the refiners without one).
  double distance_field_time_s = 0.0;
};

/// Common input check: kSuccess if `t` can be refined, else the reason.
RefineStatus checkRefineInput(const core::PiecewiseTrajectory& t);

/// Constructor checks shared by the refiners: throws std::invalid_argument naming `who` on a null
/// world, invalid limits, rho <= 0, or loop options that cannot work.
void checkRefinerArguments(const char* who, const std::shared_ptr<const world::World>& world,
                           const dynamics::DynamicLimits& limits, double rho, int max_iterations, double enlarge_factor,
                           int max_enlargements);

/// The refine status of a finished solve loop.
RefineStatus toRefineStatus(SolveLoopStatus s);

}  // namespace ompl_kino_ro::optimization
