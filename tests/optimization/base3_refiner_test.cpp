// Base3Refiner on front-end-like trajectories around simple obstacles: every success passes the
// independent checks (FCL at every millisecond, exact derivative maxima) and keeps the input's end
// states; every failure returns the input unchanged; bad options are rejected.

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <random>
#include <thread>
#include <vector>

#include "front_end_generator.h"
#include "independent_check.h"
#include "ompl_kino_ro/dynamics/bvp_steer.h"
#include "ompl_kino_ro/optimization/base3_bspline.h"
#include "ompl_kino_ro/optimization/trajectory_refiner.h"
#include "optimization/bspline_lbfgs.h"

namespace {

using namespace ompl_kino_ro;

std::shared_ptr<const collision::World> pillarWorld() {
  collision::Bounds b;
  b.min = Eigen::Vector3d(0, 0, 0);
  b.max = Eigen::Vector3d(20, 10, 3);
  return std::make_shared<collision::World>(
      b,
      std::vector<collision::Obstacle>{collision::Obstacle::box(Eigen::Vector3d(10, 5, 1.5), Eigen::Vector3d(2, 3, 3)),
                                       collision::Obstacle::cylinder(Eigen::Vector3d(6, 3, 1.5), 0.4, 3.0)});
}

bool identical(const core::PiecewiseTrajectory& a, const core::PiecewiseTrajectory& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t k = 0; k < a.size(); ++k)
    if (a.segments()[k].duration != b.segments()[k].duration || a.segments()[k].coeffs != b.segments()[k].coeffs)
      return false;
  return true;
}

TEST(Base3Refiner, SuccessesAreIndependentlyValidAndFailuresReturnTheInput) {
  const auto w = pillarWorld();
  const dynamics::DynamicLimits limits;
  const optimization::Base3Refiner refiner(w, limits, 50.0);
  EXPECT_GT(refiner.distanceFieldTimeS(), 0.0);
  std::mt19937_64 rng(21);
  std::uniform_real_distribution<double> y(1.5, 8.5);
  int inputs = 0, successes = 0;
  for (int attempt = 0; attempt < 20 && inputs < 8; ++attempt) {
    const auto in =
        okr_test::makeFrontEnd(w, Eigen::Vector3d(1.0, y(rng), 1.5), Eigen::Vector3d(19.0, y(rng), 1.5), rng);
    if (!in) continue;
    ++inputs;
    ASSERT_TRUE(okr_test::independentCheck(*w, *in, limits).ok());
    const optimization::RefineResult r = refiner.refine(*in);
    std::printf("input %d: %s, %d evaluations, %d reallocations, %.2f ms\n", inputs, toString(r.status), r.iterations,
                r.enlargements, 1e3 * r.time_s);
    EXPECT_GT(r.iterations, 0);
    EXPECT_EQ(r.distance_field_time_s, refiner.distanceFieldTimeS());
    if (!r.success) {
      EXPECT_TRUE(identical(r.trajectory, *in)) << toString(r.status);
      continue;
    }
    ++successes;
    const okr_test::IndependentVerdict v = okr_test::independentCheck(*w, r.trajectory, limits);
    EXPECT_TRUE(v.collision_free);
    EXPECT_TRUE(v.within_limits) << v.max_speed << " " << v.max_acc << " " << v.max_jerk;
    EXPECT_LT(okr_test::stateDistance(dynamics::stateAt(r.trajectory.segments().front(), 0.0),
                                      dynamics::stateAt(in->segments().front(), 0.0)),
              1e-6);
    const auto& a = r.trajectory.segments().back();
    const auto& b = in->segments().back();
    EXPECT_LT(okr_test::stateDistance(dynamics::stateAt(a, a.duration), dynamics::stateAt(b, b.duration)), 1e-6);
    EXPECT_LT(okr_test::maxJunctionJump(r.trajectory), 1e-6);
    EXPECT_LE(r.trajectory.duration(), refiner.options().max_duration_ratio * in->duration() + 1e-9);
  }
  ASSERT_GE(inputs, 5);
  EXPECT_GE(successes, 1) << "no success: the validity checks above were never exercised";
}

