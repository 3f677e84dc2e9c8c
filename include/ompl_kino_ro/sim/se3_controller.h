#pragma once
// The geometric SE(3) tracking controller (Lee, Leok & McClamroch 2010; Mellinger & Kumar 2011) in
// the two loops of the authors' stack (docs/reference.md §12.2, §12.3):
//  - the position loop (200 Hz): desired force F = K_x e_p + K_v e_v + m a_d + m g e3 and the
//    desired attitude R_d from F and the yaw; plus the flatness body-rate feed-forward (§12.5 step 4);
//  - the attitude loop (1 kHz): thrust f = F·(R e3), moment M = −k_R e_R − k_Ω e_Ω + ω × Jω, and
//    the mixer (motor_mixer.h).
// Units: m, m/s, m/s², m/s³, rad, rad/s, N, N·m. Frames: positions, F in the world; ω in the body.

#include <Eigen/Core>

#include "ompl_kino_ro/sim/motor_mixer.h"
#include "ompl_kino_ro/sim/quadrotor_model.h"

namespace ompl_kino_ro::sim {

/// Controller gains: defaults are the authors' flight values (docs/reference.md §12.2, §12.3).
struct Se3Gains {
  Eigen::Vector3d k_position = Eigen::Vector3d(5.7, 5.7, 6.2);  ///< K_x, N/m
  Eigen::Vector3d k_velocity = Eigen::Vector3d(3.4, 3.4, 4.0);  ///< K_v, N·s/m
  Eigen::Vector3d k_rotation = Eigen::Vector3d(1.0, 1.0, 1.0);  ///< k_R, N·m (per unit of e_R)
  Eigen::Vector3d k_omega = Eigen::Vector3d(0.07, 0.07, 0.1);   ///< k_Ω, N·m·s/rad
  /// Use the flatness body rate ω_d as feed-forward: e_Ω = ω − Rᵀ R_d ω_d (docs/reference.md §12.5 step 4). The
  /// authors' controller has none (e_Ω = ω); it cuts the attitude lag on aggressive references.
  bool body_rate_feedforward = true;
  /// Drag feed-forward coefficient c_ff (N·s²/m²): F gains c_ff |v_d| v_d, cancelling the plant's
  /// quadratic drag along the reference (and the flatness feed-forward sees the same force). 0, the
  /// default, is the authors' controller, which does not model drag; the plant's value is
  /// QuadrotorParams::drag_coefficient (≈ 0.0212). Not in the authors' controller.
  double drag_feedforward = 0.0;
  /// Throws std::invalid_argument on a non-finite or negative gain.
  void validate() const;
};

/// A sample of the reference the position loop tracks (world frame).
struct FlatReference {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();      ///< m
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();      ///< m/s
  Eigen::Vector3d acceleration = Eigen::Vector3d::Zero();  ///< m/s²
  Eigen::Vector3d jerk = Eigen::Vector3d::Zero();          ///< m/s³ (feed-forward only)
  double yaw_rad = 0.0;
  double yaw_rate_radps = 0.0;
};

/// The position loop's output, held by the attitude loop until the next position update (like the
/// SO3Command message of the authors' stack, §12.2).
struct AttitudeCommand {
  Eigen::Vector3d force_N = Eigen::Vector3d::Zero();          ///< desired force F, world
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();     ///< R_d
  Eigen::Vector3d body_rate_world = Eigen::Vector3d::Zero();  ///< feed-forward R_d ω_d (rad/s, world)
};

class Se3Controller {
 public:
  /// Validates params and gains (std::invalid_argument).
  Se3Controller(const QuadrotorParams& params, const Se3Gains& gains);

  /// Position loop (docs/reference.md §12.3, without the ka term, whose input the authors never connect):
  /// F = K_x (p_d − p) + K_v (v_d − v) + m a_d + m g e3 (+ c_ff |v_d| v_d); R_d from F and ψ_d;
  /// ω_d from flatness (§12.5 step 4).
  AttitudeCommand positionLoop(const FlatReference& ref, const Eigen::Vector3d& p, const Eigen::Vector3d& v) const;

  /// Attitude loop and mixer (docs/reference.md §12.2): f = F·(R e3) if Ψ = ½(3 − tr(R_dᵀR)) < 1 else 0;
  /// e_R = ½(R_dᵀR − RᵀR_d)^∨; e_Ω = ω − Rᵀ(R_d ω_d); M = −k_R e_R − k_Ω e_Ω + ω × Jω.
  MotorCommand attitudeLoop(const AttitudeCommand& cmd, const Eigen::Matrix3d& rotation,
                            const Eigen::Vector3d& body_rate) const;

  /// The wrench the attitude loop asks of the mixer (same formulas as attitudeLoop()).
  Wrench desiredWrench(const AttitudeCommand& cmd, const Eigen::Matrix3d& rotation,
                       const Eigen::Vector3d& body_rate) const;

  const QuadrotorParams& params() const { return params_; }
  const Se3Gains& gains() const { return gains_; }

 private:
  QuadrotorParams params_;
  Se3Gains gains_;
};

}  // namespace ompl_kino_ro::sim
