// The flatness map against independent properties: hover, thrust balance, and body rates equal to
// the finite-difference rate of the attitude it returns along smooth references.
#include "ompl_kino_ro/sim/differential_flatness.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <random>

#include "ompl_kino_ro/sim/reference_generator.h"
#include "reference_trajectories.h"

namespace ompl_kino_ro::sim {
namespace {

constexpr double kM = 0.98, kG = 9.81;

Eigen::Vector3d vee(const Eigen::Matrix3d& s) { return {s(2, 1), s(0, 2), s(1, 0)}; }

TEST(DifferentialFlatness, HoverIsLevelWithWeightThrust) {
  const FlatState s = flatState(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), 0.7, 0.0, kM, kG);
  EXPECT_NEAR(s.thrust_N, kM * kG, 1e-12);
  const Eigen::Matrix3d expected = Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  EXPECT_LT((s.rotation - expected).norm(), 1e-12);
  EXPECT_LT(s.body_rate.norm(), 1e-12);
}

TEST(DifferentialFlatness, ThrustAxisFollowsAcceleration) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-8.0, 8.0);
  for (int i = 0; i < 200; ++i) {
    const Eigen::Vector3d a(u(rng), u(rng), u(rng)), j(u(rng), u(rng), u(rng));
    const double yaw = u(rng);
    const FlatState s = flatState(a, j, yaw, 0.0, kM, kG);
    // Newton: R (f e3) / m − g e3 = a.
    EXPECT_LT((s.rotation.col(2) * s.thrust_N / kM - kG * Eigen::Vector3d::UnitZ() - a).norm(), 1e-9);
    EXPECT_LT((s.rotation.transpose() * s.rotation - Eigen::Matrix3d::Identity()).norm(), 1e-12);
    EXPECT_NEAR(s.rotation.determinant(), 1.0, 1e-12);
    // The body x axis lies in the vertical plane of the heading (cos ψ, sin ψ, 0).
    const Eigen::Vector3d heading(std::cos(yaw), std::sin(yaw), 0.0);
    EXPECT_NEAR(s.rotation.col(1).dot(heading), 0.0, 1e-12);
    EXPECT_GT(s.rotation.col(0).dot(heading), 0.0);
    if (s.rotation(2, 2) > 0.0) {
      EXPECT_NEAR(wrapAngle(headingOf(s.rotation) - yaw), 0.0, 1e-9);
    }
  }
}

// ω = (Rᵀ Ṙ)^∨ with Ṙ by central differences of the attitude the map itself returns.
TEST(DifferentialFlatness, BodyRateMatchesFiniteDifferenceOfAttitude) {
  const auto traj = test::circle({0, 0, 2}, 2.0, 4.0, 1.5, 2.0, 0.1);
  const double h = 1e-5;
  for (double t = 0.05; t < traj.duration() - 0.05; t += 0.137) {
    const double yaw0 = 0.3, yaw_rate = 0.8;  // a linearly turning heading
    const auto at = [&](double tt) {
      return flatState(traj.acceleration(tt), traj.jerk(tt), yaw0 + yaw_rate * tt, yaw_rate, kM, kG);
    };
    const FlatState s = at(t);
    const Eigen::Matrix3d r_dot = (at(t + h).rotation - at(t - h).rotation) / (2.0 * h);
    const Eigen::Vector3d w_fd = vee(s.rotation.transpose() * r_dot);
    EXPECT_NEAR(s.body_rate.x(), w_fd.x(), 1e-4) << "t = " << t;
    EXPECT_NEAR(s.body_rate.y(), w_fd.y(), 1e-4) << "t = " << t;
    EXPECT_NEAR(s.body_rate.z(), w_fd.z(), 1e-4) << "t = " << t;
  }
}

// Flat outputs whose a, j, s and ψ, ψ̇, ψ̈ are consistent (a cubic in t, a quadratic yaw): the body
// rate, angular acceleration and thrust rate equal the central differences of the attitude, the body
// rate and the thrust the map itself returns. Random draws, including tilts past 60°.
TEST(DifferentialFlatness, AngularAccelerationAndThrustRateMatchFiniteDifferences) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const auto vec = [&](double scale) { return Eigen::Vector3d(scale * u(rng), scale * u(rng), scale * u(rng)); };
  const double h = 1e-5;
  for (int i = 0; i < 200; ++i) {
    const Eigen::Vector3d a0 = vec(8.0), j0 = vec(15.0), s0 = vec(40.0), c0 = vec(100.0);
    const double yaw0 = 3.0 * u(rng), rate0 = 2.0 * u(rng), yaw_acc = 5.0 * u(rng);
    const auto at = [&](double t) {
      FlatOutputs f;
      f.acceleration = a0 + j0 * t + s0 * t * t / 2.0 + c0 * t * t * t / 6.0;
      f.jerk = j0 + s0 * t + c0 * t * t / 2.0;
      f.snap = s0 + c0 * t;
      f.yaw_rad = yaw0 + rate0 * t + 0.5 * yaw_acc * t * t;
      f.yaw_rate_radps = rate0 + yaw_acc * t;
      f.yaw_acceleration_radps2 = yaw_acc;
      return flatState(f, kM, kG);
    };
    const FlatState s = at(0.0), plus = at(h), minus = at(-h);
    const Eigen::Vector3d w_fd = vee(s.rotation.transpose() * (plus.rotation - minus.rotation) / (2.0 * h));
    const Eigen::Vector3d alpha_fd = (plus.body_rate - minus.body_rate) / (2.0 * h);
    const double scale = 1.0 + s.body_acceleration.norm();
    EXPECT_LT((s.body_rate - w_fd).norm(), 1e-5 * (1.0 + s.body_rate.norm())) << "draw " << i;
    EXPECT_LT((s.body_acceleration - alpha_fd).norm(), 1e-4 * scale) << "draw " << i;
    EXPECT_NEAR(s.thrust_rate_Nps, (plus.thrust_N - minus.thrust_N) / (2.0 * h),
                1e-5 * (1.0 + std::abs(s.thrust_rate_Nps)))
        << "draw " << i;
  }
}

TEST(DifferentialFlatness, FreeFallIsDefined) {
  const FlatState s = flatState(Eigen::Vector3d(0, 0, -kG), Eigen::Vector3d(1, 2, 3), 0.0, 1.0, kM, kG);
  EXPECT_NEAR(s.thrust_N, 0.0, 1e-12);
  EXPECT_TRUE(s.rotation.allFinite());
  EXPECT_TRUE(s.body_rate.allFinite());
}

}  // namespace
}  // namespace ompl_kino_ro::sim
