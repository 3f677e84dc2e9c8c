#pragma once
// An estimate of the force the model does not explain (wind, a push), from the accelerometer and
// the motor speeds: the accelerometer measures the specific force a_s = (thrust R e3 + F_drag + F_ext)/m
// (world frame here), the motor speeds give the thrust kf Σω_i², and the controller's drag model
// gives −c_ff |v| v, so the residual
//   d = m a_s − kf Σω_i² R e3 + c_ff |v| v
// is what wind and external forces add beyond the modelled drag. It is low-pass filtered with time
// constant τ_d (first order, exact discretisation) and the controller subtracts it from F.
// Units: N, m/s, m/s², s, rpm.

#include <Eigen/Core>

#include "ompl_kino_ro/sim/quadrotor_model.h"

namespace ompl_kino_ro::sim {

class DisturbanceObserver {
 public:
  /// `drag_coefficient`: the controller's drag model c_ff (N·s²/m²); `time_constant_s`: τ_d > 0;
  /// `step_s`: the update period. Throws std::invalid_argument for non-finite or non-positive values.
  DisturbanceObserver(const QuadrotorParams& params, double drag_coefficient, double time_constant_s, double step_s);

  /// One update: specific force (m/s², world), attitude, motor speeds (rpm), velocity estimate (m/s).
  /// Returns the new estimate (N, world).
  const Eigen::Vector3d& update(const Eigen::Vector3d& specific_force_mps2, const Eigen::Matrix3d& rotation,
                                const Eigen::Vector4d& motor_rpm, const Eigen::Vector3d& velocity_mps);

  const Eigen::Vector3d& estimate() const { return estimate_N_; }

 private:
  double mass_kg_, kf_, drag_coefficient_, blend_;
  Eigen::Vector3d estimate_N_ = Eigen::Vector3d::Zero();
};

}  // namespace ompl_kino_ro::sim
