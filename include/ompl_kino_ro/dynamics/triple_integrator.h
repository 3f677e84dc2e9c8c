#pragma once
// The triple integrator: state (p, v, a), control jerk j, per axis p''' = j.
// Units: m, m/s, m/s^2, m/s^3, s. World frame.

#include <Eigen/Core>

#include "ompl_kino_ro/core/piecewise_trajectory.h"

namespace ompl_kino_ro::dynamics {

/// Full kinodynamic state of the multirotor's position model.
struct KinoState {
  Eigen::Vector3d p = Eigen::Vector3d::Zero();  ///< position, m
  Eigen::Vector3d v = Eigen::Vector3d::Zero();  ///< velocity, m/s
  Eigen::Vector3d a = Eigen::Vector3d::Zero();  ///< acceleration, m/s^2

  KinoState() = default;
  KinoState(const Eigen::Vector3d& p_, const Eigen::Vector3d& v_, const Eigen::Vector3d& a_) : p(p_), v(v_), a(a_) {}
  /// At rest (v = a = 0) at position p.
  static KinoState atRest(const Eigen::Vector3d& p_) { return {p_, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()}; }
  bool isFinite() const { return p.allFinite() && v.allFinite() && a.allFinite(); }
};

/// True if p, v and a each lie within `tolerance` of y's (Euclidean norms; m, m/s, m/s²).
bool statesClose(const KinoState& x, const KinoState& y, double tolerance);

/// Exact state after applying constant jerk `j` for `dt` seconds (dt may be negative: backward).
KinoState propagate(const KinoState& x, const Eigen::Vector3d& j, double dt);

/// The constant-jerk motion from x for dt seconds as a polynomial segment (cubic per axis).
core::PolySegment constantJerkSegment(const KinoState& x, const Eigen::Vector3d& j, double dt);

/// State at the start (t = 0) or at local time t of a segment.
KinoState stateAt(const core::PolySegment& s, double t);

/// Dynamic limits on the Euclidean norms of v, a, j.
struct DynamicLimits {
  double v_max = 7.0;   ///< m/s
  double a_max = 5.0;   ///< m/s^2
  double j_max = 15.0;  ///< m/s^3
  bool isValid() const { return v_max > 0 && a_max > 0 && j_max > 0 && v_max < 1e6 && a_max < 1e6 && j_max < 1e6; }
};

}  // namespace ompl_kino_ro::dynamics
