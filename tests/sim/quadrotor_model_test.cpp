// The plant against physics it must obey: free fall, terminal velocity, hover equilibrium,
// torque-free rotation (energy and angular momentum), motor lag, moment signs, orthonormality.
#include "ompl_kino_ro/sim/quadrotor_model.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <stdexcept>

#include "ompl_kino_ro/sim/motor_mixer.h"

namespace ompl_kino_ro::sim {
namespace {

QuadrotorState integrate(QuadrotorState x, const Eigen::Vector4d& rpm, double duration_s, const QuadrotorParams& p,
                         const Environment& env, double dt = 1e-3) {
  const long n = std::lround(duration_s / dt);
  for (long k = 0; k < n; ++k) x = rk4Step(x, rpm, dt, p, env);
  return x;
}

double orthonormalityError(const Eigen::Matrix3d& r) {
  return (r.transpose() * r - Eigen::Matrix3d::Identity()).norm() + std::abs(r.determinant() - 1.0);
}

TEST(QuadrotorModel, DerivedNumbersMatchTheAuthorsVehicle) {
  const QuadrotorParams p;
  EXPECT_NEAR(p.hoverRpm(), 16359.0, 2.0);  // the authors' vehicle
  EXPECT_NEAR(p.maxThrust(), 44.0, 0.1);
  EXPECT_NEAR(p.km, 1.1694e-10, 1e-13);
  EXPECT_NEAR(p.drag_coefficient, 0.0212, 1e-4);
  EXPECT_NO_THROW(p.validate());
}

TEST(QuadrotorModel, FreeFallMatchesGravity) {
  QuadrotorParams p;
  p.motor_time_constant_s = 0.0;  // motors follow the command (0 rpm) at once
  p.drag_coefficient = 0.0;
  const QuadrotorState x0 = QuadrotorState::hover({1, 2, 100}, 0.3, p);
  const QuadrotorState x = integrate(x0, Eigen::Vector4d::Zero(), 2.0, p, {});
  // RK4 is exact on this quadratic: z = z0 − g t²/2, v = −g t.
  EXPECT_NEAR(x.position.z(), 100.0 - 0.5 * 9.81 * 4.0, 1e-9);
  EXPECT_NEAR(x.velocity.z(), -9.81 * 2.0, 1e-9);
  EXPECT_NEAR(x.position.x(), 1.0, 1e-12);
  EXPECT_NEAR(x.position.y(), 2.0, 1e-12);
  EXPECT_LT((x.rotation - x0.rotation).norm(), 1e-12);
}

TEST(QuadrotorModel, DragGivesTheTerminalVelocity) {
  QuadrotorParams p;
  p.motor_time_constant_s = 0.0;
  const QuadrotorState x =
      integrate(QuadrotorState::hover({0, 0, 0}, 0.0, p), Eigen::Vector4d::Zero(), 30.0, p, {}, 1e-2);
  // m g = c v_t²  ->  v_t = sqrt(m g / c) ≈ 21.3 m/s.
  EXPECT_NEAR(-x.velocity.z(), std::sqrt(p.mass_kg * p.gravity_mps2 / p.drag_coefficient), 1e-3);
}

TEST(QuadrotorModel, WindDragPushesTowardTheWindVelocity) {
  QuadrotorParams p;
  Environment env;
  env.gravity = false;
  env.wind_velocity_mps = Eigen::Vector3d(5.0, 0.0, 0.0);
  p.motor_time_constant_s = 0.0;
  QuadrotorState x = QuadrotorState::hover({0, 0, 0}, 0.0, p);
  const QuadrotorStateDot d = derivative(x, Eigen::Vector4d::Zero(), p, env);
  EXPECT_NEAR(d.velocity.x(), p.drag_coefficient * 25.0 / p.mass_kg, 1e-12);  // v_air = −5 e1
  x = integrate(x, Eigen::Vector4d::Zero(), 200.0, p, env, 1e-2);
  // d(Δ)/dt = −(c/m) Δ² for the slip Δ = 5 − v_x: Δ(t) = 1 / (1/Δ0 + (c/m) t).
  const double slip = 1.0 / (1.0 / 5.0 + p.drag_coefficient / p.mass_kg * 200.0);
  EXPECT_NEAR(5.0 - x.velocity.x(), slip, 1e-6);
}

TEST(QuadrotorModel, HoverIsAnEquilibrium) {
  const QuadrotorParams p;
  const QuadrotorState x = QuadrotorState::hover({0, 0, 1}, 1.1, p);
  const QuadrotorStateDot d = derivative(x, x.motor_rpm, p, {});
  EXPECT_LT(d.velocity.norm(), 1e-12);
  EXPECT_LT(d.body_rate.norm(), 1e-12);
  EXPECT_LT(d.motor_rpm.norm(), 1e-9);
  const QuadrotorState y = integrate(x, x.motor_rpm, 5.0, p, {});
  EXPECT_LT((y.position - x.position).norm(), 1e-9);
}

TEST(QuadrotorModel, ConstantForceGivesConstantAcceleration) {
  QuadrotorParams p;
  p.drag_coefficient = 0.0;
  Environment env;
  env.external_force_N = Eigen::Vector3d(0.49, -0.98, 0.0);
  const QuadrotorState x0 = QuadrotorState::hover({0, 0, 0}, 0.0, p);
  const QuadrotorState x = integrate(x0, x0.motor_rpm, 1.0, p, env);
  EXPECT_NEAR(x.position.x(), 0.5 * 0.5, 1e-9);
  EXPECT_NEAR(x.position.y(), -0.5 * 1.0, 1e-9);
  EXPECT_NEAR(x.position.z(), 0.0, 1e-9);
}

TEST(QuadrotorModel, TorqueFreeRotationConservesEnergyAndMomentum) {
  QuadrotorParams p;
  p.inertia_kgm2 = Eigen::Vector3d(2.0e-3, 3.0e-3, 5.0e-3);  // asymmetric: the rate really tumbles
  p.motor_time_constant_s = 0.0;
  Environment env;
  env.gravity = false;
  QuadrotorState x = QuadrotorState::hover({0, 0, 0}, 0.0, p);
  x.body_rate = Eigen::Vector3d(1.0, 4.0, 0.5);  // near the unstable middle axis
  x.motor_rpm.setZero();
  const auto energy = [&](const QuadrotorState& s) {
    return 0.5 * s.body_rate.dot(p.inertia_kgm2.cwiseProduct(s.body_rate));
  };
  const auto momentum = [&](const QuadrotorState& s) -> Eigen::Vector3d {
    return s.rotation * p.inertia_kgm2.cwiseProduct(s.body_rate);
  };
  const double e0 = energy(x);
  const Eigen::Vector3d l0 = momentum(x);
  const QuadrotorState y = integrate(x, Eigen::Vector4d::Zero(), 10.0, p, env);
  EXPECT_GT((y.body_rate - x.body_rate).norm(), 0.5);  // it did tumble
  EXPECT_NEAR(energy(y) / e0, 1.0, 1e-6);
  EXPECT_LT((momentum(y) - l0).norm() / l0.norm(), 1e-5);
  EXPECT_LT(orthonormalityError(y.rotation), 1e-12);
}

TEST(QuadrotorModel, MotorLagIsFirstOrder) {
  const QuadrotorParams p;
  Environment env;
  env.gravity = false;
  QuadrotorState x = QuadrotorState::hover({0, 0, 0}, 0.0, p);
  const double w0 = x.motor_rpm[0];
  const Eigen::Vector4d cmd = Eigen::Vector4d::Constant(w0 + 3000.0);
  x = integrate(x, cmd, p.motor_time_constant_s, p, env, p.motor_time_constant_s / 100.0);
  EXPECT_NEAR((x.motor_rpm[0] - w0) / 3000.0, 1.0 - std::exp(-1.0), 1e-8);
}

TEST(QuadrotorModel, MomentSignsFollowTheRotorLayout) {
  const QuadrotorParams p;
  const double h = p.hoverRpm();
  // Left rotor (3) faster than right (4): positive roll, and the body starts rolling that way.
  Wrench w = motorWrench(Eigen::Vector4d(h, h, h + 500, h - 500), p);
  EXPECT_GT(w.moment_Nm.x(), 0.0);
  EXPECT_NEAR(w.moment_Nm.y(), 0.0, 1e-15);
  // Front rotor (1) faster than back (2): nose up is negative pitch about +y.
  w = motorWrench(Eigen::Vector4d(h + 500, h - 500, h, h), p);
  EXPECT_LT(w.moment_Nm.y(), 0.0);
  // CW pair (1, 2) faster: positive yaw moment (M_z = km (ω1² + ω2² − ω3² − ω4²)).
  w = motorWrench(Eigen::Vector4d(h + 500, h + 500, h - 500, h - 500), p);
  EXPECT_GT(w.moment_Nm.z(), 0.0);
  const QuadrotorState x = QuadrotorState::hover({0, 0, 0}, 0.0, p);
  const Eigen::Vector4d rpm(h, h, h + 500, h - 500);
  QuadrotorState y = x;
  y.motor_rpm = rpm;
  EXPECT_GT(derivative(y, rpm, p, {}).body_rate.x(), 0.0);
}

TEST(QuadrotorModel, MixerInvertsTheMotorWrench) {
  const QuadrotorParams p;
  for (const Eigen::Vector4d& rpm :
       {Eigen::Vector4d(16000, 17000, 15000, 18000), Eigen::Vector4d(3000, 30000, 12000, 9000)}) {
    const Wrench w = motorWrench(rpm, p);
    const MotorCommand c = mixMotors(w.thrust_N, w.moment_Nm, p);
    EXPECT_LT((c.rpm - rpm).norm(), 1e-6);
    EXPECT_FALSE(c.anySaturated());
  }
  EXPECT_FALSE(mixMotors(p.mass_kg * p.gravity_mps2, Eigen::Vector3d::Zero(), p).anySaturated());
  const MotorCommand high = mixMotors(60.0, Eigen::Vector3d::Zero(), p);  // > 44 N available
  EXPECT_TRUE(high.anySaturated());
  EXPECT_DOUBLE_EQ(high.rpm.maxCoeff(), p.rpm_max);
  const MotorCommand low = mixMotors(-1.0, Eigen::Vector3d::Zero(), p);
  EXPECT_TRUE(low.anySaturated());
  EXPECT_DOUBLE_EQ(low.rpm.minCoeff(), p.rpm_min);
  const MotorCommand yaw = mixMotors(p.mass_kg * p.gravity_mps2, Eigen::Vector3d(0, 0, 0.5), p);  // > ≈0.13 N·m
  EXPECT_TRUE(yaw.saturated[2] && yaw.saturated[3]);
  EXPECT_THROW(mixMotors(std::nan(""), Eigen::Vector3d::Zero(), p), std::invalid_argument);
}

TEST(QuadrotorModel, NearestRotationProjects) {
  const Eigen::Matrix3d r = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  Eigen::Matrix3d noisy = r;
  noisy(0, 1) += 1e-3;
  noisy(2, 0) -= 2e-3;
  const Eigen::Matrix3d q = nearestRotation(noisy);
  EXPECT_LT(orthonormalityError(q), 1e-12);
  EXPECT_LT((q - r).norm(), 3e-3);
  EXPECT_LT((nearestRotation(r) - r).norm(), 1e-12);
}

TEST(QuadrotorModel, RejectsBadParameters) {
  QuadrotorParams p;
  p.mass_kg = std::nan("");
  EXPECT_THROW(p.validate(), std::invalid_argument);
  p = {};
  p.rpm_min = 40000.0;
  EXPECT_THROW(p.validate(), std::invalid_argument);
  p = {};
  p.inertia_kgm2.x() = 0.0;
  EXPECT_THROW(p.validate(), std::invalid_argument);
}

}  // namespace
}  // namespace ompl_kino_ro::sim
