#pragma once
// Reference trajectories for the simulator tests, built from their closed forms.

#include <cmath>
#include <vector>

#include "ompl_kino_ro/core/piecewise_trajectory.h"

namespace ompl_kino_ro::sim::test {

/// The quintic on [0, T] with p, v, a given at both ends (Hermite), per axis.
inline core::PolySegment hermiteQuintic(const Eigen::Vector3d& p0, const Eigen::Vector3d& v0, const Eigen::Vector3d& a0,
                                        const Eigen::Vector3d& p1, const Eigen::Vector3d& v1, const Eigen::Vector3d& a1,
                                        double T) {
  core::PolySegment s;
  s.duration = T;
  const double T2 = T * T, T3 = T2 * T, T4 = T3 * T, T5 = T4 * T;
  for (int k = 0; k < 3; ++k) {
    s.coeffs(k, 0) = p0[k];
    s.coeffs(k, 1) = v0[k];
    s.coeffs(k, 2) = 0.5 * a0[k];
    s.coeffs(k, 3) =
        (20.0 * (p1[k] - p0[k]) - (8.0 * v1[k] + 12.0 * v0[k]) * T - (3.0 * a0[k] - a1[k]) * T2) / (2.0 * T3);
    s.coeffs(k, 4) =
        (30.0 * (p0[k] - p1[k]) + (14.0 * v1[k] + 16.0 * v0[k]) * T + (3.0 * a0[k] - 2.0 * a1[k]) * T2) / (2.0 * T4);
    s.coeffs(k, 5) = (12.0 * (p1[k] - p0[k]) - 6.0 * (v1[k] + v0[k]) * T - (a0[k] - a1[k]) * T2) / (2.0 * T5);
  }
  return s;
}

/// Rest-to-rest from p0 to p1 in T seconds (the minimum-jerk quintic 10s³ − 15s⁴ + 6s⁵).
inline core::PiecewiseTrajectory restToRest(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1, double T) {
  const Eigen::Vector3d z = Eigen::Vector3d::Zero();
  return core::PiecewiseTrajectory({hermiteQuintic(p0, z, z, p1, z, z, T)});
}

/// A horizontal circle of radius r about `center`, flown counter-clockwise from angle 0: the speed
/// ramps smoothly from 0 to `speed` over `ramp_s`, holds for `cruise_s`, and ramps back to 0. Built
/// from Hermite quintics through the exact p, v, a every `knot_s` seconds.
inline core::PiecewiseTrajectory circle(const Eigen::Vector3d& center, double r, double speed, double ramp_s,
                                        double cruise_s, double knot_s = 0.1) {
  const double w = speed / r;  // cruise angular rate (rad/s)
  const double total = 2.0 * ramp_s + cruise_s;
  // Angular rate profile: smoothstep ramps 3s² − 2s³, so φ̈ is continuous at the junctions of the
  // ramps' ends only up to a jump in φ⃛, which the Hermite pieces do not need.
  const auto rate = [&](double t, double& acc) {
    if (t < ramp_s) {
      const double s = t / ramp_s;
      acc = w * (6.0 * s - 6.0 * s * s) / ramp_s;
      return w * (3.0 * s * s - 2.0 * s * s * s);
    }
    if (t <= ramp_s + cruise_s) {
      acc = 0.0;
      return w;
    }
    const double s = (total - t) / ramp_s;
    acc = -w * (6.0 * s - 6.0 * s * s) / ramp_s;
    return w * (3.0 * s * s - 2.0 * s * s * s);
  };
  // φ(t) by integrating the closed-form rate: ∫(3s² − 2s³) ramp = ramp (s³ − s⁴/2).
  const auto angle = [&](double t) {
    if (t < ramp_s) {
      const double s = t / ramp_s;
      return w * ramp_s * (s * s * s - 0.5 * s * s * s * s);
    }
    const double after_ramp = 0.5 * w * ramp_s;
    if (t <= ramp_s + cruise_s) return after_ramp + w * (t - ramp_s);
    const double s = (total - t) / ramp_s;
    return 2.0 * after_ramp + w * cruise_s - w * ramp_s * (s * s * s - 0.5 * s * s * s * s);
  };
  const auto state = [&](double t, Eigen::Vector3d& p, Eigen::Vector3d& v, Eigen::Vector3d& a) {
    double phi_dd = 0.0;
    const double phi_d = rate(t, phi_dd), phi = angle(t);
    const Eigen::Vector3d u(std::cos(phi), std::sin(phi), 0.0), n(-std::sin(phi), std::cos(phi), 0.0);
    p = center + r * u;
    v = r * phi_d * n;
    a = r * phi_dd * n - r * phi_d * phi_d * u;
  };
  std::vector<core::PolySegment> segs;
  const int n = static_cast<int>(std::ceil(total / knot_s - 1e-9));
  for (int i = 0; i < n; ++i) {
    const double t0 = total * i / n, t1 = total * (i + 1) / n;
    Eigen::Vector3d p0, v0, a0, p1, v1, a1;
    state(t0, p0, v0, a0);
    state(t1, p1, v1, a1);
    segs.push_back(hermiteQuintic(p0, v0, a0, p1, v1, a1, t1 - t0));
  }
  return core::PiecewiseTrajectory(std::move(segs));
}

/// A slalom at the paper's limits: x = speed·t, y = A sin(w t), z = 2, from Hermite quintics through
/// the exact p, v, a every `knot_s`, between two ramps of `ramp_s` (Hermite quintics from and to rest
/// over the distance the mean speed covers). With the defaults (6.5 m/s, A = 5/9 m, w = 3 rad/s) the
/// lateral acceleration peaks at A w² = 5 m/s², the jerk at A w³ = 15 m/s³, the speed at
/// sqrt(6.5² + (A w)²) ≈ 6.7 m/s: the paper's 7 / 5 / 15; the ramps stay below 4.3 m/s² and 5 m/s³.
inline core::PiecewiseTrajectory slalom(double slalom_s, double ramp_s = 3.0, double speed = 6.5,
                                        double amplitude = 5.0 / 9.0, double w = 3.0, double knot_s = 0.1) {
  const auto state = [&](double t, Eigen::Vector3d& p, Eigen::Vector3d& v, Eigen::Vector3d& a) {
    p = Eigen::Vector3d(speed * t, amplitude * std::sin(w * t), 2.0);
    v = Eigen::Vector3d(speed, amplitude * w * std::cos(w * t), 0.0);
    a = Eigen::Vector3d(0.0, -amplitude * w * w * std::sin(w * t), 0.0);
  };
  const Eigen::Vector3d z = Eigen::Vector3d::Zero();
  std::vector<core::PolySegment> segs;
  Eigen::Vector3d p0, v0, a0, p1, v1, a1;
  state(0.0, p0, v0, a0);
  segs.push_back(hermiteQuintic(p0 - 0.5 * ramp_s * v0, z, z, p0, v0, a0, ramp_s));
  const int n = static_cast<int>(std::ceil(slalom_s / knot_s - 1e-9));
  for (int i = 0; i < n; ++i) {
    const double t0 = slalom_s * i / n, t1 = slalom_s * (i + 1) / n;
    state(t0, p0, v0, a0);
    state(t1, p1, v1, a1);
    segs.push_back(hermiteQuintic(p0, v0, a0, p1, v1, a1, t1 - t0));
  }
  state(slalom_s, p1, v1, a1);
  segs.push_back(hermiteQuintic(p1, v1, a1, p1 + 0.5 * ramp_s * v1, z, z, ramp_s));
  return core::PiecewiseTrajectory(std::move(segs));
}

}  // namespace ompl_kino_ro::sim::test
