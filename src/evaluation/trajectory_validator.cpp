#include "ompl_kino_ro/evaluation/trajectory_validator.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace ompl_kino_ro::evaluation {

TrajectoryValidator::TrajectoryValidator(std::shared_ptr<const collision::World> world,
                                         const dynamics::DynamicLimits& limits, const ValidationOptions& options)
    : world_(std::move(world)), limits_(limits), options_(options) {
  if (!world_) throw std::invalid_argument("TrajectoryValidator: null world");
  if (!limits_.isValid()) throw std::invalid_argument("TrajectoryValidator: invalid limits");
  if (!(options_.max_time_step_s > 0 && options_.max_arc_step_m > 0))
    throw std::invalid_argument("TrajectoryValidator: sample spacings must be > 0");
}

ValidationReport TrajectoryValidator::validate(const core::PiecewiseTrajectory& t) const {
  return run(t, nullptr, nullptr);
}

ValidationReport TrajectoryValidator::validate(const core::PiecewiseTrajectory& t, const dynamics::KinoState& start,
                                               const dynamics::KinoState& goal) const {
  return run(t, &start, &goal);
}

ValidationReport TrajectoryValidator::run(const core::PiecewiseTrajectory& t, const dynamics::KinoState* start,
                                          const dynamics::KinoState* goal) const {
  ValidationReport r;
  std::ostringstream why;
  r.finite = !t.empty();
  for (const auto& s : t.segments()) r.finite = r.finite && s.isFinite();
  if (!r.finite) {
    r.message = t.empty() ? "empty trajectory" : "non-finite or non-positive segment";
    return r;
  }
  const auto& segs = t.segments();

  // Continuity at the joints and at the ends.
  r.continuous = true;
  const double ctol = options_.continuity_tolerance;
  for (std::size_t i = 0; i + 1 < segs.size() && r.continuous; ++i) {
    if (!dynamics::statesClose(dynamics::stateAt(segs[i], segs[i].duration), dynamics::stateAt(segs[i + 1], 0.0),
                               ctol)) {
      r.continuous = false;
      why << "p/v/a discontinuous at the joint after segment " << i;
    }
  }
  if (r.continuous && start && !dynamics::statesClose(dynamics::stateAt(segs.front(), 0.0), *start, ctol)) {
    r.continuous = false;
    why << "does not start at the start state";
  }
  if (r.continuous && goal &&
      !dynamics::statesClose(dynamics::stateAt(segs.back(), segs.back().duration), *goal, ctol)) {
    r.continuous = false;
    why << "does not end at the goal state";
  }

  // Limits from the exact maxima.
  r.maxima = dynamics::trajectoryMaxima(t);
  const double slack = 1.0 + options_.limit_tolerance;
  r.within_limits = r.maxima.max_speed <= limits_.v_max * slack && r.maxima.max_acc <= limits_.a_max * slack &&
                    r.maxima.max_jerk <= limits_.j_max * slack;
  if (!r.within_limits && why.tellp() == 0)
    why << "limits exceeded: max |v| " << r.maxima.max_speed << ", |a| " << r.maxima.max_acc << ", |j| "
        << r.maxima.max_jerk;

  // Collision: FCL ground truth at samples <= 1 ms and <= 1 mm of arc apart.
  r.collision_free = true;
  double t0 = 0.0;
  for (const auto& s : segs) {
    const double vmax = std::max(dynamics::maxDerivativeNorm(s, 1), 1e-9);
    const double step = std::min(options_.max_time_step_s, options_.max_arc_step_m / vmax);
    const auto n = static_cast<std::size_t>(std::ceil(s.duration / step));
    for (std::size_t k = 0; k <= n; ++k) {
      const double tl = std::min(s.duration, static_cast<double>(k) * s.duration / static_cast<double>(n));
      ++r.samples;
      if (!world_->isFreeExact(s.position(tl))) {
        r.collision_free = false;
        r.first_collision_s = t0 + tl;
        break;
      }
    }
    if (!r.collision_free) break;
    t0 += s.duration;
  }
  if (!r.collision_free && why.tellp() == 0)
    why << "collision (or out of bounds) at t = " << *r.first_collision_s << " s";

  r.valid = r.finite && r.continuous && r.within_limits && r.collision_free;
  r.message = r.valid ? "" : why.str();
  return r;
}

}  // namespace ompl_kino_ro::evaluation
