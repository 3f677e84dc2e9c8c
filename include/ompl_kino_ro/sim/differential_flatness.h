#pragma once
// Differential flatness of the quadrotor (Mellinger & Kumar 2011): from the flat outputs'
// derivatives (acceleration, jerk, yaw, yaw rate) to the thrust, attitude and body rate that fly
// them. Used as the controller's body-rate feed-forward (docs/reference.md §12.5 step 4;
// the authors' controller has none).
//
// Units: m/s², m/s³, rad, rad/s, N. Frames: a and j in the world frame; body rate in the body
// frame of the returned attitude. The drag of the plant is not part of this map.

#include <Eigen/Core>

namespace ompl_kino_ro::sim {

struct FlatState {
  double thrust_N = 0.0;  ///< f = m |a + g e3|
  /// Attitude R = [x_b y_b z_b] (body -> world): z_b along a + g e3, x_b in the plane of z_b and the yaw
  /// heading (cos ψ, sin ψ, 0), the same construction as the position loop's desired attitude (§12.3).
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  Eigen::Vector3d body_rate = Eigen::Vector3d::Zero();  ///< rad/s, body frame of `rotation`
};

/// docs/reference.md §12.5 step 4, with f = m|a + g e3| and z_b = (a + g e3)/|a + g e3|:
///   h = (m/f)(j − (z_b·j) z_b),   ω = (−h·y_b, h·x_b, ω_z).
/// The usual ω_z = ψ̇ (e3·z_b) belongs to Mellinger–Kumar's attitude construction; for the §12.3
/// construction used here the exact rate is ω_z = −x_b·(h × c + z_b × ċ)/|z_b × c| with
/// c = (cos ψ, sin ψ, 0) (derivation in the source), which this returns.
/// When |a + g e3| < 1e-6 (free fall) the thrust direction is undefined: z_b = e3 and the
/// roll/pitch rates are 0. When z_b is parallel to the heading, x_b falls back to the world x.
FlatState flatState(const Eigen::Vector3d& acc_mps2, const Eigen::Vector3d& jerk_mps3, double yaw_rad,
                    double yaw_rate_radps, double mass_kg, double gravity_mps2);

/// The attitude with body z along `thrust_dir` (need not be unit) and heading ψ: b3 = unit(dir),
/// b2 = unit(b3 × (cos ψ, sin ψ, 0)), b1 = b2 × b3 (docs/reference.md §12.3). b3 = e3 when |dir| < 1e-6.
Eigen::Matrix3d attitudeFromThrustAndYaw(const Eigen::Vector3d& thrust_dir, double yaw_rad);

}  // namespace ompl_kino_ro::sim
