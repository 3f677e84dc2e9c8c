#pragma once
// Independent re-validation of a finished trajectory, sharing nothing with the planners' fast path
// (no grid, no clearance-certified marching, no conservative limit bounds):
//  - limits: exact maxima of |v|, |a|, |j| per segment (roots of the derivative of the squared
//    norm, dynamics::segmentMaxima), compared with the limits;
//  - collision: World::isFreeExact (FCL ground truth plus the bounds test) at sample times spaced
//    at most `max_time_step_s` (1 ms) apart and at most `max_arc_step_m` (1 mm) of arc apart
//    (step = min(1 ms, 1 mm / max speed of the segment)), endpoints included;
//  - continuity: p, v, a continuous across segment joints, and optionally the start and end
//    states equal to given states.
// The planners call it before reporting an exact solution; the benchmarks reuse it for every
// planner's output.

#include <memory>
#include <optional>
#include <string>

#include "ompl_kino_ro/collision/world.h"
#include "ompl_kino_ro/core/piecewise_trajectory.h"
#include "ompl_kino_ro/dynamics/derivative_limits.h"
#include "ompl_kino_ro/dynamics/triple_integrator.h"

namespace ompl_kino_ro::evaluation {

struct ValidationOptions {
  double max_time_step_s = 1e-3;       ///< s between collision samples, at most
  double max_arc_step_m = 1e-3;        ///< m of arc between collision samples, at most
  double limit_tolerance = 1e-9;       ///< relative slack on the limits (floating point only)
  double continuity_tolerance = 1e-6;  ///< on |Δp| (m), |Δv| (m/s), |Δa| (m/s^2) at joints and ends
};

struct ValidationReport {
  bool valid = false;   ///< all of the below
  bool finite = false;  ///< non-empty, finite coefficients, positive durations
  bool within_limits = false;
  bool collision_free = false;
  bool continuous = false;  ///< joints, and start / end if given
  dynamics::SegmentMaxima maxima;
  std::optional<double> first_collision_s;  ///< global time of the first colliding sample
  std::size_t samples = 0;                  ///< collision samples checked
  std::string message;                      ///< "" if valid, else the first failure in words
};

class TrajectoryValidator {
 public:
  TrajectoryValidator(std::shared_ptr<const collision::World> world, const dynamics::DynamicLimits& limits,
                      const ValidationOptions& options = {});

  ValidationReport validate(const core::PiecewiseTrajectory& t) const;
  /// Also requires the trajectory to start at `start` and end at `goal` (p, v, a).
  ValidationReport validate(const core::PiecewiseTrajectory& t, const dynamics::KinoState& start,
                            const dynamics::KinoState& goal) const;

 private:
  ValidationReport run(const core::PiecewiseTrajectory& t, const dynamics::KinoState* start,
                       const dynamics::KinoState* goal) const;

  std::shared_ptr<const collision::World> world_;
  dynamics::DynamicLimits limits_;
  ValidationOptions options_;
};

}  // namespace ompl_kino_ro::evaluation
