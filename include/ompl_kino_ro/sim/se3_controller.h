#pragma once
// The geometric SE(3) tracking controller (Lee, Leok & McClamroch 2010; Mellinger & Kumar 2011) with
// the full differential-flatness feed-forward, in the two loops of the authors' stack:
//  - feedbackForce() (position loop, 200 Hz, on the state estimate): K_x e_p + K_v e_v;
//  - attitudeCommand() (every attitude-loop step, from the reference and the held feedback force):
//    F = feedback + m (a_d + a_drag) + m g e3, the attitude R_d from F and the yaw, and the flatness
//    feed-forward body rate ω_d (from the jerk) and angular acceleration ω̇_d (from the snap);
//  - attitudeLoop() (1 kHz): thrust f = F·(R e3), moment
//    M = −k_R e_R − k_Ω e_Ω + ω × Jω − J([ω]× Rᵀ ω_d − Rᵀ ω̇_d)  (the moment of Lee et al. 2010; ω_d, ω̇_d
//    in the world frame here), and the mixer (motor_mixer.h).
// The authors' controller is the same with no drag, rate or angular-acceleration feed-forward and its
// own attitude gains (Se3Gains::authors()).
// Units: m, m/s, m/s², m/s³, m/s⁴, rad, rad/s, rad/s², N, N·m. Frames: positions, F in the world;
// ω in the body.

#include <Eigen/Core>

#include "ompl_kino_ro/sim/motor_mixer.h"
#include "ompl_kino_ro/sim/quadrotor_model.h"

namespace ompl_kino_ro::sim {

/// Controller gains and feed-forward switches. The position gains are the authors' flight values;
/// the attitude gains are ours (tuned for the lag-compensated motors, docs/simulator.md); every
/// feed-forward is on. Se3Gains::authors() is the authors' controller.
struct Se3Gains {
  Eigen::Vector3d k_position = Eigen::Vector3d(5.7, 5.7, 6.2);  ///< K_x, N/m
  Eigen::Vector3d k_velocity = Eigen::Vector3d(3.4, 3.4, 4.0);  ///< K_v, N·s/m
  Eigen::Vector3d k_rotation = Eigen::Vector3d(2.4, 2.4, 1.0);  ///< k_R, N·m (per unit of e_R)
  Eigen::Vector3d k_omega = Eigen::Vector3d(0.13, 0.13, 0.1);   ///< k_Ω, N·m·s/rad
  /// Feed-forward of the flatness body rate: e_Ω = ω − Rᵀ ω_d instead of ω.
  bool body_rate_feedforward = true;
  /// Feed-forward of the flatness angular acceleration (from the snap): the −J([ω]× Rᵀ ω_d − Rᵀ ω̇_d)
  /// term of the moment. Needs body_rate_feedforward (ω_d) for its first part.
  bool angular_acceleration_feedforward = true;
  /// Drag feed-forward coefficient c_ff (N·s²/m²): F gains c_ff |v_d| v_d, and the flatness map sees
  /// the acceleration with that drag added (and its first two derivatives). The default is the
  /// plant's coefficient; 0 turns it off (the authors' controller does not model drag).
  double drag_feedforward = kDefaultDragCoefficient;
  /// Recompute F, R_d, ω_d, ω̇_d from the reference at every attitude-loop step (the feedback force
  /// is held between position-loop updates). false holds the whole command between updates, as the
  /// authors' SO3Command does.
  bool feedforward_at_attitude_rate = true;
  /// Compensate the motors' first-order lag in the mixer command (motor_lag_compensator.h), so they
  /// respond with motor_response_time_constant_s (s) instead of the plant's τ. The authors' mixer
  /// sends the wanted speeds as they are.
  bool motor_lag_compensation = true;
  double motor_response_time_constant_s = 0.01;
  /// Subtract the estimated unmodelled force (wind, pushes; disturbance_observer.h) from F, filtered
  /// with disturbance_time_constant_s (s). The authors' controller has no such term (nor an integral
  /// one): a constant force then leaves the offset force / K_x.
  bool disturbance_observer = true;
  double disturbance_time_constant_s = 0.05;

