#include "ompl_kino_ro/sim/motor_lag_compensator.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace ompl_kino_ro::sim {

MotorLagCompensator::MotorLagCompensator(const QuadrotorParams& params, double step_s, double response_time_constant_s,
                                         const Eigen::Vector4d& initial_rpm)
    : rpm_min_(params.rpm_min), rpm_max_(params.rpm_max), model_rpm_(initial_rpm) {
  if (!std::isfinite(step_s) || !(step_s > 0.0))
    throw std::invalid_argument("MotorLagCompensator: the step must be finite and > 0");
  if (!std::isfinite(response_time_constant_s) || response_time_constant_s < 0.0)
    throw std::invalid_argument("MotorLagCompensator: the response time constant must be finite and >= 0");
  if (!initial_rpm.allFinite()) throw std::invalid_argument("MotorLagCompensator: the initial speeds must be finite");
  const double tau = params.motor_time_constant_s;
  active_ = tau > 0.0;
  if (active_) {
    a_ = std::exp(-step_s / tau);
    b_ = response_time_constant_s > 0.0 ? std::exp(-step_s / response_time_constant_s) : 0.0;
  }
}

MotorCommand MotorLagCompensator::command(const MotorCommand& wanted) {
  if (!active_) return wanted;
  MotorCommand out = wanted;
  for (int i = 0; i < 4; ++i) {
    const double u = ((1.0 - b_) * wanted.rpm[i] + (b_ - a_) * model_rpm_[i]) / (1.0 - a_);
    out.rpm[i] = std::clamp(u, rpm_min_, rpm_max_);
  }
  model_rpm_ = a_ * model_rpm_ + (1.0 - a_) * out.rpm;
  return out;
}

}  // namespace ompl_kino_ro::sim
