#pragma once
// The result type shared by the back-end refiners (ProposedRefiner, Base1Refiner, Base2Refiner,
// Base3Refiner): same fields, same meaning, so one study compares them row by row.

#include <memory>

#include "ompl_kino_ro/collision/world.h"
#include "ompl_kino_ro/core/piecewise_trajectory.h"
#include "ompl_kino_ro/dynamics/triple_integrator.h"
#include "ompl_kino_ro/optimization/clearance_options.h"

namespace ompl_kino_ro::optimization {

enum class RefineStatus {
  kSuccess,
  kInvalidInput,    ///< empty trajectory, a non-finite coefficient or a duration <= 0
  kTooFewSegments,  ///< one segment: no internal junction to optimize
  kMaxIterations,   ///< iteration budget spent without a feasible iterate
  kSolveFailed,     ///< a QP was not positive definite
  kLimitsNotMet,    ///< collision-free, but over the limits after the allowed time enlargements
  kNoImprovement,   ///< the method had nothing left to try (e.g. Base 1's last weight)
  kInterrupted,     ///< the caller's stop condition fired between iterations (ProposedRefiner)
};

const char* toString(RefineStatus s);

struct RefineResult {
  bool success = false;
  /// The refined trajectory, collision-free and within the limits; == the input on failure.
  core::PiecewiseTrajectory trajectory;
  int iterations = 0;       ///< QP solves (Base 3: objective evaluations)
  double time_s = 0.0;      ///< wall time of refine()
  double cpu_time_s = 0.0;  ///< CPU time of the calling thread in refine() (less preemption than time_s)
  RefineStatus status = RefineStatus::kInvalidInput;
  int enlargements = 0;       ///< time enlargements in the returned iterate
  int attracting_points = 0;  ///< attracting-point tuples at the end (Proposed)
  /// Build time (s) of the distance field the refiner needs before it can run, not part of
  /// time_s (Base 3; 0 for the refiners without one).
  double distance_field_time_s = 0.0;
  ClearanceReport clearance;  ///< the clearance step (Proposed, when enabled)
};

}  // namespace ompl_kino_ro::optimization
