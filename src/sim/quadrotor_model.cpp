#include "ompl_kino_ro/sim/quadrotor_model.h"

#include <Eigen/Geometry>
#include <Eigen/SVD>
#include <cmath>
#include <stdexcept>
#include <string>

namespace ompl_kino_ro::sim {
namespace {

Eigen::Matrix3d hat(const Eigen::Vector3d& w) {
  Eigen::Matrix3d m;
  m << 0.0, -w.z(), w.y(), w.z(), 0.0, -w.x(), -w.y(), w.x(), 0.0;
  return m;
}

void requirePositive(double v, const char* name) {
  if (!std::isfinite(v) || !(v > 0.0))
    throw std::invalid_argument(std::string("QuadrotorParams: ") + name + " must be finite and > 0");
}

void requireNonNegative(double v, const char* name) {
  if (!std::isfinite(v) || v < 0.0)
    throw std::invalid_argument(std::string("QuadrotorParams: ") + name + " must be finite and >= 0");
}

QuadrotorState addScaled(const QuadrotorState& x, const QuadrotorStateDot& d, double h) {
  QuadrotorState y;
  y.position = x.position + h * d.position;
  y.velocity = x.velocity + h * d.velocity;
  y.rotation = x.rotation + h * d.rotation;
  y.body_rate = x.body_rate + h * d.body_rate;
  y.motor_rpm = x.motor_rpm + h * d.motor_rpm;
  return y;
}

}  // namespace

double QuadrotorParams::hoverRpm() const { return std::sqrt(mass_kg * gravity_mps2 / (4.0 * kf)); }

double QuadrotorParams::maxThrust() const { return 4.0 * kf * rpm_max * rpm_max; }

void QuadrotorParams::validate() const {
  requirePositive(mass_kg, "mass_kg");
  requireNonNegative(gravity_mps2, "gravity_mps2");
  for (int i = 0; i < 3; ++i) requirePositive(inertia_kgm2[i], "inertia_kgm2");
  requirePositive(arm_length_m, "arm_length_m");
  requireNonNegative(prop_radius_m, "prop_radius_m");
  requirePositive(kf, "kf");
  requirePositive(km, "km");
  requireNonNegative(motor_time_constant_s, "motor_time_constant_s");
  requireNonNegative(rpm_min, "rpm_min");
  requirePositive(rpm_max, "rpm_max");
  if (!(rpm_min < rpm_max)) throw std::invalid_argument("QuadrotorParams: rpm_min must be < rpm_max");
  requireNonNegative(drag_coefficient, "drag_coefficient");
}

QuadrotorState QuadrotorState::hover(const Eigen::Vector3d& p, double yaw_rad, const QuadrotorParams& params) {
  QuadrotorState x;
  x.position = p;
  x.rotation = Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  x.motor_rpm.setConstant(params.hoverRpm());
  return x;
}

bool QuadrotorState::isFinite() const {
  return position.allFinite() && velocity.allFinite() && rotation.allFinite() && body_rate.allFinite() &&
         motor_rpm.allFinite();
}

Wrench motorWrench(const Eigen::Vector4d& rpm, const QuadrotorParams& params) {
  // Rotors 1 front (+x), 2 back (-x), 3 left (+y), 4 right (-y); 1, 2 spin CW and
  // 3, 4 CCW. A rotor at +y lifting pushes roll positive: r × f = (d, 0, 0)·f.
  const Eigen::Vector4d w2 = rpm.array().square();
  Wrench out;
  out.thrust_N = params.kf * w2.sum();
  out.moment_Nm.x() = params.kf * params.arm_length_m * (w2[2] - w2[3]);
  out.moment_Nm.y() = params.kf * params.arm_length_m * (w2[1] - w2[0]);
  out.moment_Nm.z() = params.km * (w2[0] + w2[1] - w2[2] - w2[3]);
  return out;
}

QuadrotorStateDot derivative(const QuadrotorState& x, const Eigen::Vector4d& rpm_cmd, const QuadrotorParams& params,
                             const Environment& env) {
  QuadrotorStateDot d;
  const Wrench w = motorWrench(x.motor_rpm, params);
  const Eigen::Vector3d e3 = Eigen::Vector3d::UnitZ();

  // Quadratic drag on the air-relative velocity (with wind: see Environment).
  const Eigen::Vector3d v_air = x.velocity - env.wind_velocity_mps;
  const Eigen::Vector3d f_drag = -params.drag_coefficient * v_air.norm() * v_air;
  const double g = env.gravity ? params.gravity_mps2 : 0.0;

  d.position = x.velocity;
  d.velocity =
      -g * e3 + (w.thrust_N / params.mass_kg) * (x.rotation * e3) + (env.external_force_N + f_drag) / params.mass_kg;
  d.rotation = x.rotation * hat(x.body_rate);
  const Eigen::Vector3d jw = params.inertia_kgm2.cwiseProduct(x.body_rate);
  d.body_rate = (w.moment_Nm - x.body_rate.cross(jw)).cwiseQuotient(params.inertia_kgm2);
  if (params.motor_time_constant_s > 0.0) d.motor_rpm = (rpm_cmd - x.motor_rpm) / params.motor_time_constant_s;
  return d;
}

Eigen::Matrix3d nearestRotation(const Eigen::Matrix3d& m) {
  // Polar decomposition M = U S Vᵀ -> U Vᵀ (the orthogonal factor), with the sign fixed so that
  // det = +1. The authors' simulator does the same projection via an LLT of MᵀM.
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(m, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d u = svd.matrixU();
  const Eigen::Matrix3d& v = svd.matrixV();
  if ((u * v.transpose()).determinant() < 0.0) u.col(2) = -u.col(2);
  return u * v.transpose();
}

QuadrotorState rk4Step(const QuadrotorState& x0, const Eigen::Vector4d& rpm_cmd, double dt_s,
                       const QuadrotorParams& params, const Environment& env) {
  QuadrotorState x = x0;
  if (params.motor_time_constant_s <= 0.0) x.motor_rpm = rpm_cmd;  // no lag: speeds set directly
  const QuadrotorStateDot k1 = derivative(x, rpm_cmd, params, env);
  const QuadrotorStateDot k2 = derivative(addScaled(x, k1, 0.5 * dt_s), rpm_cmd, params, env);
  const QuadrotorStateDot k3 = derivative(addScaled(x, k2, 0.5 * dt_s), rpm_cmd, params, env);
  const QuadrotorStateDot k4 = derivative(addScaled(x, k3, dt_s), rpm_cmd, params, env);
  const double h6 = dt_s / 6.0;
  QuadrotorState y;
  y.position = x.position + h6 * (k1.position + 2.0 * k2.position + 2.0 * k3.position + k4.position);
  y.velocity = x.velocity + h6 * (k1.velocity + 2.0 * k2.velocity + 2.0 * k3.velocity + k4.velocity);
  y.rotation = nearestRotation(x.rotation + h6 * (k1.rotation + 2.0 * k2.rotation + 2.0 * k3.rotation + k4.rotation));
  y.body_rate = x.body_rate + h6 * (k1.body_rate + 2.0 * k2.body_rate + 2.0 * k3.body_rate + k4.body_rate);
  y.motor_rpm = x.motor_rpm + h6 * (k1.motor_rpm + 2.0 * k2.motor_rpm + 2.0 * k3.motor_rpm + k4.motor_rpm);
  return y;
}

}  // namespace ompl_kino_ro::sim
