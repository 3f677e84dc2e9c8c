#pragma once
// The result type shared by the back-end refiners (ProposedRefiner, Base1Refiner,
// Base2Refiner): same fields, same meaning, so one study compares them row by row.

#include <memory>

#include "ompl_kino_ro/collision/world.h"
#include "ompl_kino_ro/core/piecewise_trajectory.h"
#include "ompl_kino_ro/dynamics/triple_integrator.h"

namespace ompl_kino_ro::optimization {

enum class RefineStatus {
  kSuccess,
  kInvalidInput,    ///< empty trajectory, a non-finite coefficient or a duration <= 0
  kTooFewSegments,  ///< one segment: no internal junction to optimize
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
  int iterations = 0;   ///< QP solves
  double time_s = 0.0;  ///< wall time of refine()
  RefineStatus status = RefineStatus::kInvalidInput;
  int enlargements = 0;       ///< time enlargements in the returned iterate
  int attracting_points = 0;  ///< attracting-point tuples at the end (Proposed)
};

}  // namespace ompl_kino_ro::optimization
