#include "ompl_kino_ro/sim/differential_flatness.h"

#include <Eigen/Geometry>
#include <cmath>

namespace ompl_kino_ro::sim {

Eigen::Matrix3d attitudeFromThrustAndYaw(const Eigen::Vector3d& thrust_dir, double yaw_rad) {
  // docs/reference.md §12.3: b3 = F/|F| (e3 if |F| < 1e-6), b1d = (cos ψ, sin ψ, 0), b2 = unit(b3 × b1d), b1 = b2 × b3.
  const double n = thrust_dir.norm();
  const Eigen::Vector3d b3 = n < 1e-6 ? Eigen::Vector3d::UnitZ() : Eigen::Vector3d(thrust_dir / n);
  const Eigen::Vector3d b1d(std::cos(yaw_rad), std::sin(yaw_rad), 0.0);
  Eigen::Vector3d b2 = b3.cross(b1d);
  if (b2.norm() < 1e-9) b2 = b3.cross(Eigen::Vector3d::UnitX());  // thrust along the heading: degenerate
  if (b2.norm() < 1e-9) b2 = b3.cross(Eigen::Vector3d::UnitY());
  b2.normalize();
  Eigen::Matrix3d r;
  r.col(0) = b2.cross(b3);
  r.col(1) = b2;
  r.col(2) = b3;
  return r;
}

FlatState flatState(const Eigen::Vector3d& acc_mps2, const Eigen::Vector3d& jerk_mps3, double yaw_rad,
                    double yaw_rate_radps, double mass_kg, double gravity_mps2) {
  FlatState s;
  const Eigen::Vector3d t = acc_mps2 + gravity_mps2 * Eigen::Vector3d::UnitZ();  // specific thrust (m/s²)
  const double tn = t.norm();
  s.thrust_N = mass_kg * tn;
  s.rotation = attitudeFromThrustAndYaw(t, yaw_rad);
  const Eigen::Vector3d xb = s.rotation.col(0), yb = s.rotation.col(1), zb = s.rotation.col(2);
  // h = (m/f)(j − (z_b·j) z_b) = ż_b: the part of the jerk that turns the thrust direction.
  const Eigen::Vector3d h =
      tn < 1e-6 ? Eigen::Vector3d::Zero() : Eigen::Vector3d((jerk_mps3 - zb.dot(jerk_mps3) * zb) / tn);
  // Roll and pitch rates from ż_b = ω_y x_b − ω_x y_b (§12.5 step 4).
  s.body_rate.x() = -h.dot(yb);
  s.body_rate.y() = h.dot(xb);
  // Yaw rate. The usual ψ̇ (e3·z_b) is exact for Mellinger–Kumar's construction from y_c =
  // (−sin ψ, cos ψ, 0); ours builds y_b = unit(z_b × c), c = (cos ψ, sin ψ, 0) (§12.3), for which
  // ω_z = ẋ_b·y_b = −x_b·ṅ/|n| with n = z_b × c, ṅ = ż_b × c + z_b × ċ, ċ = ψ̇ (−sin ψ, cos ψ, 0).
  const Eigen::Vector3d c(std::cos(yaw_rad), std::sin(yaw_rad), 0.0);
  const Eigen::Vector3d c_dot = yaw_rate_radps * Eigen::Vector3d(-std::sin(yaw_rad), std::cos(yaw_rad), 0.0);
  const double n = zb.cross(c).norm();
  s.body_rate.z() = n > 1e-6 ? -xb.dot(h.cross(c) + zb.cross(c_dot)) / n : yaw_rate_radps * zb.z();
  return s;
}

}  // namespace ompl_kino_ro::sim
