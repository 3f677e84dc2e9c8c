// The back-end refiner (Proposed) and the baselines Base 1 and Base 2 on front-end-like
// trajectories in a small seeded forest: every success passes the independent checks and keeps
// the input's end states; every failure returns the input unchanged.

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <random>
#include <thread>

#include "front_end_generator.h"
#include "independent_check.h"
#include "ompl_kino_ro/optimization/base1_homotopy.h"
#include "ompl_kino_ro/optimization/base2_fixed_waypoints.h"
#include "ompl_kino_ro/optimization/proposed_refiner.h"

namespace {

using namespace ompl_kino_ro;

std::shared_ptr<const collision::World> forest(unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> x(3, 27), y(0.5, 9.5), side(0.4, 1.5), yaw(0, 3.14);
  std::vector<collision::Obstacle> obs;
  for (int i = 0; i < 22; ++i) {
    const double s = side(rng);
    obs.push_back(collision::Obstacle::box(Eigen::Vector3d(x(rng), y(rng), 1.5), Eigen::Vector3d(s, s, 3.0), yaw(rng)));
  }
  collision::Bounds b;
  b.min = Eigen::Vector3d(0, 0, 0);
  b.max = Eigen::Vector3d(30, 10, 3);
  return std::make_shared<collision::World>(b, obs);
}

std::vector<core::PiecewiseTrajectory> frontEnds(const std::shared_ptr<const collision::World>& w, int count,
                                                 unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> y(1.5, 8.5);
  std::vector<core::PiecewiseTrajectory> out;
  for (int attempt = 0; attempt < 4 * count && static_cast<int>(out.size()) < count; ++attempt) {
    const auto t =
        okr_test::makeFrontEnd(w, Eigen::Vector3d(1.0, y(rng), 1.5), Eigen::Vector3d(29.0, y(rng), 1.5), rng);
    if (t && t->size() >= 2) out.push_back(*t);
  }
  return out;
}

bool identical(const core::PiecewiseTrajectory& a, const core::PiecewiseTrajectory& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t k = 0; k < a.size(); ++k)
    if (a.segments()[k].duration != b.segments()[k].duration || a.segments()[k].coeffs != b.segments()[k].coeffs)
      return false;
  return true;
}

template <class R>
int checkRefiner(const R& refiner, const collision::World& w, const std::vector<core::PiecewiseTrajectory>& inputs,
                 const dynamics::DynamicLimits& limits, double* jerk_ratio_sum) {
  int ok = 0;
  for (const auto& in : inputs) {
    const optimization::RefineResult r = refiner.refine(in);
    EXPECT_GE(r.time_s, 0.0);
    if (!r.success) {
      EXPECT_TRUE(identical(r.trajectory, in)) << toString(r.status);
      continue;
    }
    ++ok;
    EXPECT_EQ(r.status, optimization::RefineStatus::kSuccess);
    const okr_test::IndependentVerdict v = okr_test::independentCheck(w, r.trajectory, limits);
    EXPECT_TRUE(v.collision_free);
    EXPECT_TRUE(v.within_limits) << v.max_speed << " " << v.max_acc << " " << v.max_jerk;
    EXPECT_LT(okr_test::stateDistance(dynamics::stateAt(r.trajectory.segments().front(), 0.0),
                                      dynamics::stateAt(in.segments().front(), 0.0)),
              1e-9);
    const auto& a = r.trajectory.segments().back();
    const auto& b = in.segments().back();
    EXPECT_LT(okr_test::stateDistance(dynamics::stateAt(a, a.duration), dynamics::stateAt(b, b.duration)), 1e-9);
    EXPECT_LT(okr_test::maxJunctionJump(r.trajectory), 1e-9);
    *jerk_ratio_sum += r.trajectory.jerkIntegral() / in.jerkIntegral();
  }
  return ok;
}

TEST(Refiners, SuccessesAreFeasibleAndFailuresReturnTheInput) {
  const auto w = forest(41);
  const dynamics::DynamicLimits limits;
  const auto inputs = frontEnds(w, 12, 7);
  ASSERT_GE(inputs.size(), 10u);
  for (const auto& in : inputs) {
    ASSERT_TRUE(okr_test::independentCheck(*w, in, limits).ok());  // the generator's promise
  }
  double jp = 0, j1 = 0, j2 = 0;
  const int ok_p = checkRefiner(optimization::ProposedRefiner(w, limits, 50.0), *w, inputs, limits, &jp);
  const int ok_1 = checkRefiner(optimization::Base1Refiner(w, limits, 50.0), *w, inputs, limits, &j1);
  const int ok_2 = checkRefiner(optimization::Base2Refiner(w, limits, 50.0), *w, inputs, limits, &j2);
  std::printf("success Proposed %d, Base 1 %d, Base 2 %d of %zu; mean jerk ratio %.3f %.3f %.3f\n", ok_p, ok_1, ok_2,
              inputs.size(), ok_p ? jp / ok_p : 0.0, ok_1 ? j1 / ok_1 : 0.0, ok_2 ? j2 / ok_2 : 0.0);
  EXPECT_GE(ok_p, ok_1);
  EXPECT_GE(2 * ok_p, static_cast<int>(inputs.size()));
  if (ok_p > 0) {
    EXPECT_LT(jp / ok_p, 1.0);  // smoother than the front-end on average
  }
}

