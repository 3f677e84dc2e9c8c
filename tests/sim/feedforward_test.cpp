// The controller's feed-forward at the paper's limits (7 m/s, 5 m/s², 15 m/s³): the full controller
// tracks a slalom that reaches them to millimetres, and switching off any one piece of the feed-forward
// makes it measurably worse. The thresholds leave a factor of about two to the measured values
// (docs/simulator.md has the table).
#include <gtest/gtest.h>

#include <functional>
#include <string>
#include <vector>

#include "ompl_kino_ro/sim/simulator.h"
#include "reference_trajectories.h"

namespace ompl_kino_ro::sim {
namespace {

const core::PiecewiseTrajectory& slalomAtTheLimits() {
  static const core::PiecewiseTrajectory traj = test::slalom(6.0);
  return traj;
}

double rmsError(const std::function<void(SimOptions&)>& change) {
  SimOptions o;
  change(o);
  return fly(slalomAtTheLimits(), o).metrics.rms_tracking_error_m;
}

TEST(FeedForward, TheSlalomReachesThePapersLimits) {
  const auto& traj = slalomAtTheLimits();
  double v = 0.0, a = 0.0, j = 0.0;
  for (double t = 0.0; t < traj.duration(); t += 1e-3) {
    v = std::max(v, traj.velocity(t).norm());
    a = std::max(a, traj.acceleration(t).norm());
    j = std::max(j, traj.jerk(t).norm());
  }
  EXPECT_NEAR(v, 6.71, 0.01);
  EXPECT_NEAR(a, 5.0, 0.01);
  EXPECT_NEAR(j, 15.0, 0.05);
}

// Measured: rms 1.1 mm, max 3.8 mm, no saturation, 27.5° of tilt.
TEST(FeedForward, FullControllerTracksThePapersLimitsToMillimetres) {
  const FlightResult r = fly(slalomAtTheLimits(), {});
  EXPECT_LT(r.metrics.rms_tracking_error_m, 0.0025);
  EXPECT_LT(r.metrics.max_tracking_error_m, 0.008);
  EXPECT_EQ(r.metrics.motor_saturation_s, 0.0);
  EXPECT_LT(r.metrics.max_tilt_deg, 30.0);
}

// Each piece off, the rest on (measured rms: drag 5.5 mm — the disturbance observer then takes the
// drag, late —, body rate 41 mm, angular acceleration 2.9 mm, motor lag 2.7 mm, attitude-rate refresh
// 2.3 mm, all of them 45 mm, the authors' controller 125 mm; all on 1.1 mm).
TEST(FeedForward, EachPieceReducesTheTrackingError) {
  const double all = rmsError([](SimOptions&) {});
  struct Piece {
    std::string name;
    std::function<void(SimOptions&)> off;
    double min_ratio;
  };
  const std::vector<Piece> pieces = {
      {"drag", [](SimOptions& o) { o.gains.drag_feedforward = 0.0; }, 3.0},
      {"body rate", [](SimOptions& o) { o.gains.body_rate_feedforward = false; }, 10.0},
      {"angular acceleration", [](SimOptions& o) { o.gains.angular_acceleration_feedforward = false; }, 1.6},
      {"motor lag", [](SimOptions& o) { o.gains.motor_lag_compensation = false; }, 1.6},
      {"attitude-rate refresh", [](SimOptions& o) { o.gains.feedforward_at_attitude_rate = false; }, 1.4},
      {"all feed-forward", [](SimOptions& o) { o.gains = o.gains.withoutFeedForward(); }, 10.0},
      {"the authors' controller", [](SimOptions& o) { o.gains = Se3Gains::authors(); }, 30.0},
  };
  for (const Piece& p : pieces) {
    const double without = rmsError(p.off);
    EXPECT_GT(without, p.min_ratio * all) << p.name << " off: " << without << " m, all on: " << all << " m";
  }
}

}  // namespace
}  // namespace ompl_kino_ro::sim
