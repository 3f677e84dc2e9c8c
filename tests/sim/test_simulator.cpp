// The simulator end to end: hover, rest-to-rest, circle, saturation, bad input, options.
#include "ompl_kino_ro/sim/simulator.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "reference_trajectories.h"

namespace ompl_kino_ro::sim {
namespace {

using test::circle;
using test::restToRest;

TEST(Simulator, Explore) {
  SimOptions o;
  if (getenv("NODRAG")) o.params.drag_coefficient = 0;
  if (getenv("FIXYAW")) o.yaw.mode = YawMode::kFixed;
  if (getenv("DRAGFF")) o.gains.drag_feedforward = o.params.drag_coefficient;
  if (getenv("NOLAG")) o.params.motor_time_constant_s = 0;
  {
    const auto r = fly(restToRest({0, 0, 0}, {0, 0, 0}, 5.0), o);
    printf("hover: rms %.3g max %.3g tilt %.3g sat %.3g\n", r.metrics.rms_tracking_error_m,
           r.metrics.max_tracking_error_m, r.metrics.max_tilt_deg, r.metrics.motor_saturation_s);
  }
  for (bool ff : {true, false}) {
    o.gains.body_rate_feedforward = ff;
    const auto r = fly(restToRest({0, 0, 1}, {10, 0, 1}, 4.0), o);
    printf("quintic ff=%d: rms %.3g max %.3g tilt %.3g sat %.3g final %.3g wall %.3g\n", ff,
           r.metrics.rms_tracking_error_m, r.metrics.max_tracking_error_m, r.metrics.max_tilt_deg,
           r.metrics.motor_saturation_s, r.metrics.final_position_error_m, r.metrics.wall_time_s);
    const auto c = fly(circle({0, 0, 2}, 3.0, 3.0, 2.0, 12.0), o);
    printf("circle ff=%d: rms %.3g max %.3g tilt %.3g sat %.3g final %.3g wall %.3g\n", ff,
           c.metrics.rms_tracking_error_m, c.metrics.max_tracking_error_m, c.metrics.max_tilt_deg,
           c.metrics.motor_saturation_s, c.metrics.final_position_error_m, c.metrics.wall_time_s);
    const auto a = fly(restToRest({0, 0, 1}, {10, 0, 1}, 1.5), o);
    printf("aggr1.5 ff=%d: rms %.3g max %.3g tilt %.3g sat %.3g final %.3g\n", ff, a.metrics.rms_tracking_error_m,
           a.metrics.max_tracking_error_m, a.metrics.max_tilt_deg, a.metrics.motor_saturation_s,
           a.metrics.final_position_error_m);
    const auto b = fly(restToRest({0, 0, 1}, {10, 0, 1}, 0.8), o);
    printf("aggr0.8 ff=%d: rms %.3g max %.3g tilt %.3g sat %.3g final %.3g\n", ff, b.metrics.rms_tracking_error_m,
           b.metrics.max_tracking_error_m, b.metrics.max_tilt_deg, b.metrics.motor_saturation_s,
           b.metrics.final_position_error_m);
  }
}

}  // namespace
}  // namespace ompl_kino_ro::sim
