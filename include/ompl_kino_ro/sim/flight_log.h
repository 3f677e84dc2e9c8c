#pragma once
// The flight log: one row per log instant of a simulated flight, and its CSV form.
// Units: s, m, m/s, rad, deg (tilt), rpm. Frame: world (z up); attitude as Z-Y-X roll/pitch/yaw and
// as the controller's heading.

#include <Eigen/Core>
#include <string>
#include <vector>

namespace ompl_kino_ro::sim {

/// One row of the flight log, at SimOptions::log_rate_hz.
struct FlightSample {
  double t_s = 0.0;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();      ///< flown, m
  Eigen::Vector3d position_ref = Eigen::Vector3d::Zero();  ///< reference, m
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();      ///< flown, m/s
  Eigen::Vector3d velocity_ref = Eigen::Vector3d::Zero();  ///< reference, m/s
  Eigen::Vector3d rpy_rad = Eigen::Vector3d::Zero();       ///< roll, pitch, yaw (Z-Y-X), rad
  double yaw_ref_rad = 0.0;                                ///< the reference heading ψ_d
  /// The flown heading in the controller's convention (headingOf(), differential_flatness.h): what
  /// yaw_ref_rad is compared with. rpy_rad.z() is the Z-Y-X yaw, which differs when rolled and pitched.
  double heading_rad = 0.0;
  double tilt_deg = 0.0;  ///< angle between body z and world z
  Eigen::Vector4d motor_rpm = Eigen::Vector4d::Zero();
  double tracking_error_m = 0.0;  ///< |p − p_ref|
  bool saturated = false;         ///< a motor command was clamped at this instant
};

/// Writes the log as CSV with a header row (columns: t, p, p_ref, v, v_ref, roll/pitch/yaw,
/// yaw_ref, tilt, 4 rpm, error, saturated, heading). Throws std::runtime_error if the file cannot be written.
void writeFlightLogCsv(const std::vector<FlightSample>& log, const std::string& path);

}  // namespace ompl_kino_ro::sim
