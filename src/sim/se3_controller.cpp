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

/// The flat outputs the thrust must produce besides gravity: the reference's a, j, s plus the drag
/// to be cancelled, D = k|v|v with k = c_ff/m, and its derivatives. With s = |v|, ṡ = v·a/s and
/// s̈ = (|a|² + v·j)/s − (v·a)²/s³: Ḋ = k(ṡ v + s a), D̈ = k(s̈ v + 2ṡ a + s j).
FlatOutputs flatOutputsWithDrag(const FlatReference& ref, double drag_per_kg) {
  FlatOutputs f;
  f.acceleration = ref.acceleration;
  f.jerk = ref.jerk;
  f.snap = ref.snap;
  f.yaw_rad = ref.yaw_rad;
  f.yaw_rate_radps = ref.yaw_rate_radps;
  f.yaw_acceleration_radps2 = ref.yaw_acceleration_radps2;
  const Eigen::Vector3d &v = ref.velocity, &a = ref.acceleration, &j = ref.jerk;
  const double s = v.norm();
  if (drag_per_kg > 0.0 && s > 0.0) {
    const double s_dot = v.dot(a) / s;
    const double s_ddot = (a.squaredNorm() + v.dot(j)) / s - s_dot * s_dot / s;
    f.acceleration += drag_per_kg * s * v;
    f.jerk += drag_per_kg * (s_dot * v + s * a);
    f.snap += drag_per_kg * (s_ddot * v + 2.0 * s_dot * a + s * j);
  }
  return f;
}

}  // namespace

Se3Gains Se3Gains::authors() {
  Se3Gains g;
  g.k_rotation = Eigen::Vector3d(1.0, 1.0, 1.0);
  g.k_omega = Eigen::Vector3d(0.07, 0.07, 0.1);
  g.body_rate_feedforward = false;
  g.angular_acceleration_feedforward = false;
  g.drag_feedforward = 0.0;
  g.feedforward_at_attitude_rate = false;
  g.motor_lag_compensation = false;
  g.disturbance_observer = false;
  return g;
}

Se3Gains Se3Gains::withoutFeedForward() const {
  Se3Gains g = *this;
  g.body_rate_feedforward = false;
  g.angular_acceleration_feedforward = false;
  g.drag_feedforward = 0.0;
  g.feedforward_at_attitude_rate = false;
  g.motor_lag_compensation = false;
  return g;
}

void Se3Gains::validate() const {
  requireGain(k_position, "k_position");
  requireGain(k_velocity, "k_velocity");
  requireGain(k_rotation, "k_rotation");
  requireGain(k_omega, "k_omega");
  if (!std::isfinite(drag_feedforward) || drag_feedforward < 0.0)
    throw std::invalid_argument("Se3Gains: drag_feedforward must be finite and >= 0");
  if (!std::isfinite(motor_response_time_constant_s) || motor_response_time_constant_s < 0.0)
    throw std::invalid_argument("Se3Gains: motor_response_time_constant_s must be finite and >= 0");
  if (!std::isfinite(disturbance_time_constant_s) || !(disturbance_time_constant_s > 0.0))
    throw std::invalid_argument("Se3Gains: disturbance_time_constant_s must be finite and > 0");
}

Se3Controller::Se3Controller(const QuadrotorParams& params, const Se3Gains& gains) : params_(params), gains_(gains) {
  params_.validate();
  gains_.validate();
}

Eigen::Vector3d Se3Controller::feedbackForce(const FlatReference& ref, const Eigen::Vector3d& p,
                                             const Eigen::Vector3d& v) const {
  // The authors' law without their ka·(a_d − a) term: its IMU input is never connected, so it is
  // only an accidental boost; their 45° tilt block is inactive unless F points down.
  return gains_.k_position.cwiseProduct(ref.position - p) + gains_.k_velocity.cwiseProduct(ref.velocity - v);
}

AttitudeCommand Se3Controller::attitudeCommand(const FlatReference& ref,
                                               const Eigen::Vector3d& feedback_force_N) const {
  const double m = params_.mass_kg, g = params_.gravity_mps2;
  const FlatOutputs flat = flatOutputsWithDrag(ref, gains_.drag_feedforward / m);
  AttitudeCommand cmd;
  cmd.force_N = feedback_force_N + m * flat.acceleration + m * g * Eigen::Vector3d::UnitZ();
  cmd.rotation = attitudeFromThrustAndYaw(cmd.force_N, ref.yaw_rad);
  if (gains_.body_rate_feedforward || gains_.angular_acceleration_feedforward) {
    const FlatState fs = flatState(flat, m, g);
    // World frame: d/dt (R ω) = R ω̇ because ω × ω = 0, so both rotate with the flat attitude.
    if (gains_.body_rate_feedforward) cmd.body_rate_world = fs.rotation * fs.body_rate;
    if (gains_.angular_acceleration_feedforward) cmd.angular_acceleration_world = fs.rotation * fs.body_acceleration;
  }
  return cmd;
}

AttitudeCommand Se3Controller::positionLoop(const FlatReference& ref, const Eigen::Vector3d& p,
                                            const Eigen::Vector3d& v) const {
  return attitudeCommand(ref, feedbackForce(ref, p, v));
}

Wrench Se3Controller::desiredWrench(const AttitudeCommand& cmd, const Eigen::Matrix3d& r,
                                    const Eigen::Vector3d& w) const {
  const Eigen::Matrix3d& rd = cmd.rotation;
  Wrench out;
  // Thrust only while the attitude error is below 90° (Ψ < 1), as the authors' attitude layer does.
  const double psi = 0.5 * (3.0 - (rd.transpose() * r).trace());
  out.thrust_N = psi < 1.0 ? cmd.force_N.dot(r.col(2)) : 0.0;
  const Eigen::Vector3d w_d = r.transpose() * cmd.body_rate_world;  // ω_d in the body frame
  const Eigen::Vector3d e_r = 0.5 * vee(rd.transpose() * r - r.transpose() * rd);
  const Eigen::Vector3d e_w = w - w_d;
  const Eigen::Vector3d jw = params_.inertia_kgm2.cwiseProduct(w);
  out.moment_Nm = -gains_.k_rotation.cwiseProduct(e_r) - gains_.k_omega.cwiseProduct(e_w) + w.cross(jw);
  if (gains_.angular_acceleration_feedforward) {
    // Lee et al. 2010: −J(ω × Rᵀ R_d Ω_d − Rᵀ R_d Ω̇_d), with R_d Ω_d, R_d Ω̇_d the world-frame
    // ω_d, ω̇_d; the time derivative of Rᵀ ω_d,world seen from the body is −ω × w_d + Rᵀ ω̇_d,world.
    const Eigen::Vector3d alpha_d = r.transpose() * cmd.angular_acceleration_world;
    out.moment_Nm -= params_.inertia_kgm2.cwiseProduct(w.cross(w_d) - alpha_d);
  }
  return out;
}

MotorCommand Se3Controller::attitudeLoop(const AttitudeCommand& cmd, const Eigen::Matrix3d& r,
                                         const Eigen::Vector3d& w) const {
  const Wrench wr = desiredWrench(cmd, r, w);
  return mixMotors(wr.thrust_N, wr.moment_Nm, params_);
}

}  // namespace ompl_kino_ro::sim
