#pragma once
// Differential flatness of the quadrotor (Mellinger & Kumar 2011): from the flat outputs (position
// and yaw) and their derivatives to the thrust, attitude, body rate and angular acceleration that fly
// them. The controller uses these as feed-forward (the authors' controller has none).
//
// Units: m/s², m/s³, m/s⁴, rad, rad/s, rad/s², N, N/s. Frames: a, j, s in the world frame; body rate
// and angular acceleration in the body frame of the returned attitude. Drag is not part of this map:
// the controller folds it into the acceleration and its derivatives first.

#include <Eigen/Core>

namespace ompl_kino_ro::sim {

/// The flat outputs' derivatives the map needs. Acceleration gives thrust and attitude, jerk the body
/// rate, snap the angular acceleration; the yaw derivatives do the same for the heading.
struct FlatOutputs {
  Eigen::Vector3d acceleration = Eigen::Vector3d::Zero();  ///< m/s², world
  Eigen::Vector3d jerk = Eigen::Vector3d::Zero();          ///< m/s³
  Eigen::Vector3d snap = Eigen::Vector3d::Zero();          ///< m/s⁴
  double yaw_rad = 0.0;
  double yaw_rate_radps = 0.0;
  double yaw_acceleration_radps2 = 0.0;
};

struct FlatState {
  double thrust_N = 0.0;         ///< f = m |a + g e3|
  double thrust_rate_Nps = 0.0;  ///< ḟ = m z_b·j
  /// Attitude R = [x_b y_b z_b] (body -> world): z_b along a + g e3, y_b = unit(z_b × c) with the
  /// heading c = (cos ψ, sin ψ, 0), x_b = y_b × z_b: the position loop's desired-attitude construction.
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  Eigen::Vector3d body_rate = Eigen::Vector3d::Zero();          ///< ω, rad/s, body frame of `rotation`
  Eigen::Vector3d body_acceleration = Eigen::Vector3d::Zero();  ///< ω̇, rad/s², same frame
};

/// Exact derivatives of the attitude construction (derivation in the source): with t = a + g e3,
/// z_b = t/|t|, ż_b and z̈_b from j and s; y_b = unit(z_b × c), its first and second derivatives from
/// those and ċ, c̈; x_b = y_b × z_b. Then Rᵀ Ṙ = [ω]× gives ω = (z_b·ẏ_b, x_b·ż_b, y_b·ẋ_b) and, one
/// derivative further, ω̇ = (ż_b·ẏ_b + z_b·ÿ_b, ẋ_b·ż_b + x_b·z̈_b, ẏ_b·ẋ_b + y_b·ẍ_b).
/// When |a + g e3| < 1e-6 (free fall) the thrust direction is undefined: z_b = e3 and the roll/pitch
/// terms are 0. When z_b is parallel to the heading, y_b falls back to z_b × e1 (then z_b × e2) and
/// the yaw terms are ψ̇ (e3·z_b) and ψ̈ (e3·z_b).
FlatState flatState(const FlatOutputs& flat, double mass_kg, double gravity_mps2);

/// flatState() without snap and yaw acceleration (their terms are then 0).
FlatState flatState(const Eigen::Vector3d& acc_mps2, const Eigen::Vector3d& jerk_mps3, double yaw_rad,
                    double yaw_rate_radps, double mass_kg, double gravity_mps2);

/// The attitude with body z along `thrust_dir` (need not be unit) and heading ψ: b3 = unit(dir),
/// b2 = unit(b3 × (cos ψ, sin ψ, 0)), b1 = b2 × b3. b3 = e3 when |dir| < 1e-6.
Eigen::Matrix3d attitudeFromThrustAndYaw(const Eigen::Vector3d& thrust_dir, double yaw_rad);

/// The heading of an attitude in the construction above: the ψ whose vertical plane holds the body x
/// axis, so that attitudeFromThrustAndYaw(R e3, headingOf(R)) = R. From y_b ∝ z_b × c,
/// (y_b,x, y_b,y) ∝ (z_b,z)(−sin ψ, cos ψ): ψ = atan2(−R₀₁, R₁₁) while z_b points up. It differs
/// from the Z-Y-X yaw atan2(R₁₀, R₀₀) when the body is rolled and pitched at once.
double headingOf(const Eigen::Matrix3d& rotation);

}  // namespace ompl_kino_ro::sim
