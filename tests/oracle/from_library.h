#pragma once
// Copies library values into the oracle's own types (numbers only: the oracle itself, oracle.h,
// includes nothing from the library).
#include "ompl_kino_ro/core/piecewise_trajectory.h"
#include "ompl_kino_ro/dynamics/triple_integrator.h"
#include "oracle.h"

namespace oracle {

inline Trajectory fromLibrary(const ompl_kino_ro::core::PiecewiseTrajectory& t) {
  Trajectory out;
  for (const auto& s : t.segments()) {
    Segment o;
    o.duration = s.duration;
    for (int k = 0; k < 3; ++k)
      for (int i = 0; i < 6; ++i)
        o.coefficients[static_cast<std::size_t>(k)][static_cast<std::size_t>(i)] = s.coeffs(k, i);
    out.push_back(o);
  }
  return out;
}

inline Vec3 fromLibrary(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

inline State fromLibrary(const ompl_kino_ro::dynamics::KinoState& x) {
  return {fromLibrary(x.p), fromLibrary(x.v), fromLibrary(x.a)};
}

inline Limits fromLibrary(const ompl_kino_ro::dynamics::DynamicLimits& l) { return {l.v_max, l.a_max, l.j_max}; }

}  // namespace oracle
