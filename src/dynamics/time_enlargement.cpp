#include "ompl_kino_ro/dynamics/time_enlargement.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include "ompl_kino_ro/dynamics/trajectory_cost.h"

namespace ompl_kino_ro::dynamics {

void TimeEnlargementOptions::validate() const {
  if (!(std::isfinite(factor) && factor > 1.0))
    throw std::invalid_argument("TimeEnlargementOptions: factor must be finite and > 1 (got " + std::to_string(factor) +
                                ")");
  if (max_steps < 0 || max_steps > kMaxSteps)
    throw std::invalid_argument("TimeEnlargementOptions: max_steps must be in [0, " + std::to_string(kMaxSteps) +
                                "] (got " + std::to_string(max_steps) + ")");
}

bool enlargeUntilFeasible(const KinoState& from, const KinoState& to, const SteerOptions& steer_options,
                          const DynamicLimits& limits, const TimeEnlargementOptions& options, SteerResult& result) {
  if (!(result.ok() || result.status == SteerStatus::kNoRootInRange)) return false;
  if (withinLimits(result.segment, limits)) return true;
  if (!(options.factor > 1.0) || options.max_steps < 1) return false;
  double T = result.duration;
  for (int k = 0; k < options.max_steps; ++k) {
    T *= options.factor;
    if (!std::isfinite(T)) return false;  // a huge factor overflows the duration: no feasible re-solve
    core::PolySegment s = minimumJerkSegment(from, to, T, steer_options.variant);
    if (withinLimits(s, limits)) {
      result.segment = s;
      result.duration = T;
      result.jerk_energy = s.jerkIntegral();
      result.cost = segmentCost(s, steer_options.rho);
      return true;
    }
  }
  return false;
}

SteerResult steerWithinLimits(const KinoState& from, const KinoState& to, const SteerOptions& steer_options,
                              const DynamicLimits& limits, const TimeEnlargementOptions& options, bool& feasible) {
  SteerResult r = steer(from, to, steer_options);
  feasible = r.ok() && enlargeUntilFeasible(from, to, steer_options, limits, options, r);
  return r;
}

}  // namespace ompl_kino_ro::dynamics