TEST(Base3Refiner, TightLimitsAreMetByTimeReallocationOrFail) {
  // Halved limits: the front-ends (planned for the default limits) are too fast, so a success
  // needs the knot span enlarged; any success must still be within the tighter limits.
  const auto w = pillarWorld();
  dynamics::DynamicLimits tight;
  tight.v_max = 3.5;
  tight.a_max = 2.5;
  const optimization::Base3Refiner refiner(w, tight, 50.0);
  std::mt19937_64 rng(22);
  int reallocated = 0;
  for (int attempt = 0; attempt < 6; ++attempt) {
    const auto in = okr_test::makeFrontEnd(w, Eigen::Vector3d(1.0, 2.0, 1.5), Eigen::Vector3d(19.0, 8.0, 1.5), rng);
    if (!in) continue;
    const optimization::RefineResult r = refiner.refine(*in);
    if (!r.success) continue;
    EXPECT_TRUE(okr_test::independentCheck(*w, r.trajectory, tight).ok());
    if (r.enlargements > 0) ++reallocated;
    EXPECT_LE(r.trajectory.duration(), 3.0 * in->duration() + 1e-9);
  }
  EXPECT_GE(reallocated, 1);
}

TEST(Base3Refiner, SingleSegmentAndInvalidInput) {
  const auto w = pillarWorld();
  const optimization::Base3Refiner refiner(w, {}, 50.0);
  const core::PiecewiseTrajectory one({dynamics::steer(dynamics::KinoState::atRest(Eigen::Vector3d(1, 1, 1.5)),
                                                       dynamics::KinoState::atRest(Eigen::Vector3d(4, 1.5, 1.5)))
                                           .segment});
  const optimization::RefineResult r = refiner.refine(one);
  EXPECT_NE(r.status, optimization::RefineStatus::kTooFewSegments);  // the spline has free points anyway
  if (r.success) {
    EXPECT_TRUE(okr_test::independentCheck(*w, r.trajectory, {}).ok());
  }
  EXPECT_EQ(refiner.refine(core::PiecewiseTrajectory()).status, optimization::RefineStatus::kInvalidInput);
}

