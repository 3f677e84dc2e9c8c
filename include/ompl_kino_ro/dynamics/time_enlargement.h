#pragma once
// Time enlargement on a limit violation (paper §III-B: "we increase τ* and recompute the
// polynomial coefficients"). The BVP is re-solved at a longer fixed duration with the same
// boundary states (never plain time scaling, which changes the boundary derivatives:
// docs/reference.md §1.6, §7.8).

#include "ompl_kino_ro/dynamics/bvp_steer.h"
#include "ompl_kino_ro/dynamics/derivative_limits.h"

namespace ompl_kino_ro::dynamics {

struct TimeEnlargementOptions {
  double factor = 1.1;  ///< T <- factor * T per step (> 1)
  int max_steps = 8;    ///< bounded number of re-solves
  static constexpr int kMaxSteps = 1000;

  /// Throws std::invalid_argument unless factor is finite and > 1 and 0 <= max_steps <= kMaxSteps.
  /// (enlargeUntilFeasible() itself only declines bad options: it is on the steer's hot path.)
  void validate() const;
};

/// From an optimal steer result that violates `limits`, re-solve at T·factor^k, k = 1..max_steps,
/// and return the first feasible one. Returns false (and leaves `result` unchanged) if none is
/// (also when T·factor^k overflows to inf).
/// A result that is already feasible is returned unchanged (true).
bool enlargeUntilFeasible(const KinoState& from, const KinoState& to, const SteerOptions& steer_options,
                          const DynamicLimits& limits, const TimeEnlargementOptions& options, SteerResult& result);

/// Steer, then enlarge time if needed: the optimal feasible edge or a failure status.
/// `feasible` tells whether the returned segment satisfies the limits.
SteerResult steerWithinLimits(const KinoState& from, const KinoState& to, const SteerOptions& steer_options,
                              const DynamicLimits& limits, const TimeEnlargementOptions& options, bool& feasible);

}  // namespace ompl_kino_ro::dynamics
