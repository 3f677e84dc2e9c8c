#pragma once
// The mixer: collective thrust and body moment -> four motor speeds, clamped to the motors' range,
// with the saturation that clamping implies (the authors' attitude layer).
// Units: N, N·m, rpm. Rotor order: 1 front, 2 back, 3 left, 4 right (quadrotor_model.h).

#include <Eigen/Core>

#include "ompl_kino_ro/sim/quadrotor_model.h"

namespace ompl_kino_ro::sim {

struct MotorCommand {
  Eigen::Vector4d rpm = Eigen::Vector4d::Zero();  ///< clamped to [rpm_min, rpm_max]: what the motors get
  /// Speeds the wrench asks for before clamping (sqrt of ω², with negative ω² read as 0).
  Eigen::Vector4d rpm_requested = Eigen::Vector4d::Zero();
  /// Per motor: the request was outside [rpm_min, rpm_max] (or needed a negative ω²), so the wrench
  /// actually produced differs from the one asked for.
  Eigen::Matrix<bool, 4, 1> saturated = Eigen::Matrix<bool, 4, 1>::Constant(false);
  bool anySaturated() const { return saturated.any(); }
};

/// The authors' mixer: ω1² = f/(4kf) − M_y/(2d kf) + M_z/(4km), ω2² = f/(4kf) + M_y/(2d kf) + M_z/(4km),
/// ω3² = f/(4kf) + M_x/(2d kf) − M_z/(4km), ω4² = f/(4kf) − M_x/(2d kf) − M_z/(4km); clamp ω² >= 0, take
/// the root, clamp to the rpm range. The exact inverse of motorWrench() inside the range.
/// Throws std::invalid_argument for a non-finite thrust or moment (rather than quietly idling).
MotorCommand mixMotors(double thrust_N, const Eigen::Vector3d& moment_Nm, const QuadrotorParams& params);

}  // namespace ompl_kino_ro::sim