  /// The authors' controller: their attitude gains k_R = (1, 1, 1), k_Ω = (0.07, 0.07, 0.1), no drag,
  /// body-rate or angular-acceleration feed-forward, the command held between position updates.
  static Se3Gains authors();
  /// These gains with every feed-forward piece off (drag, body rate, angular acceleration, motor lag,
  /// the attitude-rate refresh); the thrust still carries m a_d, and the disturbance observer stays.
  Se3Gains withoutFeedForward() const;
  /// Throws std::invalid_argument on a non-finite or negative gain.
  void validate() const;
};

/// A sample of the reference (world frame): the flat outputs and the derivatives the feed-forward uses.
struct FlatReference {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();      ///< m
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();      ///< m/s
  Eigen::Vector3d acceleration = Eigen::Vector3d::Zero();  ///< m/s²
  Eigen::Vector3d jerk = Eigen::Vector3d::Zero();          ///< m/s³ (feed-forward only)
  Eigen::Vector3d snap = Eigen::Vector3d::Zero();          ///< m/s⁴ (feed-forward only)
  double yaw_rad = 0.0;
  double yaw_rate_radps = 0.0;
  double yaw_acceleration_radps2 = 0.0;
};

/// What the attitude loop tracks, held until the next attitudeCommand() (like the SO3Command message
/// of the authors' stack, with the feed-forward added).
struct AttitudeCommand {
  Eigen::Vector3d force_N = Eigen::Vector3d::Zero();                     ///< desired force F, world
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();                ///< R_d
  Eigen::Vector3d body_rate_world = Eigen::Vector3d::Zero();             ///< feed-forward ω_d (rad/s, world)
  Eigen::Vector3d angular_acceleration_world = Eigen::Vector3d::Zero();  ///< feed-forward ω̇_d (rad/s², world)
};

class Se3Controller {
 public:
  /// Validates params and gains (std::invalid_argument).
  Se3Controller(const QuadrotorParams& params, const Se3Gains& gains);

  /// Position-loop feedback: K_x (p_d − p) + K_v (v_d − v) (N, world), on the state estimate.
  Eigen::Vector3d feedbackForce(const FlatReference& ref, const Eigen::Vector3d& p, const Eigen::Vector3d& v) const;

  /// F = feedback + m (a_d + a_drag) + m g e3 with a_drag = (c_ff/m)|v_d| v_d; R_d from F and ψ_d
  /// (b3 = F/|F|, b2 = unit(b3 × (cos ψ_d, sin ψ_d, 0)), b1 = b2 × b3); ω_d and ω̇_d from the flatness
  /// map of (a_d + a_drag, its jerk and snap, ψ_d, ψ̇_d, ψ̈_d), carried in the world frame so that they
  /// stay consistent when the feedback tilts R_d away from the flat attitude.
  AttitudeCommand attitudeCommand(const FlatReference& ref, const Eigen::Vector3d& feedback_force_N) const;

  /// attitudeCommand(ref, feedbackForce(ref, p, v)): the whole position loop in one call.
  AttitudeCommand positionLoop(const FlatReference& ref, const Eigen::Vector3d& p, const Eigen::Vector3d& v) const;

  /// The wrench the attitude loop asks of the mixer: f = F·(R e3) if Ψ = ½(3 − tr(R_dᵀR)) < 1 else 0;
  /// e_R = ½(R_dᵀR − RᵀR_d)^∨; e_Ω = ω − Rᵀ ω_d; M as in the file comment.
  Wrench desiredWrench(const AttitudeCommand& cmd, const Eigen::Matrix3d& rotation,
                       const Eigen::Vector3d& body_rate) const;

  /// desiredWrench() through the mixer: the motor speeds wanted now (before any lag compensation,
  /// motor_lag_compensator.h).
  MotorCommand attitudeLoop(const AttitudeCommand& cmd, const Eigen::Matrix3d& rotation,
                            const Eigen::Vector3d& body_rate) const;

  const QuadrotorParams& params() const { return params_; }
  const Se3Gains& gains() const { return gains_; }

 private:
  QuadrotorParams params_;
  Se3Gains gains_;
};

}  // namespace ompl_kino_ro::sim
