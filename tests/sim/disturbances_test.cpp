// Disturbances as tests: wind 3 m/s, gusts and 1 cm position noise, all seeded. The controller stays
// bounded in them, a seed gives the same flight every time, and the disturbance observer removes the
// steady offset that a constant force leaves on the PD law. Hover drift is below a millimetre.
#include <gtest/gtest.h>

#include <cmath>

#include "ompl_kino_ro/sim/simulator.h"
#include "reference_trajectories.h"

namespace ompl_kino_ro::sim {
namespace {

using test::restToRest;

SimOptions windAndNoise(const Eigen::Vector3d& wind_mps, std::uint64_t seed) {
  SimOptions o;
  o.environment.wind_velocity_mps = wind_mps;
  o.gusts.std_mps = 1.0;
  o.position_noise_std_m = 0.01;
  o.seed = seed;
  return o;
}

TEST(Disturbances, HoverDriftIsBelowAMillimetreOver10s) {
  const Eigen::Vector3d p(2, -1, 3);
  SimOptions o;
  o.settle_time_s = 0.0;
  const FlightResult r = fly(restToRest(p, p, 10.0), o);
  ASSERT_EQ(r.log.size(), 2000u);
  double drift = 0.0;
  for (const FlightSample& s : r.log) drift = std::max(drift, (s.position - p).norm());
  drift = std::max(drift, (r.final_state.position - p).norm());
  EXPECT_LT(drift, 1e-3);  // measured: 0 (hover is an exact equilibrium of plant and controller)
  // In a steady 3 m/s wind the start is a transient (the observer learns the drag, 4 mm at most),
  // after which the vehicle holds its place to within a millimetre.
  o.environment.wind_velocity_mps = Eigen::Vector3d(3, 0, 0);
  const FlightResult windy = fly(restToRest(p, p, 10.0), o);
  double transient = 0.0, held = 0.0;
  for (const FlightSample& s : windy.log) {
    double& worst = s.t_s < 3.0 ? transient : held;
    worst = std::max(worst, (s.position - p).norm());
  }
  EXPECT_LT(transient, 0.01);
  EXPECT_LT(held, 1e-3);
}

// The same seed gives the same flight, to the last bit; another seed a different one.
TEST(Disturbances, WindGustsAndNoiseAreReproducibleForASeed) {
  const auto ref = test::slalom(3.0);
  const FlightResult a = fly(ref, windAndNoise({3, 0, 0}, 42)), b = fly(ref, windAndNoise({3, 0, 0}, 42));
  EXPECT_EQ(a.metrics.rms_tracking_error_m, b.metrics.rms_tracking_error_m);
  EXPECT_EQ(a.metrics.max_tracking_error_m, b.metrics.max_tracking_error_m);
  EXPECT_EQ(a.final_state.position, b.final_state.position);
  ASSERT_EQ(a.log.size(), b.log.size());
  for (std::size_t i = 0; i < a.log.size(); ++i) ASSERT_EQ(a.log[i].position, b.log[i].position) << i;
  const FlightResult c = fly(ref, windAndNoise({3, 0, 0}, 43));
  EXPECT_NE(a.final_state.position, c.final_state.position);
  // Gusts alone (no noise) are seeded too.
  SimOptions g = windAndNoise({0, 3, 0}, 5);
  g.position_noise_std_m = 0.0;
  const FlightResult g1 = fly(ref, g), g2 = fly(ref, g);
  EXPECT_EQ(g1.final_state.position, g2.final_state.position);
  g.seed = 6;
  EXPECT_NE(fly(ref, g).final_state.position, g1.final_state.position);
}

// The slalom at the paper's limits in a 3 m/s wind from four directions, with gusts of 1 m/s and
// 1 cm of position noise: the error stays at millimetres with the disturbance observer (measured, seed
// 7: rms 4–7 mm, max ≤ 16 mm) and bounded without it (the PD law alone: rms 7–14 cm, max ≤ 25 cm).
TEST(Disturbances, TrackingStaysBoundedInWindGustsAndNoise) {
  const auto ref = test::slalom(6.0);
  for (const Eigen::Vector3d& wind : {Eigen::Vector3d(3, 0, 0), Eigen::Vector3d(-3, 0, 0), Eigen::Vector3d(0, 3, 0),
                                      Eigen::Vector3d(0, -2.1213, 2.1213)}) {
    const FlightResult r = fly(ref, windAndNoise(wind, 7));
    EXPECT_LT(r.metrics.rms_tracking_error_m, 0.012) << wind.transpose();
    EXPECT_LT(r.metrics.max_tracking_error_m, 0.03) << wind.transpose();
    EXPECT_LT(r.metrics.final_position_error_m, 0.03) << wind.transpose();
    EXPECT_EQ(r.metrics.motor_saturation_s, 0.0) << wind.transpose();
    SimOptions pd = windAndNoise(wind, 7);
    pd.gains.disturbance_observer = false;
    const FlightResult without = fly(ref, pd);
    EXPECT_LT(without.metrics.max_tracking_error_m, 0.5) << wind.transpose();
    EXPECT_GT(without.metrics.rms_tracking_error_m, 3.0 * r.metrics.rms_tracking_error_m) << wind.transpose();
  }
}

// A constant force d leaves the PD law's offset d/K_x (simulator_test.cpp); the observer removes it.
TEST(Disturbances, ObserverRemovesTheConstantForceOffset) {
  SimOptions o;
  o.yaw.mode = YawMode::kFixed;
  o.environment.external_force_N = Eigen::Vector3d(0.5, 0.0, -0.3);
  const Eigen::Vector3d p(0, 0, 2);
  const FlightResult r = fly(restToRest(p, p, 5.0), o);
  EXPECT_LT((r.final_state.position - p).norm(), 1e-3);  // measured 3e-7 m; the PD law alone: 9 cm
}

TEST(Disturbances, RejectsBadGustOptions) {
  const auto ref = restToRest({0, 0, 1}, {1, 0, 1}, 1.0);
  SimOptions o;
  o.gusts.std_mps = -1.0;
  EXPECT_THROW(fly(ref, o), std::invalid_argument);
  o = {};
  o.gusts.time_constant_s = 0.0;
  EXPECT_THROW(fly(ref, o), std::invalid_argument);
  o = {};
  o.gains.disturbance_time_constant_s = std::nan("");
  EXPECT_THROW(fly(ref, o), std::invalid_argument);
}

}  // namespace
}  // namespace ompl_kino_ro::sim
