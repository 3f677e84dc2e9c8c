// Test input: the quintic from (p0, v0) to (p1, v1) in time T with zero accelerations at both
// ends (Hermite interpolation, coefficients in local time t). Written here, not taken from the
// library, so that inputs of the collision and optimization tests share no code with what they test.
#pragma once

#include <Eigen/Core>

#include "ompl_kino_ro/core/piecewise_trajectory.h"

namespace okr_test {

inline ompl_kino_ro::core::PolySegment hermiteSegment(const Eigen::Vector3d& p0, const Eigen::Vector3d& v0,
                                                      const Eigen::Vector3d& p1, const Eigen::Vector3d& v1, double T) {
  ompl_kino_ro::core::PolySegment s;
  s.duration = T;
  for (int k = 0; k < 3; ++k) {
    const double q0 = p0[k], q1 = p1[k], u0 = v0[k], u1 = v1[k];
    s.coeffs(k, 0) = q0;
    s.coeffs(k, 1) = u0;
    s.coeffs(k, 2) = 0.0;
    s.coeffs(k, 3) = (20 * (q1 - q0) - (8 * u1 + 12 * u0) * T) / (2 * T * T * T);
    s.coeffs(k, 4) = (30 * (q0 - q1) + (14 * u1 + 16 * u0) * T) / (2 * T * T * T * T);
    s.coeffs(k, 5) = (12 * (q1 - q0) - 6 * (u1 + u0) * T) / (2 * T * T * T * T * T);
  }
  return s;
}

}  // namespace okr_test
