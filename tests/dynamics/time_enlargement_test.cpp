// Time enlargement on limit violations: every feasible result satisfies the limits (by the exact
// maxima), keeps the boundary states, and is longer than τ*.
#include "ompl_kino_ro/dynamics/time_enlargement.h"

#include <gtest/gtest.h>

#include <cmath>

#include "random_states.h"

namespace ompl_kino_ro::dynamics {
namespace {

TEST(TimeEnlargement, FeasibleResultsSatisfyLimitsAndKeepBoundaryStates) {
  const auto pairs = test::randomPairs(701, test::sampleCount(6000));
  const DynamicLimits limits;  // 7 m/s, 5 m/s^2, 15 m/s^3
  const TimeEnlargementOptions te;
  for (const BoundaryVariant v : test::kAllVariants) {
    const SteerOptions o{50.0, 100.0, v};
    int violating = 0, rescued = 0;
    for (const auto& q : pairs) {
      const SteerResult opt = steer(q.from, q.to, o);
      ASSERT_TRUE(opt.ok());
      const SegmentMaxima m0 = segmentMaxima(opt.segment);
      if (m0.max_speed <= limits.v_max && m0.max_acc <= limits.a_max && m0.max_jerk <= limits.j_max) continue;
      ++violating;
      SteerResult r = opt;
      const bool ok = enlargeUntilFeasible(q.from, q.to, o, limits, te, r);
      bool feasible_flag = false;
      const SteerResult w = steerWithinLimits(q.from, q.to, o, limits, te, feasible_flag);
      EXPECT_EQ(feasible_flag, ok);
      if (!ok) {
        // Left unchanged on failure.
        EXPECT_EQ(r.duration, opt.duration);
        EXPECT_EQ(r.cost, opt.cost);
        continue;
      }
      ++rescued;
      EXPECT_EQ(w.duration, r.duration);
      const SegmentMaxima m = segmentMaxima(r.segment);
      EXPECT_LE(m.max_speed, limits.v_max);
      EXPECT_LE(m.max_acc, limits.a_max);
      EXPECT_LE(m.max_jerk, limits.j_max);
      EXPECT_GT(r.duration, opt.duration);
      EXPECT_LE(r.duration, opt.duration * std::pow(te.factor, te.max_steps) * (1 + 1e-12));
      EXPECT_EQ(r.segment.duration, r.duration);
      // The boundary states the variant fixes are kept (not plain time scaling).
      const double T = r.duration;
      EXPECT_LE(test::relativeError(r.segment.position(0.0), q.from.p), 1e-12);
      EXPECT_LE(test::relativeError(r.segment.velocity(0.0), q.from.v), 1e-12);
      EXPECT_LE(test::relativeError(r.segment.position(T), q.to.p), 1e-9);
      EXPECT_LE(test::relativeError(r.segment.velocity(T), q.to.v), 1e-9);
      if (v != BoundaryVariant::kStartAccelerationFree) {
        EXPECT_LE(test::relativeError(r.segment.acceleration(0.0), q.from.a), 1e-12);
      }
      if (v != BoundaryVariant::kEndAccelerationFree) {
        EXPECT_LE(test::relativeError(r.segment.acceleration(T), q.to.a), 1e-9);
      }
      // Its cost is that of the longer quintic, and higher than the optimum's.
      EXPECT_NEAR(r.cost, costForDuration(q.from, q.to, T, o.rho, v), 1e-9 * r.cost);
      EXPECT_GT(r.cost, opt.cost);
      if (HasFailure()) return;
    }
    std::printf("[ info ] %s: %d of %zu optimal edges violate the limits, %d made feasible\n", test::variantName(v),
                violating, pairs.size(), rescued);
    EXPECT_GT(rescued, static_cast<int>(test::sampleCount(50))) << test::variantName(v);
  }
}

TEST(TimeEnlargement, FeasibleOptimumIsReturnedUnchanged) {
  const KinoState a = KinoState::atRest({0, 0, 0}), b = KinoState::atRest({3, 0, 0});
  SteerResult r = steer(a, b);
  ASSERT_TRUE(withinLimits(r.segment, DynamicLimits()));
  const SteerResult before = r;
  EXPECT_TRUE(enlargeUntilFeasible(a, b, {}, DynamicLimits(), {}, r));
  EXPECT_EQ(r.duration, before.duration);
  EXPECT_EQ(r.cost, before.cost);
}

TEST(TimeEnlargement, GivesUpWithinItsBudget) {
  // Boundary speeds above v_max cannot be fixed by more time; neither can a bad factor.
  const KinoState a({0, 0, 0}, {9, 0, 0}, {0, 0, 0}), b({30, 0, 0}, {9, 0, 0}, {0, 0, 0});
  SteerResult r = steer(a, b);
  const SteerResult before = r;
  EXPECT_FALSE(enlargeUntilFeasible(a, b, {}, DynamicLimits(), {}, r));
  EXPECT_EQ(r.duration, before.duration);
  const KinoState c = KinoState::atRest({0, 0, 0}), d = KinoState::atRest({30, 0, 0});
  SteerResult s = steer(c, d);
  DynamicLimits tight;
  tight.j_max = 0.01;
  ASSERT_FALSE(withinLimits(s.segment, tight));
  EXPECT_FALSE(enlargeUntilFeasible(c, d, {}, tight, {1.0, 8}, s));  // factor must be > 1
  EXPECT_FALSE(enlargeUntilFeasible(c, d, {}, tight, {1.1, 0}, s));  // no steps
  SteerResult bad;                                                   // not a steer result
  EXPECT_FALSE(enlargeUntilFeasible(c, d, {}, DynamicLimits(), {}, bad));
}

// validate() names what is wrong; the defaults pass.
TEST(TimeEnlargement, OptionsValidateTheirRanges) {
  EXPECT_NO_THROW(TimeEnlargementOptions{}.validate());
  EXPECT_NO_THROW((TimeEnlargementOptions{1.5, 0}).validate());
  for (const TimeEnlargementOptions bad :
       {TimeEnlargementOptions{1.0, 8}, TimeEnlargementOptions{std::nan(""), 8}, TimeEnlargementOptions{INFINITY, 8},
        TimeEnlargementOptions{1.1, -1}, TimeEnlargementOptions{1.1, TimeEnlargementOptions::kMaxSteps + 1}})
    EXPECT_THROW(bad.validate(), std::invalid_argument) << bad.factor << " " << bad.max_steps;
}

}  // namespace
}  // namespace ompl_kino_ro::dynamics
