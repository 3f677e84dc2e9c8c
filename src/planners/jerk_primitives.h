#pragma once
// The motion primitives of the kinodynamic A*: constant jerk j for a duration τ, from the
// product of `levels` evenly spaced values per axis in [-J, J] and `duration_levels` durations
// τ k / n; combinations with |j| above the jerk limit are left out, so every primitive respects
// the jerk limit by construction. Each carries its cost (ρ + ½|j|²) τ.

#include <Eigen/Core>
#include <cmath>
#include <vector>

namespace ompl_kino_ro::planners {

struct JerkPrimitive {
  Eigen::Vector3d jerk = Eigen::Vector3d::Zero();  ///< m/s³
  double duration_s = 0.0;
  double cost = 0.0;  ///< (ρ + ½|j|²) τ
};

inline std::vector<JerkPrimitive> makeJerkPrimitives(int levels, double axis_jerk, double jerk_limit,
                                                     double duration_s, int duration_levels, double rho) {
  std::vector<double> values;
  for (int i = 0; i < levels; ++i) values.push_back(-axis_jerk + 2.0 * axis_jerk * i / (levels - 1));
  std::vector<JerkPrimitive> out;
  for (int k = duration_levels; k >= 1; --k) {
    const double tau = duration_s * k / duration_levels;
    for (const double jx : values)
      for (const double jy : values)
        for (const double jz : values) {
          const Eigen::Vector3d j(jx, jy, jz);
          if (j.norm() > jerk_limit) continue;
          out.push_back({j, tau, (rho + 0.5 * j.squaredNorm()) * tau});
        }
  }
  return out;
}

}  // namespace ompl_kino_ro::planners
