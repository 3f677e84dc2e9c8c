#include "ompl_kino_ro/sim/disturbance_observer.h"

#include <cmath>
#include <stdexcept>

namespace ompl_kino_ro::sim {

DisturbanceObserver::DisturbanceObserver(const QuadrotorParams& params, double drag_coefficient, double time_constant_s,
                                         double step_s)
    : mass_kg_(params.mass_kg), kf_(params.kf), drag_coefficient_(drag_coefficient) {
  if (!std::isfinite(drag_coefficient) || drag_coefficient < 0.0)
    throw std::invalid_argument("DisturbanceObserver: the drag coefficient must be finite and >= 0");
  if (!std::isfinite(time_constant_s) || !(time_constant_s > 0.0))
    throw std::invalid_argument("DisturbanceObserver: the time constant must be finite and > 0");
  if (!std::isfinite(step_s) || !(step_s > 0.0))
    throw std::invalid_argument("DisturbanceObserver: the step must be finite and > 0");
  blend_ = 1.0 - std::exp(-step_s / time_constant_s);
}

const Eigen::Vector3d& DisturbanceObserver::update(const Eigen::Vector3d& specific_force_mps2,
                                                   const Eigen::Matrix3d& rotation, const Eigen::Vector4d& motor_rpm,
                                                   const Eigen::Vector3d& velocity_mps) {
  const double thrust_N = kf_ * motor_rpm.squaredNorm();
  const Eigen::Vector3d residual = mass_kg_ * specific_force_mps2 - thrust_N * rotation.col(2) +
                                   drag_coefficient_ * velocity_mps.norm() * velocity_mps;
  estimate_N_ += blend_ * (residual - estimate_N_);
  return estimate_N_;
}

}  // namespace ompl_kino_ro::sim
