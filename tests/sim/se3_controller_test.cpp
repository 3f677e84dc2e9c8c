// The SE(3) controller's two loops on hand-checkable states, and the reference generator's yaw.
#include "ompl_kino_ro/sim/se3_controller.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <stdexcept>

#include "ompl_kino_ro/sim/reference_generator.h"
#include "reference_trajectories.h"

namespace ompl_kino_ro::sim {
namespace {

const Eigen::Vector3d kE3 = Eigen::Vector3d::UnitZ();

TEST(Se3Controller, HoverCommandIsTheHoverSpeed) {
  const QuadrotorParams p;
  const Se3Controller c(p, {});
  FlatReference ref;
  ref.position = Eigen::Vector3d(1, 2, 3);
  ref.yaw_rad = 0.4;
  const AttitudeCommand cmd = c.positionLoop(ref, ref.position, Eigen::Vector3d::Zero());
  EXPECT_LT((cmd.force_N - p.mass_kg * p.gravity_mps2 * kE3).norm(), 1e-12);
  const Eigen::Matrix3d r = Eigen::AngleAxisd(0.4, kE3).toRotationMatrix();
  EXPECT_LT((cmd.rotation - r).norm(), 1e-12);
  EXPECT_LT(cmd.body_rate_world.norm(), 1e-12);
  const MotorCommand m = c.attitudeLoop(cmd, r, Eigen::Vector3d::Zero());
  EXPECT_LT((m.rpm - Eigen::Vector4d::Constant(p.hoverRpm())).norm(), 1e-6);
  EXPECT_FALSE(m.anySaturated());
}

TEST(Se3Controller, PositionLoopIsThePdLawWithFeedForward) {
  const QuadrotorParams p;
  const Se3Gains g;
  const Se3Controller c(p, g);
  FlatReference ref;
  ref.position = Eigen::Vector3d(1, 0, 2);
  ref.velocity = Eigen::Vector3d(0, 1, 0);
  ref.acceleration = Eigen::Vector3d(0.5, 0, -1);
  const Eigen::Vector3d pos(0.9, 0.1, 2.2), vel(0.2, 0.7, 0.0);
  const AttitudeCommand cmd = c.positionLoop(ref, pos, vel);
  // F = K_x e_p + K_v e_v + m a_d + m g e3, plus the drag feed-forward c_ff |v_d| v_d.
  const Eigen::Vector3d expected = g.k_position.cwiseProduct(ref.position - pos) +
                                   g.k_velocity.cwiseProduct(ref.velocity - vel) + p.mass_kg * ref.acceleration +
                                   p.mass_kg * p.gravity_mps2 * kE3 +
                                   g.drag_feedforward * ref.velocity.norm() * ref.velocity;
  EXPECT_LT((cmd.force_N - expected).norm(), 1e-12);
  EXPECT_LT((cmd.rotation.col(2) - expected.normalized()).norm(), 1e-12);
}

TEST(Se3Controller, DragFeedForwardCancelsDragAlongTheReference) {
  QuadrotorParams p;
  Se3Gains g;
  g.drag_feedforward = p.drag_coefficient;
  const Se3Controller c(p, g);
  FlatReference ref;
  ref.velocity = Eigen::Vector3d(3, 4, 0);  // 5 m/s
  const AttitudeCommand cmd = c.positionLoop(ref, ref.position, ref.velocity);
  const Eigen::Vector3d drag = p.drag_coefficient * 5.0 * ref.velocity;
  EXPECT_LT((cmd.force_N - p.mass_kg * p.gravity_mps2 * kE3 - drag).norm(), 1e-12);
}

TEST(Se3Controller, AttitudeErrorIsRestored) {
  const QuadrotorParams p;
  const Se3Controller c(p, {});
  AttitudeCommand cmd;
  cmd.force_N = p.mass_kg * p.gravity_mps2 * kE3;
  for (int axis = 0; axis < 3; ++axis) {
    const Eigen::Matrix3d r = Eigen::AngleAxisd(0.1, Eigen::Vector3d::Unit(axis)).toRotationMatrix();
    const Wrench w = c.desiredWrench(cmd, r, Eigen::Vector3d::Zero());
    // e_R = sin(0.1) about that axis, so M = −k_R sin(0.1) there and 0 elsewhere.
    EXPECT_NEAR(w.moment_Nm[axis], -c.gains().k_rotation[axis] * std::sin(0.1), 1e-12);
    EXPECT_NEAR(w.moment_Nm.norm(), std::abs(w.moment_Nm[axis]), 1e-12);
    // A rate about the axis is damped.
    const Wrench d = c.desiredWrench(cmd, Eigen::Matrix3d::Identity(), 2.0 * Eigen::Vector3d::Unit(axis));
    EXPECT_LT(d.moment_Nm[axis], 0.0);
  }
  // Thrust is the projection F·(R e3) and is cut when the attitude error exceeds 90°.
  const Eigen::Matrix3d tilted = Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitX()).toRotationMatrix();
  EXPECT_NEAR(c.desiredWrench(cmd, tilted, Eigen::Vector3d::Zero()).thrust_N, cmd.force_N.z() * std::cos(0.5), 1e-12);
  const Eigen::Matrix3d flipped = Eigen::AngleAxisd(2.0, Eigen::Vector3d::UnitX()).toRotationMatrix();
  EXPECT_EQ(c.desiredWrench(cmd, flipped, Eigen::Vector3d::Zero()).thrust_N, 0.0);
}

TEST(Se3Controller, BodyRateFeedForwardZeroesTheRateErrorOnReference) {
  const QuadrotorParams p;
  const Se3Controller c(p, {});
  FlatReference ref;
  ref.acceleration = Eigen::Vector3d(2, 0, 0);
  ref.jerk = Eigen::Vector3d(0, 5, 0);
  const AttitudeCommand cmd = c.positionLoop(ref, ref.position, ref.velocity);
  // On the reference (R = R_d, ω = ω_d) the feedback terms vanish: the moment is the gyroscopic term
  // ω × Jω plus the angular-acceleration feed-forward J ω̇_d.
  const Eigen::Vector3d w = cmd.rotation.transpose() * cmd.body_rate_world;
  const Eigen::Vector3d alpha = cmd.rotation.transpose() * cmd.angular_acceleration_world;
  EXPECT_GT(w.norm(), 0.1);
  const Wrench wr = c.desiredWrench(cmd, cmd.rotation, w);
  EXPECT_LT((wr.moment_Nm - w.cross(p.inertia_kgm2.cwiseProduct(w)) - p.inertia_kgm2.cwiseProduct(alpha)).norm(),
            1e-12);
}

TEST(Se3Controller, RejectsBadGains) {
  Se3Gains g;
  g.k_position.x() = -1.0;
  EXPECT_THROW(Se3Controller(QuadrotorParams{}, g), std::invalid_argument);
  g = {};
  g.k_omega.z() = std::nan("");
  EXPECT_THROW(Se3Controller(QuadrotorParams{}, g), std::invalid_argument);
}

TEST(ReferenceGenerator, YawLooksAlongTheStraightPath) {
  const auto traj = test::restToRest({0, 0, 1}, {-3, 3, 1}, 3.0);
  ReferenceGenerator gen(traj, {});
  EXPECT_NEAR(gen.initialYaw(), std::atan2(3.0, -3.0), 1e-9);
  for (double t = 0.0; t < 3.0; t += 0.005) {
    const FlatReference r = gen.next(t, 0.005);
    EXPECT_NEAR(r.yaw_rad, std::atan2(3.0, -3.0), 1e-9);
    EXPECT_NEAR(r.yaw_rate_radps, 0.0, 1e-9);
  }
  // After the end: hold the end point at rest.
  const FlatReference end = gen.next(3.5, 0.005);
  EXPECT_LT((end.position - Eigen::Vector3d(-3, 3, 1)).norm(), 1e-12);
  EXPECT_EQ(end.velocity.norm() + end.acceleration.norm() + end.jerk.norm(), 0.0);
}

TEST(ReferenceGenerator, YawTurnRespectsRateAndAccelerationLimits) {
  // Out along +x, then back along −x: the heading must turn by π.
  const Eigen::Vector3d z = Eigen::Vector3d::Zero();
  const core::PiecewiseTrajectory traj({test::hermiteQuintic({0, 0, 1}, z, z, {3, 0, 1}, z, z, 2.0),
                                        test::hermiteQuintic({3, 0, 1}, z, z, {0, 0.01, 1}, z, z, 2.0)});
  YawOptions o;
  ReferenceGenerator gen(traj, o);
  const double dt = 0.005;
  double prev_yaw = gen.initialYaw(), prev_rate = 0.0, final_yaw = 0.0;
  for (double t = 0.0; t < 4.0; t += dt) {
    const FlatReference r = gen.next(t, dt);
    EXPECT_LE(std::abs(r.yaw_rate_radps), o.max_rate_radps + 1e-12);
    EXPECT_LE(std::abs(r.yaw_rate_radps - prev_rate), o.max_acc_radps2 * dt + 1e-12);
    EXPECT_NEAR(wrapAngle(r.yaw_rad - prev_yaw), r.yaw_rate_radps * dt, 1e-12);
    prev_yaw = r.yaw_rad;
    prev_rate = r.yaw_rate_radps;
    if (t > 3.0 && t < 3.5) final_yaw = r.yaw_rad;
  }
  EXPECT_NEAR(std::abs(wrapAngle(final_yaw)), 3.14159, 0.05);  // facing −x on the way back
}

TEST(ReferenceGenerator, FixedYawAndWrap) {
  YawOptions o;
  o.mode = YawMode::kFixed;
  o.fixed_yaw_rad = -0.6;
  const auto traj = test::restToRest({0, 0, 1}, {5, 0, 1}, 2.0);
  ReferenceGenerator gen(traj, o);
  EXPECT_EQ(gen.initialYaw(), -0.6);
  EXPECT_EQ(gen.next(1.0, 0.005).yaw_rad, -0.6);
  EXPECT_NEAR(wrapAngle(3.0 * 3.14159265358979323846), 3.14159265358979323846, 1e-12);
  EXPECT_NEAR(wrapAngle(-0.5 - 2.0 * 3.14159265358979323846), -0.5, 1e-12);
}

}  // namespace
}  // namespace ompl_kino_ro::sim
