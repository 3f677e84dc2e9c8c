#include "ompl_kino_ro/sim/simulator.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>

#include "ompl_kino_ro/sim/differential_flatness.h"
#include "ompl_kino_ro/sim/disturbance_observer.h"
#include "ompl_kino_ro/sim/motor_lag_compensator.h"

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

/// Gaussian draws for one flight: the estimate noise and the gusts use separate streams of the same
/// seed, so switching gusts on does not change the noise sequence.
class Disturbances {
 public:
  Disturbances(const SimOptions& o, double dt_s)
      : noise_rng_(o.seed), gust_rng_(o.seed ^ kGustStream), gust_std_(o.gusts.std_mps) {
    decay_ = std::exp(-dt_s / o.gusts.time_constant_s);
    if (gust_std_ > 0.0) gust_ = gust_std_ * normal3(gust_rng_);  // stationary start
  }
  Eigen::Vector3d noise(double std_dev) {
    return std_dev > 0.0 ? Eigen::Vector3d(std_dev * normal3(noise_rng_)) : Eigen::Vector3d::Zero();
  }
  /// The gust velocity for this step, then one Ornstein–Uhlenbeck step:
  /// g⁺ = e^(−h/T) g + σ sqrt(1 − e^(−2h/T)) n.
  Eigen::Vector3d nextGust() {
    const Eigen::Vector3d g = gust_;
    if (gust_std_ > 0.0) gust_ = decay_ * gust_ + gust_std_ * std::sqrt(1.0 - decay_ * decay_) * normal3(gust_rng_);
    return g;
  }

 private:
  static constexpr std::uint64_t kGustStream = 0x9e3779b97f4a7c15ULL;
  Eigen::Vector3d normal3(std::mt19937_64& rng) { return {unit_normal_(rng), unit_normal_(rng), unit_normal_(rng)}; }
  std::mt19937_64 noise_rng_, gust_rng_;
  std::normal_distribution<double> unit_normal_{0.0, 1.0};
  double gust_std_, decay_ = 0.0;
  Eigen::Vector3d gust_ = Eigen::Vector3d::Zero();
};

double gravity(const SimOptions& o) { return o.environment.gravity ? o.params.gravity_mps2 : 0.0; }

