#pragma once
// Flies a planned trajectory: the quadrotor plant (quadrotor_model.h) integrated with RK4 at the
// physics rate; at that rate the reference (reference_generator.h), the controller's attitude command
// and attitude loop, the mixer and the motor-lag compensation; the position feedback at the control
// rate on the (optionally noisy) state estimate; optional wind, gusts and position noise, all seeded.
// One entry point, fly(); the rest are plain structs.
//
// Units: s, m, m/s, rad, deg (tilt), rpm, N. Frame: world (z up).
// The simulator knows nothing of obstacles: give SimOptions::clearance (e.g. a World's clearance)
// to have the clearance of the flown positions measured.

#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <vector>

#include "ompl_kino_ro/core/piecewise_trajectory.h"
#include "ompl_kino_ro/sim/flight_log.h"
#include "ompl_kino_ro/sim/quadrotor_model.h"
#include "ompl_kino_ro/sim/reference_generator.h"
#include "ompl_kino_ro/sim/se3_controller.h"

namespace ompl_kino_ro::sim {

/// Turbulence on top of Environment::wind_velocity_mps: each axis of the gust velocity is an
/// Ornstein–Uhlenbeck process (first-order, exponentially correlated Gaussian), drawn from its
/// stationary distribution at t = 0 and seeded by SimOptions::seed.
struct WindGusts {
  double std_mps = 0.0;          ///< stationary standard deviation per axis; 0 = no gusts
  double time_constant_s = 2.0;  ///< correlation time
};

struct SimOptions {
  QuadrotorParams params;
  Se3Gains gains;
  Environment environment;  ///< wind (constant force and/or wind velocity), gravity switch
  WindGusts gusts;
  YawOptions yaw;

  double physics_rate_hz = 1000.0;  ///< plant integration, reference, attitude loop (the authors' 1 kHz)
  double control_rate_hz = 200.0;   ///< position feedback; must divide physics_rate_hz (the authors' 200 Hz)
  /// Flight-log rate; rounded to control_rate_hz / n for an integer n >= 1. 0 records no log.
  double log_rate_hz = 200.0;
  /// Time flown after the reference ends, holding its final position (s).
  double settle_time_s = 1.0;
  /// Longest reference accepted (s): longer ones are rejected rather than simulated for hours.
  double max_duration_s = 3600.0;

  /// Gaussian noise (standard deviations) on the position and velocity the position loop sees;
  /// 0 (the default) is a perfect state estimate. Attitude and body rate are always exact.
  double position_noise_std_m = 0.0;
  double velocity_noise_std_mps = 0.0;
  std::uint64_t seed = 1;  ///< seeds the noise and the gusts; the flight is deterministic for a seed

  /// Optional: clearance (m, <= 0 in contact) of the vehicle at a position, evaluated at the true
  /// position at every position-loop update; fills FlightMetrics' clearance figures.
  std::function<double(const Eigen::Vector3d&)> clearance;
  /// FlightMetrics::time_near_obstacle_s counts the time with clearance below this (m).
  double near_obstacle_distance_m = 0.05;

  /// Throws std::invalid_argument naming the first bad option.
  void validate() const;
};

/// Summary of a flight.
struct FlightMetrics {
  /// RMS and max of |p − p_ref| over every position-loop update, from t = 0 to the end of the
  /// settle time (after the reference ends, p_ref is its final point).
  double rms_tracking_error_m = 0.0;
  double max_tracking_error_m = 0.0;
  /// RMS and max of the wrapped difference between the flown heading (headingOf(), the controller's
  /// yaw convention) and the reference yaw, over the same instants (rad).
  double rms_yaw_error_rad = 0.0;
  double max_yaw_error_rad = 0.0;
  double final_position_error_m = 0.0;  ///< |p − p_end| when the simulation stops
  double max_tilt_deg = 0.0;            ///< over every physics step
  /// Time (s) during which at least one wanted motor speed was outside [rpm_min, rpm_max] (the
  /// wrench asked for could not be produced).
  double motor_saturation_s = 0.0;
  double max_speed_mps = 0.0;
  double reference_duration_s = 0.0;
  double sim_time_s = 0.0;   ///< simulated time: reference duration + settle time
  double wall_time_s = 0.0;  ///< real time fly() took

  /// With SimOptions::clearance (else NaN, and 0 s near obstacles): the smallest clearance of the
  /// flown positions (m; <= 0 is a contact), when and where it happened, and the time spent with
  /// clearance below SimOptions::near_obstacle_distance_m (position-loop updates × their period).
  double min_clearance_m = 0.0;
  double closest_approach_t_s = 0.0;
  Eigen::Vector3d closest_approach_position = Eigen::Vector3d::Zero();
  double time_near_obstacle_s = 0.0;
  bool clearance_measured = false;
};

struct FlightResult {
  FlightMetrics metrics;
  std::vector<FlightSample> log;
  QuadrotorState final_state;
};

/// Starts in hover at ref's start (yaw: ReferenceGenerator::initialYaw()) and flies ref, then the
/// settle time. Throws std::invalid_argument for an empty reference, a non-finite or non-positive
/// segment, a reference that evaluates to non-finite values or makes the controller ask for a
/// non-finite wrench, a reference longer than max_duration_s, or bad options; std::runtime_error
/// if the simulated state becomes non-finite. Messages name the segment or the time.
FlightResult fly(const core::PiecewiseTrajectory& ref, const SimOptions& options = {});

}  // namespace ompl_kino_ro::sim
