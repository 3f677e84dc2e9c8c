#include "ompl_kino_ro/sim/differential_flatness.h"

#include <Eigen/Geometry>
#include <cmath>

namespace ompl_kino_ro::sim {
namespace {

constexpr double kMinThrustNorm = 1e-6;    // |a + g e3| below this: free fall, direction undefined
constexpr double kMinHeadingCross = 1e-6;  // |z_b × c| below this: thrust along the heading

/// A unit vector n = u/|u| and its first two time derivatives, from u, u̇, ü:
///   ṅ = (u̇ − n (n·u̇))/|u|,   n̈ = (ü − n (n·ü) − n (ṅ·u̇) − 2 ṅ (n·u̇))/|u|
/// (differentiate n |u| = u twice, with d|u|/dt = n·u̇).
struct UnitWithRates {
  Eigen::Vector3d n, n_dot, n_ddot;
};
UnitWithRates normalizeWithRates(const Eigen::Vector3d& u, const Eigen::Vector3d& u_dot,
                                 const Eigen::Vector3d& u_ddot) {
  const double r = u.norm();
  UnitWithRates out;
  out.n = u / r;
  out.n_dot = (u_dot - out.n * out.n.dot(u_dot)) / r;
  out.n_ddot =
      (u_ddot - out.n * out.n.dot(u_ddot) - out.n * out.n_dot.dot(u_dot) - 2.0 * out.n_dot * out.n.dot(u_dot)) / r;
  return out;
}

}  // namespace

Eigen::Matrix3d attitudeFromThrustAndYaw(const Eigen::Vector3d& thrust_dir, double yaw_rad) {
  // b3 = F/|F| (e3 if |F| < 1e-6), b1d = (cos ψ, sin ψ, 0), b2 = unit(b3 × b1d), b1 = b2 × b3.
  const double n = thrust_dir.norm();
  const Eigen::Vector3d b3 = n < kMinThrustNorm ? Eigen::Vector3d::UnitZ() : Eigen::Vector3d(thrust_dir / n);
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

double headingOf(const Eigen::Matrix3d& r) { return std::atan2(-r(0, 1), r(1, 1)); }

FlatState flatState(const FlatOutputs& f, double mass_kg, double gravity_mps2) {
  FlatState s;
  const Eigen::Vector3d t = f.acceleration + gravity_mps2 * Eigen::Vector3d::UnitZ();  // specific thrust (m/s²)
  s.thrust_N = mass_kg * t.norm();
  s.rotation = attitudeFromThrustAndYaw(t, f.yaw_rad);

  // z_b and its rates: the thrust direction turns with the jerk and the snap across it.
  UnitWithRates z{s.rotation.col(2), Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
  if (t.norm() >= kMinThrustNorm) {
    z = normalizeWithRates(t, f.jerk, f.snap);
    s.thrust_rate_Nps = mass_kg * z.n.dot(f.jerk);
  }
  // y_b = unit(z_b × c): differentiate n = z_b × c twice, with ċ = ψ̇ c⊥ and c̈ = ψ̈ c⊥ − ψ̇² c.
  const double cy = std::cos(f.yaw_rad), sy = std::sin(f.yaw_rad);
  const Eigen::Vector3d c(cy, sy, 0.0), c_perp(-sy, cy, 0.0);
  const Eigen::Vector3d c_dot = f.yaw_rate_radps * c_perp;
  const Eigen::Vector3d c_ddot = f.yaw_acceleration_radps2 * c_perp - f.yaw_rate_radps * f.yaw_rate_radps * c;
  const Eigen::Vector3d n = z.n.cross(c);
  const bool heading_defined = n.norm() >= kMinHeadingCross;
  UnitWithRates y{s.rotation.col(1), Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
  if (heading_defined)
    y = normalizeWithRates(n, z.n_dot.cross(c) + z.n.cross(c_dot),
                           z.n_ddot.cross(c) + 2.0 * z.n_dot.cross(c_dot) + z.n.cross(c_ddot));
  const Eigen::Vector3d& x = s.rotation.col(0);
  const Eigen::Vector3d x_dot = y.n_dot.cross(z.n) + y.n.cross(z.n_dot);
  const Eigen::Vector3d x_ddot = y.n_ddot.cross(z.n) + 2.0 * y.n_dot.cross(z.n_dot) + y.n.cross(z.n_ddot);

  // Rᵀ Ṙ = [ω]×: ω_x = z_b·ẏ_b = −y_b·ż_b, ω_y = x_b·ż_b, ω_z = y_b·ẋ_b; and their time derivatives.
  s.body_rate.x() = -y.n.dot(z.n_dot);
  s.body_rate.y() = x.dot(z.n_dot);
  s.body_acceleration.x() = -(y.n_dot.dot(z.n_dot) + y.n.dot(z.n_ddot));
  s.body_acceleration.y() = x_dot.dot(z.n_dot) + x.dot(z.n_ddot);
  if (heading_defined) {
    s.body_rate.z() = y.n.dot(x_dot);
    s.body_acceleration.z() = y.n_dot.dot(x_dot) + y.n.dot(x_ddot);
  } else {
    s.body_rate.z() = f.yaw_rate_radps * z.n.z();
    s.body_acceleration.z() = f.yaw_acceleration_radps2 * z.n.z();
  }
  return s;
}

FlatState flatState(const Eigen::Vector3d& acc_mps2, const Eigen::Vector3d& jerk_mps3, double yaw_rad,
                    double yaw_rate_radps, double mass_kg, double gravity_mps2) {
  FlatOutputs f;
  f.acceleration = acc_mps2;
  f.jerk = jerk_mps3;
  f.yaw_rad = yaw_rad;
  f.yaw_rate_radps = yaw_rate_radps;
  return flatState(f, mass_kg, gravity_mps2);
}

}  // namespace ompl_kino_ro::sim