void requireFinite(const FlatReference& r, double t) {
  if (!r.position.allFinite() || !r.velocity.allFinite() || !r.acceleration.allFinite() || !r.jerk.allFinite() ||
      !r.snap.allFinite() || !std::isfinite(r.yaw_rad) || !std::isfinite(r.yaw_rate_radps) ||
      !std::isfinite(r.yaw_acceleration_radps2)) {
    std::ostringstream os;
    os << "fly: the reference evaluates to a non-finite value at t = " << t << " s";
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
  requirePositive(yaw.heading_gain_per_s, "yaw.heading_gain_per_s");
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
  requireNonNegative(gusts.std_mps, "gusts.std_mps");
  requirePositive(gusts.time_constant_s, "gusts.time_constant_s");
  requireNonNegative(near_obstacle_distance_m, "near_obstacle_distance_m");
  if (yaw.mode == YawMode::kProfile && yaw.profile.empty())
    throw std::invalid_argument("SimOptions: yaw mode kProfile needs a yaw profile");
}

FlightResult fly(const core::PiecewiseTrajectory& ref, const SimOptions& o) {
  const auto wall_start = std::chrono::steady_clock::now();
  o.validate();
  validateReference(ref, o.max_duration_s);

  const Se3Controller controller(o.params, o.gains);
  ReferenceGenerator generator(ref, o.yaw);

  const double dt = 1.0 / o.physics_rate_hz;
  const double dt_control = 1.0 / o.control_rate_hz;
  const long control_every = ratio(o.physics_rate_hz, o.control_rate_hz, "rates");
  const long log_every = o.log_rate_hz > 0.0 ? std::max(1L, std::lround(o.control_rate_hz / o.log_rate_hz)) : 0;
  const double T = ref.duration();
  const double t_end = T + o.settle_time_s;
  const long steps = static_cast<long>(std::ceil(t_end * o.physics_rate_hz - 1e-9));
  const Eigen::Vector3d p_end = ref.position(T);
  Disturbances disturbances(o, dt);

  FlightResult result;
  FlightMetrics& m = result.metrics;
  m.reference_duration_s = T;
  m.clearance_measured = static_cast<bool>(o.clearance);
  m.min_clearance_m =
      m.clearance_measured ? std::numeric_limits<double>::infinity() : std::numeric_limits<double>::quiet_NaN();
  if (log_every > 0) result.log.reserve(static_cast<std::size_t>(steps / (control_every * log_every) + 2));

  QuadrotorState x = QuadrotorState::hover(ref.position(0.0), generator.initialYaw(), o.params);
  MotorLagCompensator lag(o.params, dt, o.gains.motor_response_time_constant_s, x.motor_rpm);
  DisturbanceObserver observer(o.params, o.gains.drag_feedforward, o.gains.disturbance_time_constant_s, dt);
  AttitudeCommand command;
  Eigen::Vector3d feedback = Eigen::Vector3d::Zero(), velocity_estimate = Eigen::Vector3d::Zero();
  double sum_sq_error = 0.0, sum_sq_yaw_error = 0.0;
  long error_samples = 0;
  long control_updates = 0;

  // Records the tracking errors, the clearance and a log row at a position-loop instant.
  const auto observe = [&](double t, const FlatReference& r, bool saturated) {
    const double e = (x.position - r.position).norm();
    const double heading = headingOf(x.rotation);
    const double yaw_error = std::abs(wrapAngle(heading - r.yaw_rad));
    sum_sq_error += e * e;
    sum_sq_yaw_error += yaw_error * yaw_error;
    ++error_samples;
    m.max_tracking_error_m = std::max(m.max_tracking_error_m, e);
    m.max_yaw_error_rad = std::max(m.max_yaw_error_rad, yaw_error);
    if (o.clearance) {
      const double c = o.clearance(x.position);
      if (c < m.min_clearance_m) {
        m.min_clearance_m = c;
        m.closest_approach_t_s = t;
        m.closest_approach_position = x.position;
      }
      if (c < o.near_obstacle_distance_m) m.time_near_obstacle_s += dt_control;
    }
    if (log_every > 0 && control_updates % log_every == 0) {
      FlightSample s;
      s.t_s = t;
      s.position = x.position;
      s.position_ref = r.position;
      s.velocity = x.velocity;
      s.velocity_ref = r.velocity;
      s.rpy_rad = rollPitchYaw(x.rotation);
      s.yaw_ref_rad = r.yaw_rad;
      s.heading_rad = heading;
      s.tilt_deg = tiltDeg(x.rotation);
      s.motor_rpm = x.motor_rpm;
      s.tracking_error_m = e;
      s.saturated = saturated;
      result.log.push_back(s);
    }
  };

  Environment env = o.environment;
  for (long k = 0; k < steps; ++k) {
    const double t = static_cast<double>(k) * dt;
    const bool control_tick = k % control_every == 0;
    // The reference at every physics step (the yaw generator is a filter stepped at this rate).
    const FlatReference r = generator.next(t, dt);
    requireFinite(r, t);
    if (control_tick) {
      // Position feedback at the control rate, on the (optionally noisy) estimate.
      const Eigen::Vector3d p_estimate = x.position + disturbances.noise(o.position_noise_std_m);
      velocity_estimate = x.velocity + disturbances.noise(o.velocity_noise_std_mps);
      feedback = controller.feedbackForce(r, p_estimate, velocity_estimate);
    }
    env.wind_velocity_mps = o.environment.wind_velocity_mps + disturbances.nextGust();
    if (o.gains.disturbance_observer) {
      // The accelerometer: the specific force v̇ + g e3 at the start of this step (exact).
      const Eigen::Vector3d specific_force =
          derivative(x, x.motor_rpm, o.params, env).velocity + gravity(o) * Eigen::Vector3d::UnitZ();
      observer.update(specific_force, x.rotation, x.motor_rpm, velocity_estimate);
    }
    if (control_tick || o.gains.feedforward_at_attitude_rate)
      command = controller.attitudeCommand(r, feedback - observer.estimate());
    // Attitude loop, mixer and lag compensation at the physics rate, then one RK4 step.
    const MotorCommand wanted = controller.attitudeLoop(command, x.rotation, x.body_rate);
    const MotorCommand motors = o.gains.motor_lag_compensation ? lag.command(wanted) : wanted;
    if (control_tick) {
      observe(t, r, motors.anySaturated());
      ++control_updates;
    }
    if (motors.anySaturated()) m.motor_saturation_s += dt;
    x = rk4Step(x, motors.rpm, dt, o.params, env);
    if (!x.isFinite()) {
      std::ostringstream os;
      os << "fly: the simulated state became non-finite at t = " << t + dt << " s";
      throw std::runtime_error(os.str());
    }
    m.max_tilt_deg = std::max(m.max_tilt_deg, tiltDeg(x.rotation));
    m.max_speed_mps = std::max(m.max_speed_mps, x.velocity.norm());
  }

  const double n = static_cast<double>(std::max(error_samples, 1L));
  m.rms_tracking_error_m = std::sqrt(sum_sq_error / n);
  m.rms_yaw_error_rad = std::sqrt(sum_sq_yaw_error / n);
  m.final_position_error_m = (x.position - p_end).norm();
  m.sim_time_s = static_cast<double>(steps) * dt;
  result.final_state = x;
  m.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return result;
}

}  // namespace ompl_kino_ro::sim
