#pragma once
// The numbers every tool reports for a trajectory (docs/result-format.md, "metrics"): cost,
// cost/ρ (the paper's cost/100 for ρ = 50), duration, arc length, ∫|j|², exact max |v|, |a|, |j|,
// and the minimum clearance along the trajectory.

#include <memory>

#include "ompl_kino_ro/collision/world.h"
#include "ompl_kino_ro/core/piecewise_trajectory.h"

namespace ompl_kino_ro::evaluation {

struct TrajectoryMetrics {
  double cost = 0.0;           ///< J = ρT + ½∫|j|²
  double cost_over_rho = 0.0;  ///< J/ρ (s)
  double duration_s = 0.0;
  double length_m = 0.0;
  double jerk_integral = 0.0;    ///< ∫|j|² (m²/s⁵)
  double max_speed = 0.0;        ///< m/s (exact)
  double max_acc = 0.0;          ///< m/s² (exact)
  double max_jerk = 0.0;         ///< m/s³ (exact)
  double min_clearance_m = 0.0;  ///< min over the trajectory of the robot sphere's clearance
};

/// All metrics; the clearance needs the world (pass nullptr to skip it: then it is NaN).
TrajectoryMetrics computeMetrics(const core::PiecewiseTrajectory& t, double rho,
                                 const std::shared_ptr<const collision::World>& world);

}  // namespace ompl_kino_ro::evaluation
