#pragma once
// Independent acceptance checks for optimizer outputs, sharing nothing with the fast path:
// World::isFreeExact (FCL ground truth) at every millisecond of the trajectory, and the exact
// derivative maxima of every segment (dynamics::segmentMaxima, root-based, no bounds shortcut).
// Used by the tests and by the evaluation programs.

#include <algorithm>
#include <cmath>

#include "ompl_kino_ro/collision/world.h"
#include "ompl_kino_ro/core/piecewise_trajectory.h"
#include "ompl_kino_ro/dynamics/derivative_limits.h"
#include "ompl_kino_ro/dynamics/triple_integrator.h"

namespace okr_test {

struct IndependentVerdict {
  bool collision_free = true;
  bool within_limits = true;
  double max_speed = 0.0, max_acc = 0.0, max_jerk = 0.0;
  bool ok() const { return collision_free && within_limits; }
};

inline IndependentVerdict independentCheck(const ompl_kino_ro::collision::World& world,
                                           const ompl_kino_ro::core::PiecewiseTrajectory& t,
                                           const ompl_kino_ro::dynamics::DynamicLimits& limits, double dt_s = 1e-3) {
  IndependentVerdict v;
  for (const auto& s : t.segments()) {
    const auto m = ompl_kino_ro::dynamics::segmentMaxima(s);
    v.max_speed = std::max(v.max_speed, m.max_speed);
    v.max_acc = std::max(v.max_acc, m.max_acc);
    v.max_jerk = std::max(v.max_jerk, m.max_jerk);
    const int n = static_cast<int>(std::ceil(s.duration / dt_s));
    for (int i = 0; i <= n && v.collision_free; ++i)
      if (!world.isFreeExact(s.position(std::min(s.duration, i * dt_s)))) v.collision_free = false;
  }
  v.within_limits = v.max_speed <= limits.v_max && v.max_acc <= limits.a_max && v.max_jerk <= limits.j_max;
  return v;
}

/// Largest difference of p, v, a between two states.
inline double stateDistance(const ompl_kino_ro::dynamics::KinoState& a, const ompl_kino_ro::dynamics::KinoState& b) {
  return std::max({(a.p - b.p).norm(), (a.v - b.v).norm(), (a.a - b.a).norm()});
}

/// Largest p/v/a jump at the internal junctions of a trajectory.
inline double maxJunctionJump(const ompl_kino_ro::core::PiecewiseTrajectory& t) {
  double e = 0.0;
  const auto& s = t.segments();
  for (std::size_t k = 0; k + 1 < s.size(); ++k)
    e = std::max(e, stateDistance(ompl_kino_ro::dynamics::stateAt(s[k], s[k].duration),
                                  ompl_kino_ro::dynamics::stateAt(s[k + 1], 0.0)));
  return e;
}

}  // namespace okr_test
