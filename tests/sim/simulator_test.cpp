// The simulator end to end: hover, rest-to-rest, circle, disturbances, saturation, bad input,
// noise, logging. Thresholds come from the physics (see each test) and are well inside what a
// wrong sign, a missing feed-forward or a wrong gain would produce.
#include "ompl_kino_ro/sim/simulator.h"

#include <gtest/gtest.h>

#include <Eigen/LU>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <stdexcept>
#include <string>

#include "reference_trajectories.h"

namespace ompl_kino_ro::sim {
namespace {

using test::circle;
using test::restToRest;

constexpr double kPi = 3.14159265358979323846;

double orthonormalityError(const Eigen::Matrix3d& r) {
  return (r.transpose() * r - Eigen::Matrix3d::Identity()).norm() + std::abs(r.determinant() - 1.0);
}

TEST(Simulator, HoverStaysPut) {
  SimOptions o;
  o.yaw.mode = YawMode::kFixed;
  o.yaw.fixed_yaw_rad = 0.5;
  const Eigen::Vector3d p(1, -2, 3);
  const FlightResult r = fly(restToRest(p, p, 5.0), o);
  EXPECT_LT(r.metrics.max_tracking_error_m, 1e-3);
  EXPECT_LT(r.metrics.max_tilt_deg, 0.1);
  EXPECT_EQ(r.metrics.motor_saturation_s, 0.0);
  EXPECT_NEAR(r.metrics.sim_time_s, 6.0, 1e-9);  // 5 s plus the 1 s settle time
  EXPECT_NEAR(r.log.back().rpy_rad.z(), 0.5, 1e-6);
  EXPECT_LT((r.final_state.position - p).norm(), 1e-3);
}

// 10 m in 4 s, rest to rest: peak 4.7 m/s and 3.6 m/s² (tilt ≈ 20°). The authors' controller does
// not model drag (≈ 0.47 N at the peak), whose error through K_x = 5.7 N/m is centimetres; with the
// drag and body-rate feed-forward the rest is motor lag: millimetres.
TEST(Simulator, TracksAStraightQuintic) {
  const auto ref = restToRest({0, 0, 1}, {10, 0, 1}, 4.0);
  SimOptions o;
  o.gains = Se3Gains::authors();
  o.gains.body_rate_feedforward = true;
  const FlightResult r = fly(ref, o);
  EXPECT_LT(r.metrics.rms_tracking_error_m, 0.05);
  EXPECT_LT(r.metrics.max_tracking_error_m, 0.10);
  EXPECT_LT(r.metrics.final_position_error_m, 0.02);
  EXPECT_EQ(r.metrics.motor_saturation_s, 0.0);
  const double expected_tilt = std::atan(5.7735 * 10.0 / 16.0 / 9.81) * 180.0 / kPi;  // peak a = 10√3/3·Δ/T²
  EXPECT_NEAR(r.metrics.max_tilt_deg, expected_tilt, 2.0);
  EXPECT_NEAR(r.metrics.max_speed_mps, 1.875 * 10.0 / 4.0, 0.1);

  o.gains.drag_feedforward = o.params.drag_coefficient;
  const FlightResult comp = fly(ref, o);
  EXPECT_LT(comp.metrics.rms_tracking_error_m, 0.01);
  EXPECT_LT(comp.metrics.rms_tracking_error_m, 0.5 * r.metrics.rms_tracking_error_m);
}

TEST(Simulator, BodyRateFeedForwardReducesTrackingError) {
  SimOptions o;
  o.params.drag_coefficient = 0.0;  // isolate the attitude lag
  const auto ref = restToRest({0, 0, 1}, {10, 0, 1}, 4.0);
  const double with_ff = fly(ref, o).metrics.rms_tracking_error_m;
  o.gains.body_rate_feedforward = false;
  const double without_ff = fly(ref, o).metrics.rms_tracking_error_m;
  EXPECT_LT(with_ff, 0.01);
  EXPECT_LT(with_ff, 0.3 * without_ff);
}

// A 3 m radius circle at 3 m/s (1 rad/s, centripetal 3 m/s², tilt ≈ 17°), a lap and a half of cruise,
// yaw looking ahead.
TEST(Simulator, TracksACircleAt3mps) {
  const auto ref = circle({0, 0, 2}, 3.0, 3.0, 2.0, 3.0 * kPi);
  SimOptions o;
  const FlightResult r = fly(ref, o);
  EXPECT_LT(r.metrics.rms_tracking_error_m, 0.05);
  EXPECT_LT(r.metrics.max_tracking_error_m, 0.08);
  EXPECT_EQ(r.metrics.motor_saturation_s, 0.0);
  EXPECT_NEAR(r.metrics.max_tilt_deg, std::atan(3.0 / 9.81) * 180.0 / kPi, 2.0);
  EXPECT_NEAR(r.metrics.max_speed_mps, 3.0, 0.1);
  // Cruising, the vehicle faces along its velocity (the look-ahead chord lags the tangent a little).
  int cruising = 0;
  for (const FlightSample& s : r.log) {
    if (s.t_s < 3.0 || s.t_s > 2.0 + 3.0 * kPi) continue;
    ++cruising;
    EXPECT_NEAR(wrapAngle(s.rpy_rad.z() - std::atan2(s.velocity.y(), s.velocity.x())), 0.0, 0.3) << "t = " << s.t_s;
  }
  EXPECT_GT(cruising, 1500);

  o.gains.drag_feedforward = o.params.drag_coefficient;
  EXPECT_LT(fly(ref, o).metrics.rms_tracking_error_m, 0.01);
}

// Steady state of the PD loop under a constant disturbance d: K_x e = d, e = d / K_x.
TEST(Simulator, ConstantForceGivesTheProportionalOffset) {
  SimOptions o;
  o.gains.disturbance_observer = false;  // the PD law alone
  o.yaw.mode = YawMode::kFixed;
  o.environment.external_force_N = Eigen::Vector3d(0.5, 0.0, -0.3);
  const Eigen::Vector3d p(0, 0, 2);
  const FlightResult r = fly(restToRest(p, p, 5.0), o);
  const Eigen::Vector3d offset = r.final_state.position - p;
  EXPECT_NEAR(offset.x(), 0.5 / 5.7, 0.003);
  EXPECT_NEAR(offset.y(), 0.0, 1e-4);
  EXPECT_NEAR(offset.z(), -0.3 / 6.2, 0.003);
}

TEST(Simulator, WindDriftsDownwindByDragOverGain) {
  SimOptions o;
  o.gains.disturbance_observer = false;  // the PD law alone
  o.yaw.mode = YawMode::kFixed;
  o.environment.wind_velocity_mps = Eigen::Vector3d(0.0, 5.0, 0.0);
  const Eigen::Vector3d p(0, 0, 2);
  const FlightResult r = fly(restToRest(p, p, 5.0), o);
  const double drag_N = o.params.drag_coefficient * 25.0;  // ≈ 0.53 N at 5 m/s of slip
  EXPECT_NEAR(r.final_state.position.y() - p.y(), drag_N / 5.7, 0.003);
}

// 10 m in 0.8 s asks for ≈ 90 m/s² (> 44 N / 0.98 kg − g): the mixer must clamp, and the clamped
// time is reported, unlike the feasible 4 s version above (0 s).
TEST(Simulator, DetectsMotorSaturationOnAnInfeasibleReference) {
  const FlightResult r = fly(restToRest({0, 0, 5}, {10, 0, 5}, 0.8), {});
  EXPECT_GT(r.metrics.motor_saturation_s, 0.1);
  EXPECT_GT(r.metrics.max_tracking_error_m, 1.0);
  int saturated_rows = 0;
  for (const FlightSample& s : r.log) saturated_rows += s.saturated ? 1 : 0;
  EXPECT_GT(saturated_rows, 10);
  EXPECT_LT(orthonormalityError(r.final_state.rotation), 1e-12);  // even after tumbling
}

TEST(Simulator, RotationStaysOrthonormal) {
  const FlightResult r = fly(circle({0, 0, 2}, 2.0, 5.0, 1.0, 4.0), {});
  EXPECT_LT(orthonormalityError(r.final_state.rotation), 1e-12);
  for (const FlightSample& s : r.log) EXPECT_TRUE(s.rpy_rad.allFinite());
}

TEST(Simulator, RejectsEmptyAndNonFiniteReferences) {
  EXPECT_THROW(fly(core::PiecewiseTrajectory{}, {}), std::invalid_argument);
  auto segs = restToRest({0, 0, 1}, {1, 0, 1}, 1.0).segments();
  segs[0].coeffs(1, 3) = std::numeric_limits<double>::quiet_NaN();
  try {
    fly(core::PiecewiseTrajectory(segs), {});
    FAIL() << "a NaN coefficient was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("segment 0"), std::string::npos) << e.what();
  }
  segs = restToRest({0, 0, 1}, {1, 0, 1}, 1.0).segments();
  segs[0].duration = 0.0;
  EXPECT_THROW(fly(core::PiecewiseTrajectory(segs), {}), std::invalid_argument);
  segs[0].duration = std::numeric_limits<double>::infinity();
  EXPECT_THROW(fly(core::PiecewiseTrajectory(segs), {}), std::invalid_argument);
  segs[0].duration = 1e6;  // finite but longer than max_duration_s
  EXPECT_THROW(fly(core::PiecewiseTrajectory(segs), {}), std::invalid_argument);
  // Finite coefficients whose values overflow: a clear error, not a quiet idle.
  segs = restToRest({0, 0, 1}, {1, 0, 1}, 1.0).segments();
  segs[0].coeffs(0, 5) = 1e308;
  EXPECT_THROW(fly(core::PiecewiseTrajectory(segs), {}), std::invalid_argument);
}

TEST(Simulator, RejectsBadOptions) {
  const auto ref = restToRest({0, 0, 1}, {1, 0, 1}, 1.0);
  SimOptions o;
  o.control_rate_hz = 300.0;  // 1000 / 300 is not an integer
  EXPECT_THROW(fly(ref, o), std::invalid_argument);
  o = {};
  o.log_rate_hz = 500.0;
  EXPECT_THROW(fly(ref, o), std::invalid_argument);
  o = {};
  o.environment.wind_velocity_mps.x() = std::nan("");
  EXPECT_THROW(fly(ref, o), std::invalid_argument);
  o = {};
  o.params.kf = -1.0;
  EXPECT_THROW(fly(ref, o), std::invalid_argument);
  o = {};
  o.settle_time_s = -1.0;
  EXPECT_THROW(fly(ref, o), std::invalid_argument);
}

TEST(Simulator, NoiseIsSeededAndBounded) {
  const auto ref = restToRest({0, 0, 1}, {5, 0, 1}, 3.0);
  SimOptions o;
  o.position_noise_std_m = 0.01;
  o.velocity_noise_std_mps = 0.02;
  o.seed = 7;
  const FlightResult a = fly(ref, o), b = fly(ref, o);
  EXPECT_EQ(a.metrics.rms_tracking_error_m, b.metrics.rms_tracking_error_m);
  EXPECT_EQ(a.final_state.position, b.final_state.position);
  o.seed = 8;
  const FlightResult c = fly(ref, o);
  EXPECT_NE(a.final_state.position, c.final_state.position);
  const FlightResult clean = fly(ref, {});
  EXPECT_NE(a.metrics.rms_tracking_error_m, clean.metrics.rms_tracking_error_m);
  EXPECT_LT(a.metrics.rms_tracking_error_m, clean.metrics.rms_tracking_error_m + 0.03);
}

TEST(Simulator, LogsAtTheRequestedRateAndWritesCsv) {
  const auto ref = restToRest({0, 0, 1}, {3, 0, 1}, 2.0);
  SimOptions o;
  o.log_rate_hz = 50.0;
  const FlightResult r = fly(ref, o);
  ASSERT_EQ(r.log.size(), 150u);  // 3 s at 50 Hz, from t = 0
  EXPECT_NEAR(r.log[1].t_s - r.log[0].t_s, 0.02, 1e-12);
  EXPECT_LT((r.log[0].position - Eigen::Vector3d(0, 0, 1)).norm(), 1e-12);
  for (const FlightSample& s : r.log) {
    EXPECT_NEAR(s.tracking_error_m, (s.position - s.position_ref).norm(), 1e-12);
    EXPECT_LE(s.tracking_error_m, r.metrics.max_tracking_error_m);
  }
  const std::string path = std::string(OKR_BINARY_DIR) + "/test_sim_flight_log.csv";
  writeFlightLogCsv(r.log, path);
  std::ifstream in(path);
  std::string header, line;
  std::getline(in, header);
  EXPECT_EQ(header.rfind("t_s,x_m,y_m,z_m,", 0), 0u);
  std::size_t rows = 0;
  while (std::getline(in, line)) ++rows;
  EXPECT_EQ(rows, r.log.size());
  std::remove(path.c_str());
  EXPECT_THROW(writeFlightLogCsv(r.log, "/nonexistent-dir/x.csv"), std::runtime_error);
  o.log_rate_hz = 0.0;
  EXPECT_TRUE(fly(ref, o).log.empty());
}

}  // namespace
}  // namespace ompl_kino_ro::sim