TEST(Base3Refiner, ConcurrentRefinesGiveTheSameResults) {
  // Without a wall-time cap the method is deterministic; one refiner (and its shared distance
  // field) serves two threads.
  const auto w = pillarWorld();
  const optimization::Base3Refiner refiner(w, {}, 50.0);
  std::mt19937_64 rng(23);
  std::vector<core::PiecewiseTrajectory> inputs;
  for (int attempt = 0; attempt < 10 && inputs.size() < 4; ++attempt)
    if (auto in = okr_test::makeFrontEnd(w, Eigen::Vector3d(1.0, 2.0, 1.5), Eigen::Vector3d(19.0, 7.0, 1.5), rng))
      inputs.push_back(*in);
  ASSERT_GE(inputs.size(), 2u);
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

TEST(Base3Refiner, ControlPointsStayInsideTheBounds) {
  // A low ceiling obstacle and a large clearance threshold push the control points onto the
  // floor: they must stop 1 mm above it, so that no rounding puts the curve outside the bounds.
  collision::Bounds b;
  b.min = Eigen::Vector3d(0, 0, 0);
  b.max = Eigen::Vector3d(10, 4, 3);
  const collision::World w(b, {collision::Obstacle::box(Eigen::Vector3d(5, 2, 1.8), Eigen::Vector3d(10, 4, 2.4))});
  const optimization::detail::ClearanceField field(w, 0.05, 1'000'000);
  optimization::detail::BsplineCostParams params;
  params.clearance_threshold_m = 1.0;
  params.distance_weight = 100.0;
  const optimization::detail::BsplineCost cost(field, params);
  optimization::detail::UniformBspline spline;
  spline.knot_span_s = 0.1;
  for (int i = 0; i < 30; ++i) spline.control_points.emplace_back(1.0 + 0.25 * i, 2.0, i < 3 || i >= 27 ? 0.2 : 0.0);
  optimization::detail::minimizeControlPoints(spline, cost, b, {});
  for (std::size_t i = 3; i + 3 < spline.control_points.size(); ++i)
    EXPECT_GE(spline.control_points[i].z(), 1e-3 - 1e-12) << i;
  const core::PiecewiseTrajectory t = optimization::detail::toPiecewiseTrajectory(spline);
  double lowest = 1.0;
  for (const auto& s : t.segments())
    for (double u = 0.0; u <= s.duration + 1e-12; u += s.duration / 8) lowest = std::min(lowest, s.position(u).z());
  EXPECT_GT(lowest, 0.0);
  EXPECT_LT(lowest, 0.01);  // the penalty did push the curve down to the floor
}

TEST(Base3Refiner, BadOptionsAreRejected) {
  const auto w = pillarWorld();
  EXPECT_THROW(optimization::Base3Refiner(nullptr, {}, 50.0), std::invalid_argument);
  EXPECT_THROW(optimization::Base3Refiner(w, {}, 0.0), std::invalid_argument);
  dynamics::DynamicLimits bad;
  bad.v_max = 0.0;
  EXPECT_THROW(optimization::Base3Refiner(w, bad, 50.0), std::invalid_argument);
  const auto rejects = [&](auto mutate) {
    optimization::Base3Options o;
    mutate(o);
    EXPECT_THROW(optimization::Base3Refiner(w, {}, 50.0, o), std::invalid_argument);
  };
  rejects([](auto& o) { o.control_point_spacing_m = 0.0; });
  rejects([](auto& o) { o.smoothness_weight = 0.0; });
  rejects([](auto& o) { o.distance_weight = -1.0; });
  rejects([](auto& o) { o.feasibility_weight = std::nan(""); });
  rejects([](auto& o) { o.clearance_threshold_m = -0.1; });
  rejects([](auto& o) { o.field_resolution_m = 0.0; });
  rejects([](auto& o) { o.field_max_vertices = 0; });
  rejects([](auto& o) { o.max_evaluations = 0; });
  rejects([](auto& o) { o.max_time_s = -1.0; });
  rejects([](auto& o) { o.xtol_rel = -1e-4; });
  rejects([](auto& o) { o.variable_box_m = 0.0; });
  rejects([](auto& o) { o.lbfgs_memory = -1; });
  rejects([](auto& o) { o.max_reallocations = -1; });
  rejects([](auto& o) { o.max_duration_ratio = 1.0; });
  rejects([](auto& o) { o.reallocation_margin = 0.99; });
}

// Base 3 is registered like the other refiners: listed by refinerNames(), built by makeRefiner()
// as a TrajectoryRefiner named "Base3" that refines like a directly built Base3Refiner.
TEST(Base3Refiner, IsBuiltByNameLikeTheOtherRefiners) {
  const auto& names = optimization::refinerNames();
  EXPECT_NE(std::find(names.begin(), names.end(), "base3"), names.end());
  const auto w = pillarWorld();
  const std::unique_ptr<optimization::TrajectoryRefiner> by_name = optimization::makeRefiner("base3", w, {}, 50.0);
  ASSERT_NE(by_name, nullptr);
  EXPECT_EQ(by_name->name(), "Base3");
  EXPECT_NE(dynamic_cast<const optimization::Base3Refiner*>(by_name.get()), nullptr);
  const core::PiecewiseTrajectory input(
      {dynamics::steer(dynamics::KinoState::atRest({1, 1, 1.5}), dynamics::KinoState::atRest({4, 1, 1.5})).segment});
  const optimization::RefineResult a = by_name->refine(input);
  const optimization::RefineResult b = optimization::Base3Refiner(w, {}, 50.0).refine(input);
  EXPECT_TRUE(a.success) << optimization::toString(a.status);
  EXPECT_EQ(a.success, b.success);
  EXPECT_EQ(a.iterations, b.iterations);
  EXPECT_GT(a.distance_field_time_s, 0.0);
  EXPECT_THROW(optimization::makeRefiner("base3", nullptr, {}, 50.0), std::invalid_argument);
}

}  // namespace
