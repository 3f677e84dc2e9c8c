// The motor-lag compensator against the plant's own motor model (rk4Step): the motors then follow a
// step of the wanted speeds with the chosen time constant instead of the plant's 1/30 s.
#include "ompl_kino_ro/sim/motor_lag_compensator.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace ompl_kino_ro::sim {
namespace {

constexpr double kStep = 1e-3;

/// Flies the motors only (no gravity, the body is irrelevant) for `steps` steps with the wanted
/// speeds held at `wanted_rpm`, and returns the plant's motor speeds after each step.
std::vector<Eigen::Vector4d> respond(const QuadrotorParams& p, double response_s, const Eigen::Vector4d& wanted_rpm,
                                     int steps) {
  Environment env;
  env.gravity = false;
  QuadrotorState x = QuadrotorState::hover({0, 0, 0}, 0.0, p);
  MotorLagCompensator lag(p, kStep, response_s, x.motor_rpm);
  MotorCommand wanted;
  wanted.rpm = wanted_rpm;
  std::vector<Eigen::Vector4d> out;
  for (int k = 0; k < steps; ++k) {
    const MotorCommand c = lag.command(wanted);
    for (int i = 0; i < 4; ++i) {
      EXPECT_GE(c.rpm[i], p.rpm_min);
      EXPECT_LE(c.rpm[i], p.rpm_max);
    }
    x = rk4Step(x, c.rpm, kStep, p, env);
    out.push_back(x.motor_rpm);
  }
  return out;
}

TEST(MotorLagCompensator, MotorsRespondWithTheChosenTimeConstant) {
  const QuadrotorParams p;
  const double h0 = p.hoverRpm(), tau_c = 0.01;
  const Eigen::Vector4d wanted(h0 + 1000, h0 - 1000, h0 + 500, h0);
  const auto rpm = respond(p, tau_c, wanted, 50);
  for (int k : {4, 9, 19, 49}) {
    const double t = (k + 1) * kStep;
    const double expected_fraction = 1.0 - std::exp(-t / tau_c);
    for (int i = 0; i < 3; ++i)
      EXPECT_NEAR((rpm[k][i] - h0) / (wanted[i] - h0), expected_fraction, 1e-6) << "t = " << t << ", motor " << i;
    EXPECT_NEAR(rpm[k][3], h0, 1e-6);
  }
  // Without compensation the same fraction after 10 ms is only 1 − e^(−0.3) ≈ 0.26 (the plant's lag).
}

TEST(MotorLagCompensator, ZeroResponseTimeReachesTheWantedSpeedInOneStep) {
  const QuadrotorParams p;
  const double h0 = p.hoverRpm();
  const Eigen::Vector4d wanted(h0 + 300, h0 - 300, h0, h0 + 100);
  const auto rpm = respond(p, 0.0, wanted, 3);
  for (const auto& r : rpm) EXPECT_LT((r - wanted).norm(), 1e-3);
}

TEST(MotorLagCompensator, ClampedCommandsKeepTheModelHonest) {
  // A step too large for one command: u is clamped at rpm_max, the model follows the clamped
  // command, and the motors still arrive (later) without overshoot.
  const QuadrotorParams p;
  const Eigen::Vector4d wanted = Eigen::Vector4d::Constant(30000.0);
  const auto rpm = respond(p, 0.002, wanted, 400);
  for (std::size_t k = 1; k < rpm.size(); ++k) EXPECT_LE(rpm[k][0], 30000.0 + 1e-6) << k;
  EXPECT_NEAR(rpm.back()[0], 30000.0, 1.0);
  EXPECT_LT(rpm[1][0], 25000.0);  // it was clamped: not there after two steps
}

TEST(MotorLagCompensator, PassesThroughWithoutLagAndRejectsBadInput) {
  QuadrotorParams p;
  p.motor_time_constant_s = 0.0;
  MotorLagCompensator lag(p, kStep, 0.01, Eigen::Vector4d::Constant(p.hoverRpm()));
  MotorCommand wanted;
  wanted.rpm = Eigen::Vector4d(1e4, 2e4, 3e4, 1.5e4);
  EXPECT_EQ(lag.command(wanted).rpm, wanted.rpm);
  const QuadrotorParams q;
  const Eigen::Vector4d hover = Eigen::Vector4d::Constant(q.hoverRpm());
  EXPECT_THROW(MotorLagCompensator(q, 0.0, 0.01, hover), std::invalid_argument);
  EXPECT_THROW(MotorLagCompensator(q, kStep, -1.0, hover), std::invalid_argument);
  EXPECT_THROW(MotorLagCompensator(q, kStep, 0.01, Eigen::Vector4d::Constant(std::nan(""))), std::invalid_argument);
}

}  // namespace
}  // namespace ompl_kino_ro::sim
