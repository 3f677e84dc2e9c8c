#pragma once
// Motor-lag compensation in the mixer command. The motors follow their command through a first-order
// lag, ω̇ = (u − ω)/τ (quadrotor_model.h), so a wanted speed ω_w reaches them τ late. Over one
// attitude-loop step h with u held, ω⁺ = a ω + (1 − a) u with a = e^(−h/τ). The compensator keeps a
// model ω̂ of the motor speeds (driven by the commands it actually sent, after clamping, so no speed
// sensor is needed) and sends the u for which the model reaches ω_w + (ω̂ − ω_w)·b by the end of the
// step, b = e^(−h/τ_c):
//   u = ((1 − b) ω_w + (b − a) ω̂) / (1 − a),
// i.e. the motors respond with the time constant τ_c instead of τ (τ_c = 0: they reach ω_w within
// the step). u is clamped to the rpm range. Units: s, rpm.

#include <Eigen/Core>

#include "ompl_kino_ro/sim/motor_mixer.h"
#include "ompl_kino_ro/sim/quadrotor_model.h"

namespace ompl_kino_ro::sim {

class MotorLagCompensator {
 public:
  /// `step_s`: the attitude-loop period h; `response_time_constant_s`: τ_c >= 0. The model starts at
  /// `initial_rpm` (the motors' speeds when the flight starts). Throws std::invalid_argument for
  /// h <= 0, τ_c < 0 or non-finite values.
  MotorLagCompensator(const QuadrotorParams& params, double step_s, double response_time_constant_s,
                      const Eigen::Vector4d& initial_rpm);

  /// The command for this step: `wanted.rpm` replaced by the compensated, clamped u (rpm_requested
  /// and the saturation flags are the wanted speeds', unchanged). Advances the motor model by one
  /// step. With τ = 0 (motors without lag) it returns `wanted` unchanged.
  MotorCommand command(const MotorCommand& wanted);

  const Eigen::Vector4d& modelRpm() const { return model_rpm_; }

 private:
  double rpm_min_, rpm_max_;
  double a_ = 0.0, b_ = 0.0;  ///< e^(−h/τ), e^(−h/τ_c)
  bool active_ = false;
  Eigen::Vector4d model_rpm_;
};

}  // namespace ompl_kino_ro::sim