TEST(Refiners, OneSegmentIsRejectedUnchanged) {
  const auto w = forest(41);
  const core::PolySegment s = dynamics::steer(dynamics::KinoState::atRest(Eigen::Vector3d(1, 1, 1.5)),
                                              dynamics::KinoState::atRest(Eigen::Vector3d(2, 1, 1.5)))
                                  .segment;
  const core::PiecewiseTrajectory in({s});
  for (const optimization::RefineResult& r :
       {optimization::ProposedRefiner(w, {}, 50.0).refine(in), optimization::Base1Refiner(w, {}, 50.0).refine(in),
        optimization::Base2Refiner(w, {}, 50.0).refine(in)}) {
    EXPECT_FALSE(r.success);
    EXPECT_EQ(r.status, optimization::RefineStatus::kTooFewSegments);
    EXPECT_TRUE(identical(r.trajectory, in));
  }
  const optimization::RefineResult empty =
      optimization::ProposedRefiner(w, {}, 50.0).refine(core::PiecewiseTrajectory());
  EXPECT_EQ(empty.status, optimization::RefineStatus::kInvalidInput);
}

TEST(Refiners, BadArgumentsThrow) {
  const auto w = forest(41);
  EXPECT_THROW(optimization::ProposedRefiner(nullptr, {}, 50.0), std::invalid_argument);
  EXPECT_THROW(optimization::Base1Refiner(w, {}, 0.0), std::invalid_argument);
  optimization::ProposedRefinerOptions o;
  o.weights.resemblance = 0.0;
  EXPECT_THROW(optimization::ProposedRefiner(w, {}, 50.0, o), std::invalid_argument);
  optimization::Base2Options o2;
  o2.loop.max_iterations = 0;
  EXPECT_THROW(optimization::Base2Refiner(w, {}, 50.0, o2), std::invalid_argument);
  o2.loop.max_iterations = 30;
  o2.min_piece_s = 0.0;
  EXPECT_THROW(optimization::Base2Refiner(w, {}, 50.0, o2), std::invalid_argument);
}

TEST(Refiners, ConcurrentRefinesGiveTheSameResults) {
  const auto w = forest(43);
  const auto inputs = frontEnds(w, 6, 11);
  const optimization::ProposedRefiner refiner(w, {}, 50.0);
  std::vector<optimization::RefineResult> serial, parallel(inputs.size());
  for (const auto& in : inputs) serial.push_back(refiner.refine(in));
  auto work = [&](std::size_t begin) {
    for (std::size_t i = begin; i < inputs.size(); i += 2) parallel[i] = refiner.refine(inputs[i]);
  };
  std::thread a(work, 0), b(work, 1);
  a.join();
  b.join();
  for (std::size_t i = 0; i < inputs.size(); ++i) {
    EXPECT_EQ(serial[i].success, parallel[i].success);
    EXPECT_EQ(serial[i].iterations, parallel[i].iterations);
    EXPECT_TRUE(identical(serial[i].trajectory, parallel[i].trajectory));
  }
}

}  // namespace

// Base 1 with the reference's last weight w = 100 (include_identity): every feasible input then
// succeeds, and where the w < 100 sweep failed, the result reproduces the input.
TEST(Refiners, Base1IncludeIdentityIsTheReferenceSweep) {
  // A 0.5 m wall across the box with one 0.75 m gap far from the straight line: smoothing the
  // detour without obstacle information cuts into the wall, so the w < 100 sweep often fails.
  collision::Bounds bounds;
  bounds.min = Eigen::Vector3d(0, 0, 0);
  bounds.max = Eigen::Vector3d(30, 10, 3);
  const std::vector<collision::Obstacle> wall = {
      collision::Obstacle::box(Eigen::Vector3d(15, 1.0, 1.5), Eigen::Vector3d(0.5, 2.0, 3.0)),      // y in [0, 2]
      collision::Obstacle::box(Eigen::Vector3d(15, 6.375, 1.5), Eigen::Vector3d(0.5, 7.25, 3.0))};  // y in [2.75, 10]
  const auto w = std::make_shared<const collision::World>(bounds, wall);
  const dynamics::DynamicLimits limits;
  std::mt19937_64 rng(3);
  std::vector<core::PiecewiseTrajectory> inputs;
  for (int attempt = 0; attempt < 40 && inputs.size() < 8; ++attempt) {
    const auto t = okr_test::makeFrontEnd(w, Eigen::Vector3d(2.0, 8.0, 1.5), Eigen::Vector3d(28.0, 8.0, 1.5), rng);
    if (t && t->size() >= 2) inputs.push_back(*t);
  }
  ASSERT_GE(inputs.size(), 4u);
  optimization::Base1Options with;
  with.include_identity = true;
  const optimization::Base1Refiner plain(w, limits, 50.0), reference(w, limits, 50.0, with);
  int plain_failures = 0;
  for (const auto& in : inputs) {
    const optimization::RefineResult a = plain.refine(in), b = reference.refine(in);
    ASSERT_TRUE(b.success) << toString(b.status);
    if (a.success) {
      EXPECT_TRUE(identical(a.trajectory, b.trajectory));  // the same first feasible weight
      continue;
    }
    ++plain_failures;
    EXPECT_EQ(b.iterations, a.iterations + 1);  // w = 100 solved once more
    ASSERT_NEAR(b.trajectory.duration(), in.duration(), 1e-9);
    double dev = 0.0;
    for (double t = 0.0; t <= in.duration(); t += 1e-3)
      dev = std::max(dev, (b.trajectory.position(t) - in.position(t)).norm());
    EXPECT_LT(dev, 1e-6);
    EXPECT_TRUE(okr_test::independentCheck(*w, b.trajectory, limits).ok());
  }
  EXPECT_GT(plain_failures, 0) << "no input exercised w = 100";
}
