#pragma once
// Flies a planned trajectory: the quadrotor plant (quadrotor_model.h) integrated with RK4 at the
// physics rate, the SE(3) controller's position loop at the control rate and its attitude loop and
// mixer at the physics rate (docs/reference.md §12.5), and the reference generator
// (§12.4). One entry point, fly(); the rest are plain structs.
//
// Units: s, m, m/s, rad, deg (tilt), rpm, N. Frame: world (z up).
// The simulator knows nothing of obstacles: FlightResult::log carries the flown positions so the
// caller can compute clearance against its world (the `fly` command does).

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "ompl_kino_ro/core/piecewise_trajectory.h"
#include "ompl_kino_ro/sim/flight_log.h"
#include "ompl_kino_ro/sim/quadrotor_model.h"
#include "ompl_kino_ro/sim/reference_generator.h"
#include "ompl_kino_ro/sim/se3_controller.h"

namespace ompl_kino_ro::sim {

struct SimOptions {
  QuadrotorParams params;
  Se3Gains gains;
  Environment environment;  ///< wind (constant force and/or wind velocity), gravity switch
  YawOptions yaw;

  double physics_rate_hz = 1000.0;  ///< plant integration and attitude loop (docs/reference.md §12.2: 1 kHz)
  double control_rate_hz = 200.0;   ///< position loop; must divide physics_rate_hz (§12.3 there: 200 Hz)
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
  std::uint64_t seed = 1;  ///< seeds the noise; the flight is deterministic for a given seed

  /// Throws std::invalid_argument naming the first bad option.
  void validate() const;
};

/// Summary of a flight (the `fly` summary.json keys of docs/simulator.md, except min_clearance_m, which
/// needs the world).
struct FlightMetrics {
  /// RMS and max of |p − p_ref| over every position-loop update, from t = 0 to the end of the
  /// settle time (after the reference ends, p_ref is its final point).
  double rms_tracking_error_m = 0.0;
  double max_tracking_error_m = 0.0;
  double final_position_error_m = 0.0;  ///< |p − p_end| when the simulation stops
  double max_tilt_deg = 0.0;            ///< over every physics step
  /// Time (s) during which at least one motor command was clamped to [rpm_min, rpm_max].
  double motor_saturation_s = 0.0;
  double max_speed_mps = 0.0;
  double reference_duration_s = 0.0;
  double sim_time_s = 0.0;   ///< simulated time: reference duration + settle time
  double wall_time_s = 0.0;  ///< real time fly() took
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
