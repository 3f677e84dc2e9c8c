#pragma once
// The motion primitives of the kinodynamic A*: constant jerk j for a duration τ, from the
// product of `levels` values per axis and `duration_levels` durations τ k / n; combinations with
// |j| above the jerk limit are left out, so every primitive respects the jerk limit by
// construction. Each carries its cost (ρ + ½|j|²) τ.
//
// The values per axis are 0 (odd counts) and ± m magnitudes: evenly spaced in (0, J] when
// `smallest` is 0, else geometric from `smallest` to J. Geometric levels give both the gentle
// jerks the cost favours (a jerk of 15 m/s³ costs 3.25 times as much per second as none, one of 5
// 1.25 times) and the limit's full jerk for braking and turning in clutter.

#include <Eigen/Core>
#include <cmath>
#include <vector>

#include "ompl_kino_ro/dynamics/trajectory_cost.h"
#include "ompl_kino_ro/dynamics/triple_integrator.h"

namespace ompl_kino_ro::planners {

struct JerkPrimitive {
  Eigen::Vector3d jerk = Eigen::Vector3d::Zero();  ///< m/s³
  double duration_s = 0.0;
  double cost = 0.0;  ///< (ρ + ½|j|²) τ
};

inline std::vector<JerkPrimitive> makeJerkPrimitives(int levels, double axis_jerk, double smallest, double jerk_limit,
                                                     double duration_s, int duration_levels, double rho) {
  std::vector<double> values;
  if (smallest <= 0.0 || smallest >= axis_jerk) {
    for (int i = 0; i < levels; ++i) values.push_back(-axis_jerk + 2.0 * axis_jerk * i / (levels - 1));
  } else {
    const int m = levels / 2;  // magnitudes per sign
    if (levels % 2 == 1) values.push_back(0.0);
    for (int k = 0; k < m; ++k) {
      const double magnitude = m == 1 ? axis_jerk : smallest * std::pow(axis_jerk / smallest, k / (m - 1.0));
      values.push_back(magnitude);
      values.push_back(-magnitude);
    }
  }
  std::vector<JerkPrimitive> out;
  for (int k = duration_levels; k >= 1; --k) {
    const double tau = duration_s * k / duration_levels;
    for (const double jx : values)
      for (const double jy : values)
        for (const double jz : values) {
          const Eigen::Vector3d j(jx, jy, jz);
          if (j.norm() > jerk_limit) continue;
          // J does not depend on the start state: the segment from rest gives it.
          out.push_back({j, tau, dynamics::segmentCost(dynamics::constantJerkSegment({}, j, tau), rho)});
        }
  }
  return out;
}

}  // namespace ompl_kino_ro::planners
