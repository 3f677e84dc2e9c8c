#include "ompl_kino_ro/sim/se3_controller.h"

#include <Eigen/Geometry>
#include <cmath>
#include <stdexcept>
#include <string>

#include "ompl_kino_ro/sim/differential_flatness.h"

namespace ompl_kino_ro::sim {
namespace {

Eigen::Vector3d vee(const Eigen::Matrix3d& s) { return {s(2, 1), s(0, 2), s(1, 0)}; }

void requireGain(const Eigen::Vector3d& k, const char* name) {
  if (!k.allFinite() || (k.array() < 0.0).any())
    throw std::invalid_argument(std::string("Se3Gains: ") + name + " must be finite and >= 0");
}

}  // namespace

void Se3Gains::validate() const {
  requireGain(k_position, "k_position");
  requireGain(k_velocity, "k_velocity");
  requireGain(k_rotation, "k_rotation");
  requireGain(k_omega, "k_omega");
  if (!std::isfinite(drag_feedforward) || drag_feedforward < 0.0)
    throw std::invalid_argument("Se3Gains: drag_feedforward must be finite and >= 0");
}

Se3Controller::Se3Controller(const QuadrotorParams& params, const Se3Gains& gains) : params_(params), gains_(gains) {
  params_.validate();
  gains_.validate();
}

AttitudeCommand Se3Controller::positionLoop(const FlatReference& ref, const Eigen::Vector3d& p,
                                            const Eigen::Vector3d& v) const {
  const double m = params_.mass_kg, g = params_.gravity_mps2;
  // The acceleration the thrust must supply besides gravity: a_d, plus the drag to be cancelled,
  // a_drag = (c_ff/m)|v_d| v_d, and its rate (c_ff/m)(|v_d| a_d + (v_d·a_d / |v_d|) v_d) for the jerk.
  Eigen::Vector3d acc = ref.acceleration, jerk = ref.jerk;
  const double speed = ref.velocity.norm();
  if (gains_.drag_feedforward > 0.0 && speed > 0.0) {
    const double k = gains_.drag_feedforward / m;
    acc += k * speed * ref.velocity;
    jerk += k * (speed * ref.acceleration + (ref.velocity.dot(ref.acceleration) / speed) * ref.velocity);
  }
  AttitudeCommand cmd;
  // docs/reference.md §12.3, without the ka·(a_d − a) term, whose input the authors never connect
  // (their 45° tilt block is inactive).
  cmd.force_N = gains_.k_position.cwiseProduct(ref.position - p) + gains_.k_velocity.cwiseProduct(ref.velocity - v) +
                m * acc + m * g * Eigen::Vector3d::UnitZ();
  cmd.rotation = attitudeFromThrustAndYaw(cmd.force_N, ref.yaw_rad);
  if (gains_.body_rate_feedforward) {
    // ω_d from the reference's flat outputs (§12.5 step 4), carried in the world frame so that
    // e_Ω = ω − Rᵀ(R_flat ω_d) stays consistent when feedback tilts R_d away from R_flat.
    const FlatState fs = flatState(acc, jerk, ref.yaw_rad, ref.yaw_rate_radps, m, g);
    cmd.body_rate_world = fs.rotation * fs.body_rate;
  }
  return cmd;
}

Wrench Se3Controller::desiredWrench(const AttitudeCommand& cmd, const Eigen::Matrix3d& r,
                                    const Eigen::Vector3d& w) const {
  const Eigen::Matrix3d& rd = cmd.rotation;
  Wrench out;
  // §12.2: thrust only while the attitude error is below 90° (Ψ < 1).
  const double psi = 0.5 * (3.0 - (rd.transpose() * r).trace());
  out.thrust_N = psi < 1.0 ? cmd.force_N.dot(r.col(2)) : 0.0;
  const Eigen::Vector3d e_r = 0.5 * vee(rd.transpose() * r - r.transpose() * rd);
  const Eigen::Vector3d e_w = w - r.transpose() * cmd.body_rate_world;
  const Eigen::Vector3d jw = params_.inertia_kgm2.cwiseProduct(w);
  out.moment_Nm = -gains_.k_rotation.cwiseProduct(e_r) - gains_.k_omega.cwiseProduct(e_w) + w.cross(jw);
  return out;
}

MotorCommand Se3Controller::attitudeLoop(const AttitudeCommand& cmd, const Eigen::Matrix3d& r,
                                         const Eigen::Vector3d& w) const {
  const Wrench wr = desiredWrench(cmd, r, w);
  return mixMotors(wr.thrust_N, wr.moment_Nm, params_);
}

}  // namespace ompl_kino_ro::sim
