#pragma once
// The quadrotor plant: parameters, the rigid-body-plus-motors state, its time derivative and an
// RK4 step. This is the model of the authors' simulator (docs/simulator.md), written in plain Eigen.
//
// Frames: world frame W (z up, gravity -g e3); body frame B (x toward rotor 1, "front"; y toward
// rotor 3, "left"; z along the thrust). R maps body vectors to world vectors. Body rate ω is
// expressed in B. Units: m, s, kg, N, N·m, rad, rad/s; motor speeds in rpm (revolutions per
// minute, used directly in the thrust law f_i = kf·ω_i², as the authors' simulator does).

#include <Eigen/Core>

namespace ompl_kino_ro::sim {

/// The authors' vehicle's quadratic drag coefficient (N·s²/m²): 0.1·π·d² for the arm length d = 0.26 m.
/// The plant's default, and the default of the controller's drag feed-forward (se3_controller.h).
inline constexpr double kDefaultDragCoefficient = 0.1 * 3.14159265358979323846 * 0.26 * 0.26;

/// Physical parameters. Defaults are the authors' values.
struct QuadrotorParams {
  double mass_kg = 0.98;
  double gravity_mps2 = 9.81;
  /// Principal moments of inertia (kg·m²), body axes.
  Eigen::Vector3d inertia_kgm2 = Eigen::Vector3d(2.64e-3, 2.64e-3, 4.96e-3);
  double arm_length_m = 0.26;    ///< rotor centre to body centre (m)
  double prop_radius_m = 0.062;  ///< only used to derive km (m)
  double kf = 8.98132e-9;        ///< thrust coefficient, N/rpm²
  /// Drag-torque coefficient (N·m/rpm²): km = 0.07·(3·prop radius)·kf ≈ 1.1694e-10.
  double km = 0.07 * (3.0 * 0.062) * 8.98132e-9;
  /// First-order motor lag (s). 0 applies the commanded speeds instantly.
  double motor_time_constant_s = 1.0 / 30.0;
  double rpm_min = 1200.0;
  double rpm_max = 35000.0;
  /// Quadratic translational drag: F_drag = -c·|v_air|·v_air (N), c = 0.1·π·d² ≈ 0.0212 N·s²/m²
  /// with d = arm length. 0 turns drag off.
  double drag_coefficient = kDefaultDragCoefficient;

  /// Motor speed (rpm) at which four equal motors hold the weight: sqrt(m g / (4 kf)) ≈ 16 359.
  double hoverRpm() const;
  /// Maximum total thrust (N): 4·kf·rpm_max² ≈ 44 N.
  double maxThrust() const;
  /// Throws std::invalid_argument naming the first non-finite or out-of-range parameter.
  void validate() const;
};

/// The 22-D plant state: p, v (world), R (body->world), ω (body), motor rpm.
struct QuadrotorState {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  ///< m, world
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();  ///< m/s, world
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  Eigen::Vector3d body_rate = Eigen::Vector3d::Zero();  ///< rad/s, body
  Eigen::Vector4d motor_rpm = Eigen::Vector4d::Zero();  ///< rotors 1 front, 2 back, 3 left, 4 right

  /// Hover at p with yaw ψ (rad): zero velocity and rate, motors at the hover speed.
  static QuadrotorState hover(const Eigen::Vector3d& p, double yaw_rad, const QuadrotorParams& params);
  bool isFinite() const;
};

/// Time derivative of QuadrotorState; `rotation` holds dR/dt = R [ω]×.
struct QuadrotorStateDot {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Zero();
  Eigen::Vector3d body_rate = Eigen::Vector3d::Zero();
  Eigen::Vector4d motor_rpm = Eigen::Vector4d::Zero();
};

/// Environment acting on the vehicle. Two wind models, which add:
///  - `external_force_N`: a constant force in the world frame (e.g. a steady gust), and
///  - `wind_velocity_mps`: the air's velocity; drag acts on the air-relative velocity v - v_wind,
///    so a vehicle at rest in a 5 m/s wind feels c·25 ≈ 0.53 N downwind.
struct Environment {
  Eigen::Vector3d external_force_N = Eigen::Vector3d::Zero();
  Eigen::Vector3d wind_velocity_mps = Eigen::Vector3d::Zero();
  /// false turns gravity off (consistency tests only).
  bool gravity = true;
};

/// Collective thrust (N) and body moment (N·m) of the given motor speeds.
struct Wrench {
  double thrust_N = 0.0;
  Eigen::Vector3d moment_Nm = Eigen::Vector3d::Zero();
};
Wrench motorWrench(const Eigen::Vector4d& rpm, const QuadrotorParams& params);

/// dx/dt for commanded motor speeds `rpm_cmd` (held constant over the step):
///   ṗ = v;  v̇ = -g e3 + (kf Σω_i²/m) R e3 + (f_ext + f_drag)/m;  Ṙ = R[ω]×;
///   ω̇ = J⁻¹(M − ω × Jω);  ω̇_i = (u_i − ω_i)/τ_m  (0 when τ_m = 0: speeds set directly).
QuadrotorStateDot derivative(const QuadrotorState& x, const Eigen::Vector4d& rpm_cmd, const QuadrotorParams& params,
                             const Environment& env);

/// The nearest rotation matrix to M (polar decomposition via SVD, det = +1).
Eigen::Matrix3d nearestRotation(const Eigen::Matrix3d& m);

/// One classical RK4 step of length dt_s (the authors' 1 kHz step is dt = 1e-3 s; they integrate
/// it with adaptive Dormand–Prince). R is re-orthonormalised afterwards.
/// With τ_m = 0 the motor speeds jump to rpm_cmd at the start of the step.
QuadrotorState rk4Step(const QuadrotorState& x, const Eigen::Vector4d& rpm_cmd, double dt_s,
                       const QuadrotorParams& params, const Environment& env);

}  // namespace ompl_kino_ro::sim
