// The control sampler of the native planners draws jerks uniformly from the ball |j| <= j_max.
#include <gtest/gtest.h>

#include <ompl/control/spaces/RealVectorControlSpace.h>
#include <cmath>

#include "adapters_test_util.h"
#include "ompl_kino_ro/adapters/jerk_ball_control_sampler.h"
#include "ompl_kino_ro/adapters/kino_setup.h"

namespace ompl_kino_ro::adapters {
namespace {

TEST(JerkBallControlSampler, SamplesFillTheBallUniformly) {
  SetupOptions options;
  options.limits.j_max = 15.0;
  auto ss = makeSetup(okr_test::emptyWorld(), dynamics::KinoState::atRest({0, 0, 1}),
                      dynamics::KinoState::atRest({5, 0, 1}), options);
  const auto& cs = ss->getControlSpace();
  const auto sampler = cs->allocControlSampler();  // what every native planner gets
  ASSERT_NE(dynamic_cast<JerkBallControlSampler*>(sampler.get()), nullptr);
  ompl::control::Control* c = cs->allocControl();
  const int n = 20000;
  int outside_inner_cube = 0;
  double sum_sq = 0.0, sum_x = 0.0;
  for (int i = 0; i < n; ++i) {
    sampler->sample(c);
    const double* j = c->as<ompl::control::RealVectorControlSpace::ControlType>()->values;
    const double r2 = j[0] * j[0] + j[1] * j[1] + j[2] * j[2];
    ASSERT_LE(r2, 15.0 * 15.0 * (1 + 1e-12));
    const double half = 15.0 / std::sqrt(3.0);
    outside_inner_cube += std::abs(j[0]) > half || std::abs(j[1]) > half || std::abs(j[2]) > half;
    sum_sq += r2;
    sum_x += j[0];
  }
  cs->freeControl(c);
  // Uniform in the ball: E|j|^2 = 3/5 j_max^2; 1 - (2/√3)^3 / (4π/3) ≈ 63 % lie outside the inscribed cube.
  EXPECT_NEAR(sum_sq / n, 0.6 * 225.0, 0.02 * 0.6 * 225.0);
  EXPECT_NEAR(static_cast<double>(outside_inner_cube) / n, 1.0 - 8.0 / (3.0 * std::sqrt(3.0)) / (4.0 * M_PI / 3.0),
              0.02);
  EXPECT_NEAR(sum_x / n, 0.0, 0.2);
}

TEST(JerkBallControlSampler, RejectsABadSpaceOrLimit) {
  auto ss =
      makeSetup(okr_test::emptyWorld(), dynamics::KinoState::atRest({0, 0, 1}), dynamics::KinoState::atRest({5, 0, 1}));
  EXPECT_THROW(JerkBallControlSampler(ss->getControlSpace().get(), 0.0), std::invalid_argument);
  EXPECT_THROW(JerkBallControlSampler(nullptr, 15.0), std::invalid_argument);
}

}  // namespace
}  // namespace ompl_kino_ro::adapters
