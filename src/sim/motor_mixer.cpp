#include "ompl_kino_ro/sim/motor_mixer.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace ompl_kino_ro::sim {

MotorCommand mixMotors(double thrust_N, const Eigen::Vector3d& moment_Nm, const QuadrotorParams& params) {
  if (!std::isfinite(thrust_N) || !moment_Nm.allFinite())
    throw std::invalid_argument("mixMotors: the requested thrust or moment is not finite");
  const double kf = params.kf, km = params.km, d = params.arm_length_m;
  const double base = thrust_N / (4.0 * kf);
  const double mx = moment_Nm.x() / (2.0 * d * kf), my = moment_Nm.y() / (2.0 * d * kf),
               mz = moment_Nm.z() / (4.0 * km);
  const Eigen::Vector4d w2(base - my + mz, base + my + mz, base + mx - mz, base - mx - mz);

  // A relative tolerance keeps round-off at exactly rpm_min / rpm_max from counting as saturation.
  const double tol = 1e-9 * params.rpm_max;
  MotorCommand out;
  for (int i = 0; i < 4; ++i) {
    const double req = w2[i] > 0.0 ? std::sqrt(w2[i]) : 0.0;
    out.rpm_requested[i] = req;
    out.rpm[i] = std::clamp(req, params.rpm_min, params.rpm_max);
    out.saturated[i] = req < params.rpm_min - tol || req > params.rpm_max + tol;
  }
  return out;
}

}  // namespace ompl_kino_ro::sim
