#include "ompl_kino_ro/sim/simulator.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>

namespace ompl_kino_ro::sim {
namespace {

constexpr double kRadToDeg = 180.0 / 3.14159265358979323846;

void requirePositive(double v, const char* name) {
  if (!std::isfinite(v) || !(v > 0.0))
    throw std::invalid_argument(std::string("SimOptions: ") + name + " must be finite and > 0");
}

void requireNonNegative(double v, const char* name) {
  if (!std::isfinite(v) || v < 0.0)
    throw std::invalid_argument(std::string("SimOptions: ") + name + " must be finite and >= 0");
}

/// n such that `fast` = n·`slow`, or an exception when it is not (near) an integer >= 1.
long ratio(double fast_hz, double slow_hz, const char* what) {
  const double r = fast_hz / slow_hz;
  const long n = std::lround(r);
  if (n < 1 || std::abs(r - static_cast<double>(n)) > 1e-9 * r)
    throw std::invalid_argument(std::string("SimOptions: ") + what);
  return n;
}

double tiltDeg(const Eigen::Matrix3d& r) { return std::acos(std::clamp(r(2, 2), -1.0, 1.0)) * kRadToDeg; }

Eigen::Vector3d rollPitchYaw(const Eigen::Matrix3d& r) {
  // R = Rz(yaw) Ry(pitch) Rx(roll).
  return {std::atan2(r(2, 1), r(2, 2)), std::asin(std::clamp(-r(2, 0), -1.0, 1.0)), std::atan2(r(1, 0), r(0, 0))};
}

void validateReference(const core::PiecewiseTrajectory& ref, double max_duration_s) {
  if (ref.empty()) throw std::invalid_argument("fly: the reference trajectory is empty");
  for (std::size_t i = 0; i < ref.size(); ++i) {
    if (!ref.segments()[i].isFinite()) {
      std::ostringstream os;
      os << "fly: reference segment " << i << " has a non-finite coefficient or a non-positive duration ("
         << ref.segments()[i].duration << " s)";
      throw std::invalid_argument(os.str());
    }
  }
  const double T = ref.duration();
  if (!(T <= max_duration_s)) {
    std::ostringstream os;
    os << "fly: the reference lasts " << T << " s, more than max_duration_s = " << max_duration_s << " s";
    throw std::invalid_argument(os.str());
  }
}

}  // namespace

void SimOptions::validate() const {
  params.validate();
  gains.validate();
  if (!environment.external_force_N.allFinite())
    throw std::invalid_argument("SimOptions: external force must be finite");
  if (!environment.wind_velocity_mps.allFinite())
    throw std::invalid_argument("SimOptions: wind velocity must be finite");
  if (!std::isfinite(yaw.fixed_yaw_rad)) throw std::invalid_argument("SimOptions: yaw.fixed_yaw_rad must be finite");
  requirePositive(yaw.max_rate_radps, "yaw.max_rate_radps");
  requirePositive(yaw.max_acc_radps2, "yaw.max_acc_radps2");
  requirePositive(yaw.max_lookahead_s, "yaw.max_lookahead_s");
  requireNonNegative(yaw.end_margin_s, "yaw.end_margin_s");
  requireNonNegative(yaw.min_heading_distance_m, "yaw.min_heading_distance_m");
  requirePositive(physics_rate_hz, "physics_rate_hz");
  requirePositive(control_rate_hz, "control_rate_hz");
  ratio(physics_rate_hz, control_rate_hz, "physics_rate_hz must be an integer multiple of control_rate_hz");
  requireNonNegative(log_rate_hz, "log_rate_hz");
  if (log_rate_hz > control_rate_hz) throw std::invalid_argument("SimOptions: log_rate_hz must be <= control_rate_hz");
  requireNonNegative(settle_time_s, "settle_time_s");
  requirePositive(max_duration_s, "max_duration_s");
  requireNonNegative(position_noise_std_m, "position_noise_std_m");
  requireNonNegative(velocity_noise_std_mps, "velocity_noise_std_mps");
}

FlightResult fly(const core::PiecewiseTrajectory& ref, const SimOptions& o) {
  const auto wall_start = std::chrono::steady_clock::now();
  o.validate();
  validateReference(ref, o.max_duration_s);

  const Se3Controller controller(o.params, o.gains);
  ReferenceGenerator generator(ref, o.yaw);
  std::mt19937_64 rng(o.seed);
  std::normal_distribution<double> unit_normal(0.0, 1.0);
  const auto noise = [&](double std_dev) {
    return std_dev > 0.0
               ? Eigen::Vector3d(std_dev * unit_normal(rng), std_dev * unit_normal(rng), std_dev * unit_normal(rng))
               : Eigen::Vector3d::Zero();
  };

  const double dt = 1.0 / o.physics_rate_hz;
  const double dt_control = 1.0 / o.control_rate_hz;
  const long control_every = ratio(o.physics_rate_hz, o.control_rate_hz, "rates");
  const long log_every = o.log_rate_hz > 0.0 ? std::max(1L, std::lround(o.control_rate_hz / o.log_rate_hz)) : 0;
  const double T = ref.duration();
  const double t_end = T + o.settle_time_s;
  const long steps = static_cast<long>(std::ceil(t_end * o.physics_rate_hz - 1e-9));
  const Eigen::Vector3d p_end = ref.position(T);

  FlightResult result;
  FlightMetrics& m = result.metrics;
  m.reference_duration_s = T;
  if (log_every > 0) result.log.reserve(static_cast<std::size_t>(steps / (control_every * log_every) + 2));

  QuadrotorState x = QuadrotorState::hover(ref.position(0.0), generator.initialYaw(), o.params);
  AttitudeCommand command;
  FlatReference r;
  double sum_sq_error = 0.0;
  long error_samples = 0;
  long control_updates = 0;

  // Records the tracking error (and a log row) at a position-loop instant.
  const auto observe = [&](double t, bool saturated) {
    const double e = (x.position - r.position).norm();
    sum_sq_error += e * e;
    ++error_samples;
    m.max_tracking_error_m = std::max(m.max_tracking_error_m, e);
    if (log_every > 0 && control_updates % log_every == 0) {
      FlightSample s;
      s.t_s = t;
      s.position = x.position;
      s.position_ref = r.position;
      s.velocity = x.velocity;
      s.velocity_ref = r.velocity;
      s.rpy_rad = rollPitchYaw(x.rotation);
      s.yaw_ref_rad = r.yaw_rad;
      s.tilt_deg = tiltDeg(x.rotation);
      s.motor_rpm = x.motor_rpm;
      s.tracking_error_m = e;
      s.saturated = saturated;
      result.log.push_back(s);
    }
  };

  for (long k = 0; k < steps; ++k) {
    const double t = static_cast<double>(k) * dt;
    const bool control_tick = k % control_every == 0;
    if (control_tick) {
      // Position loop at the control rate (docs/reference.md §12.3), on the (optionally noisy) estimate.
      r = generator.next(t, dt_control);
      if (!r.position.allFinite() || !r.velocity.allFinite() || !r.acceleration.allFinite() || !r.jerk.allFinite()) {
        std::ostringstream os;
        os << "fly: the reference evaluates to a non-finite value at t = " << t << " s";
        throw std::invalid_argument(os.str());
      }
      command = controller.positionLoop(r, x.position + noise(o.position_noise_std_m),
                                        x.velocity + noise(o.velocity_noise_std_mps));
    }
    // Attitude loop and mixer at the physics rate (docs/reference.md §12.2), then one RK4 step (§12.5 there).
    const MotorCommand motors = controller.attitudeLoop(command, x.rotation, x.body_rate);
    if (control_tick) {
      observe(t, motors.anySaturated());
      ++control_updates;
    }
    if (motors.anySaturated()) m.motor_saturation_s += dt;
    x = rk4Step(x, motors.rpm, dt, o.params, o.environment);
    if (!x.isFinite()) {
      std::ostringstream os;
      os << "fly: the simulated state became non-finite at t = " << t + dt << " s";
      throw std::runtime_error(os.str());
    }
    m.max_tilt_deg = std::max(m.max_tilt_deg, tiltDeg(x.rotation));
    m.max_speed_mps = std::max(m.max_speed_mps, x.velocity.norm());
  }

  m.rms_tracking_error_m = error_samples > 0 ? std::sqrt(sum_sq_error / static_cast<double>(error_samples)) : 0.0;
  m.final_position_error_m = (x.position - p_end).norm();
  m.sim_time_s = static_cast<double>(steps) * dt;
  result.final_state = x;
  m.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return result;
}

}  // namespace ompl_kino_ro::sim
