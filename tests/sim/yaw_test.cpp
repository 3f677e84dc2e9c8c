// Yaw as the fourth flat output: the yaw profile's evaluation, and the simulator flying a given yaw
// profile and a fixed yaw along trajectories that need roll and pitch at the same time.
#include "ompl_kino_ro/sim/yaw_profile.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "ompl_kino_ro/sim/simulator.h"
#include "reference_trajectories.h"

namespace ompl_kino_ro::sim {
namespace {

constexpr double kPi = 3.14159265358979323846;

/// ψ from ψ0 to ψ1 over T, rest to rest (the minimum-jerk quintic), as one piece.
YawSegment restToRestYaw(double yaw0, double yaw1, double T) {
  const double d = yaw1 - yaw0, T3 = T * T * T;
  return {T, core::Polynomial({yaw0, 0.0, 0.0, 10.0 * d / T3, -15.0 * d / (T3 * T), 6.0 * d / (T3 * T * T)})};
}

TEST(YawProfile, EvaluatesPiecesAndHoldsOutside) {
  const YawProfile profile({{1.0, core::Polynomial({0.5, 2.0, 3.0})}, {2.0, core::Polynomial({3.5, 8.0, -1.0})}});
  EXPECT_DOUBLE_EQ(profile.duration(), 3.0);
  YawSample s = profile.at(0.5);
  EXPECT_DOUBLE_EQ(s.yaw_rad, 0.5 + 1.0 + 0.75);
  EXPECT_DOUBLE_EQ(s.rate_radps, 2.0 + 3.0);
  EXPECT_DOUBLE_EQ(s.acceleration_radps2, 6.0);
  s = profile.at(2.0);  // second piece, local time 1
  EXPECT_DOUBLE_EQ(s.yaw_rad, 3.5 + 8.0 - 1.0);
  EXPECT_DOUBLE_EQ(s.rate_radps, 8.0 - 2.0);
  EXPECT_DOUBLE_EQ(s.acceleration_radps2, -2.0);
  s = profile.at(10.0);  // after the end: the final yaw, at rest
  EXPECT_DOUBLE_EQ(s.yaw_rad, 3.5 + 16.0 - 4.0);
  EXPECT_EQ(s.rate_radps, 0.0);
  s = profile.at(-1.0);
  EXPECT_DOUBLE_EQ(s.yaw_rad, 0.5);
  EXPECT_THROW(YawProfile({{0.0, core::Polynomial({1.0})}}), std::invalid_argument);
  EXPECT_THROW(YawProfile({{1.0, core::Polynomial({std::nan("")})}}), std::invalid_argument);
  EXPECT_THROW(YawProfile().at(0.0), std::logic_error);
}

// A circle at 3 m/s (17° of tilt) while the yaw turns by 3π/2 against the direction of travel, rest
// to rest in 6 s (peak 1.5 rad/s): the flown heading follows the profile (measured: max 2.7 mrad, rms
// 0.3 mrad; 7.9 / 3.2 mrad without the angular-acceleration feed-forward) and the position tracking
// is as good as with the look-ahead yaw (1.1 mm rms).
TEST(YawProfile, SimulatorFliesAGivenYawProfile) {
  const auto ref = test::circle({0, 0, 2}, 3.0, 3.0, 1.5, 3.0);
  SimOptions o;
  o.yaw.mode = YawMode::kProfile;
  o.yaw.profile = YawProfile({restToRestYaw(0.3, 0.3 - 1.5 * kPi, ref.duration())});
  const FlightResult r = fly(ref, o);
  EXPECT_LT(r.metrics.max_yaw_error_rad, 0.006);
  EXPECT_LT(r.metrics.rms_yaw_error_rad, 0.001);
  EXPECT_LT(r.metrics.rms_tracking_error_m, 0.003);
  EXPECT_EQ(r.metrics.motor_saturation_s, 0.0);
  // The log carries the desired yaw (wrapped) and the flown one; the summary's figures come from them.
  double max_error = 0.0;
  for (const FlightSample& s : r.log) {
    EXPECT_NEAR(wrapAngle(s.yaw_ref_rad - o.yaw.profile.at(s.t_s).yaw_rad), 0.0, 1e-9) << s.t_s;
    max_error = std::max(max_error, std::abs(wrapAngle(s.heading_rad - s.yaw_ref_rad)));
  }
  EXPECT_DOUBLE_EQ(max_error, r.metrics.max_yaw_error_rad);
  EXPECT_NEAR(wrapAngle(r.log.back().heading_rad - (0.3 - 1.5 * kPi)), 0.0, 1e-3);
}

// A fixed yaw on the slalom (roll and pitch at the paper's limits, heading held; measured max 1.6 mrad).
TEST(YawProfile, FixedYawIsHeldWhileManoeuvring) {
  SimOptions o;
  o.yaw.mode = YawMode::kFixed;
  o.yaw.fixed_yaw_rad = 2.0;
  const FlightResult r = fly(test::slalom(4.0), o);
  EXPECT_LT(r.metrics.max_yaw_error_rad, 0.004);
  EXPECT_LT(r.metrics.rms_tracking_error_m, 0.003);
}

TEST(YawProfile, ProfileModeNeedsAProfile) {
  SimOptions o;
  o.yaw.mode = YawMode::kProfile;
  EXPECT_THROW(fly(test::restToRest({0, 0, 1}, {1, 0, 1}, 1.0), o), std::invalid_argument);
}

}  // namespace
}  // namespace ompl_kino_ro::sim
