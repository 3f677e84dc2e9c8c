// Regional optimizer, grid A* and the NeedOptimize rule, in small hand-made worlds.

#include <gtest/gtest.h>

#include <random>
#include <thread>

#include "edge_harvest.h"
#include "independent_check.h"
#include "ompl_kino_ro/collision/trajectory_checker.h"
#include "ompl_kino_ro/dynamics/bvp_steer.h"
#include "ompl_kino_ro/optimization/grid_astar.h"
#include "ompl_kino_ro/optimization/need_optimize.h"
#include "ompl_kino_ro/optimization/regional_optimizer.h"

namespace {

using namespace ompl_kino_ro;
using optimization::RegionalOptimizer;

std::shared_ptr<const collision::World> pillarWorld() {
  collision::Bounds b;
  b.min = Eigen::Vector3d(-10, -10, 0);
  b.max = Eigen::Vector3d(10, 10, 3);
  return std::make_shared<collision::World>(b, std::vector<collision::Obstacle>{collision::Obstacle::box(
                                                   Eigen::Vector3d(0, 0, 1.5), Eigen::Vector3d(1, 1, 3))});
}

// A 2.5-D forest: `n` random pillars in a 20 x 10 x 3 m box (seeded).
std::shared_ptr<const collision::World> smallForest(unsigned seed, int n) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> x(1, 19), y(1, 9), side(0.4, 1.2), yaw(0, 3.14);
  std::vector<collision::Obstacle> obs;
  for (int i = 0; i < n; ++i) {
    const double s = side(rng);
    obs.push_back(collision::Obstacle::box(Eigen::Vector3d(x(rng), y(rng), 1.5), Eigen::Vector3d(s, s, 3.0), yaw(rng)));
  }
  collision::Bounds b;
  b.min = Eigen::Vector3d(0, 0, 0);
  b.max = Eigen::Vector3d(20, 10, 3);
  return std::make_shared<collision::World>(b, obs);
}

core::PolySegment straightThroughPillar() {
  // 4.5 m at 1.5 m/s straight through a 1 m pillar (1.6 m wide inflated), 0.1 m off its axis.
  const dynamics::KinoState from(Eigen::Vector3d(-2.25, 0.1, 1.5), Eigen::Vector3d(1.5, 0, 0), Eigen::Vector3d::Zero());
  const dynamics::KinoState to(Eigen::Vector3d(2.25, 0.1, 1.5), Eigen::Vector3d(1.5, 0, 0), Eigen::Vector3d::Zero());
  return dynamics::steer(from, to).segment;
}

void expectValidResult(const collision::World& w, const core::PolySegment& edge, const optimization::RegionalResult& r,
                       const dynamics::DynamicLimits& limits, int pieces) {
  ASSERT_TRUE(r.success);
  ASSERT_EQ(static_cast<int>(r.trajectory.size()), pieces);
  const okr_test::IndependentVerdict v = okr_test::independentCheck(w, r.trajectory, limits);
  EXPECT_TRUE(v.collision_free);
  EXPECT_TRUE(v.within_limits) << v.max_speed << " " << v.max_acc << " " << v.max_jerk;
  EXPECT_LT(
      okr_test::stateDistance(dynamics::stateAt(r.trajectory.segments().front(), 0.0), dynamics::stateAt(edge, 0.0)),
      1e-9);
  const auto& last = r.trajectory.segments().back();
  EXPECT_LT(okr_test::stateDistance(dynamics::stateAt(last, last.duration), dynamics::stateAt(edge, edge.duration)),
            1e-9);
  EXPECT_LT(okr_test::maxJunctionJump(r.trajectory), 1e-9);
}

TEST(GridAstar, FindsAFreePathAroundAPillar) {
  const auto w = pillarWorld();
  const Eigen::Vector3d a(-1.0, 0.05, 1.5), b(1.0, -0.05, 1.5);
  const optimization::GridAstarResult r = optimization::gridAstar(*w, a, b, {0.1, 1.0, 20000, 0.0});
  ASSERT_TRUE(r.found);
  EXPECT_LT((r.path.front() - a).norm(), 1e-12);
  EXPECT_LT((r.path.back() - b).norm(), 1e-12);
  for (const auto& p : r.path) EXPECT_TRUE(w->isFreeExact(p));
  for (std::size_t i = 0; i + 1 < r.path.size(); ++i)
    EXPECT_LE((r.path[i + 1] - r.path[i]).norm(), 0.1 * std::sqrt(3.0) + 1e-9);
  // Around a 1 m pillar inflated by 0.3 m: longer than the 2 m straight line, shorter than a detour of 4 m.
  double len = 0.0;
  for (std::size_t i = 0; i + 1 < r.path.size(); ++i) len += (r.path[i + 1] - r.path[i]).norm();
  EXPECT_GT(len, 2.0);
  EXPECT_LT(len, 4.5);
}

TEST(GridAstar, RespectsTheBudget) {
  const auto w = pillarWorld();
  const optimization::GridAstarResult r =
      optimization::gridAstar(*w, Eigen::Vector3d(-1.0, 0, 1.5), Eigen::Vector3d(1.0, 0, 1.5), {0.1, 1.0, 5, 0.0});
  EXPECT_FALSE(r.found);
  EXPECT_LE(r.expansions, 5);
  // The goal walled in by the window: the margin is too small to go around.
  const optimization::GridAstarResult tight =
      optimization::gridAstar(*w, Eigen::Vector3d(-1.0, 0, 1.5), Eigen::Vector3d(1.0, 0, 1.5), {0.1, 0.2, 20000, 0.0});
  EXPECT_FALSE(tight.found);
}

TEST(NeedOptimize, ThresholdsAreApplied) {
  const auto w = pillarWorld();
  const collision::TrajectoryChecker checker(w);
  const core::PolySegment edge = straightThroughPillar();
  const auto c = checker.collisionIntervals(edge);
  ASSERT_EQ(c.size(), 1u);
  optimization::NeedOptimizeOptions o;
  o.max_collision_duration_s = 10.0;
  EXPECT_TRUE(optimization::worthOptimizing(edge, c, o));
  EXPECT_FALSE(optimization::worthOptimizing(edge, {}, o));
  o.max_collision_duration_s = 0.1;  // the pillar takes ~0.8 s
  EXPECT_FALSE(optimization::worthOptimizing(edge, c, o));
  o.max_collision_duration_s = 10.0;
  o.max_distance_m = 4.0;
  EXPECT_FALSE(optimization::worthOptimizing(edge, c, o));
  o.max_distance_m = 5.5;
  auto two = c;
  two.push_back(c.front());
  EXPECT_FALSE(optimization::worthOptimizing(edge, two, o));
  auto no_exit = c;
  no_exit.front().exits = false;
  EXPECT_FALSE(optimization::worthOptimizing(edge, no_exit, o));
  o.min_progress_m = 3.0;
  o.progress_origin = Eigen::Vector3d(-5, 0, 1.5);
  EXPECT_TRUE(optimization::worthOptimizing(edge, c, o));  // 7.25 - 2.75 = 4.5 m of progress
  o.progress_origin = Eigen::Vector3d(0, 8, 1.5);
  EXPECT_FALSE(optimization::worthOptimizing(edge, c, o));
}

// NeedOptimizeOptions::validate(): the defaults and the collision-shape gates pass, each bad field throws.
TEST(NeedOptimize, OptionsValidateTheirRanges) {
  EXPECT_NO_THROW(optimization::NeedOptimizeOptions{}.validate());
  EXPECT_NO_THROW(optimization::collisionShapeGates().validate());
  const auto with = [](auto edit) {
    optimization::NeedOptimizeOptions o;
    edit(o);
    return o;
  };
  using O = optimization::NeedOptimizeOptions;
  for (const O& o :
       {with([](O& g) { g.min_distance_m = -1; }), with([](O& g) { g.max_distance_m = 1; }),
        with([](O& g) { g.max_collision_duration_s = -0.1; }), with([](O& g) { g.min_progress_m = std::nan(""); }),
        with([](O& g) { g.progress_origin.x() = INFINITY; }), with([](O& g) { g.sample_dt_s = 0; }),
        with([](O& g) { g.max_end_acceleration = 0; })})
    EXPECT_THROW(o.validate(), std::invalid_argument);
}

TEST(RegionalOptimizer, RepairsAnEdgeThroughAPillar) {
  const auto w = pillarWorld();
  const dynamics::DynamicLimits limits;
  const collision::TrajectoryChecker checker(w);
  const core::PolySegment edge = straightThroughPillar();
  const auto c = checker.collisionIntervals(edge);
  ASSERT_FALSE(c.empty());
  for (int pieces : {2, 3, 4}) {
    optimization::RegionalOptimizerOptions o;
    o.pieces = pieces;
    // Deterministic: the expansion budget only (the 1 ms A* clock runs out under the sanitizers).
    o.astar.max_time_s = 0.0;
    const RegionalOptimizer ro(w, limits, 50.0, o);
    const optimization::RegionalResult r = ro.optimize(edge, c);
    EXPECT_GE(r.iterations, 1);
    EXPECT_GE(r.attracting_points, 1);
    expectValidResult(*w, edge, r, limits, pieces);
  }
}

// The stop predicate: polled before every QP solve after the first; true ends the call at once,
// and a predicate that never fires changes nothing.
TEST(RegionalOptimizer, StopPredicateEndsTheCallBeforeTheNextSolve) {
  const auto w = smallForest(3, 14);
  std::mt19937_64 rng(17);
  const auto edges = okr_test::harvestEdges(w, rng, 80);
  optimization::RegionalOptimizerOptions o;
  o.astar.max_time_s = 0.0;  // deterministic: the expansion budget only
  const RegionalOptimizer ro(w, dynamics::DynamicLimits{}, 50.0, o);
  int multi_solve = 0;
  for (const auto& e : edges) {
    const optimization::RegionalResult plain = ro.optimize(e.edge, e.collisions);
    int polls = 0;
    const optimization::RegionalResult counted = ro.optimize(e.edge, e.collisions, [&polls] { return ++polls < 0; });
    EXPECT_EQ(counted.success, plain.success);
    EXPECT_EQ(counted.status, plain.status);
    EXPECT_EQ(counted.iterations, plain.iterations);
    EXPECT_LE(polls, plain.iterations);
    if (plain.iterations < 2 || plain.enlargements > 0) continue;
    ++multi_solve;
    // A solve that ends the call (a feasible iterate, a failed QP) is not followed by a poll; a
    // colliding last iterate is.
    const bool ended_on_a_collision = plain.status == optimization::RegionalStatus::kMaxIterations ||
                                      plain.status == optimization::RegionalStatus::kNoAttractingPoint ||
                                      plain.status == optimization::RegionalStatus::kEndsInCollision;
    EXPECT_EQ(polls, ended_on_a_collision ? plain.iterations : plain.iterations - 1);
    const optimization::RegionalResult stopped = ro.optimize(e.edge, e.collisions, [] { return true; });
    EXPECT_FALSE(stopped.success);
    EXPECT_EQ(stopped.status, optimization::RegionalStatus::kStopped);
    EXPECT_EQ(stopped.iterations, 1);
  }
  EXPECT_GE(multi_solve, 5);
}

TEST(RegionalOptimizer, FreeEdgeIsReturnedSplit) {
  const auto w = pillarWorld();
  const dynamics::KinoState from(Eigen::Vector3d(-5, -5, 1.5), Eigen::Vector3d(1, 0, 0), Eigen::Vector3d::Zero());
  const dynamics::KinoState to(Eigen::Vector3d(-2, -5, 1.5), Eigen::Vector3d(1, 0, 0), Eigen::Vector3d::Zero());
  const core::PolySegment edge = dynamics::steer(from, to).segment;
  const RegionalOptimizer ro(w, dynamics::DynamicLimits{}, 50.0);
  const auto r = ro.optimize(edge, {});
  expectValidResult(*w, edge, r, dynamics::DynamicLimits{}, 2);
  EXPECT_EQ(r.iterations, 0);
}

TEST(RegionalOptimizer, EndInsideAnObstacleFails) {
  const auto w = pillarWorld();
  const dynamics::KinoState from(Eigen::Vector3d(-3, 0, 1.5), Eigen::Vector3d(1, 0, 0), Eigen::Vector3d::Zero());
  const dynamics::KinoState to(Eigen::Vector3d(0, 0, 1.5), Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
  const core::PolySegment edge = dynamics::steer(from, to).segment;
  const collision::TrajectoryChecker checker(w);
  const auto c = checker.collisionIntervals(edge);
  ASSERT_FALSE(c.empty());
  EXPECT_FALSE(c.back().exits);
  const auto r = RegionalOptimizer(w, dynamics::DynamicLimits{}, 50.0).optimize(edge, c);
  EXPECT_FALSE(r.success);
  EXPECT_EQ(r.status, optimization::RegionalStatus::kEndsInCollision);
}

TEST(RegionalOptimizer, BadArgumentsThrow) {
  const auto w = pillarWorld();
  EXPECT_THROW(RegionalOptimizer(nullptr, dynamics::DynamicLimits{}, 50.0), std::invalid_argument);
  EXPECT_THROW(RegionalOptimizer(w, dynamics::DynamicLimits{}, -1.0), std::invalid_argument);
  optimization::RegionalOptimizerOptions o;
  o.pieces = 0;
  EXPECT_THROW(RegionalOptimizer(w, dynamics::DynamicLimits{}, 50.0, o), std::invalid_argument);
  core::PolySegment bad;
  EXPECT_FALSE(RegionalOptimizer(w, dynamics::DynamicLimits{}, 50.0).optimize(bad, {}).success);
}

// A small version of the harvest study (benchmarks/eval/optimization_regional.cpp): every success
// passes the independent checks, and RO repairs more edges than time enlargement alone.
TEST(RegionalOptimizer, HarvestedEdgesBeatTimeEnlargementOnly) {
  const auto w = smallForest(3, 14);
  const dynamics::DynamicLimits limits;
  std::mt19937_64 rng(17);
  const auto edges = okr_test::harvestEdges(w, rng, 80);
  ASSERT_GE(edges.size(), 60u);
  optimization::RegionalOptimizerOptions o;
  o.astar.max_time_s = 0.0;  // deterministic: the expansion budget only
  const RegionalOptimizer ro(w, limits, 50.0, o);
  const collision::TrajectoryChecker checker(w);
  int ro_ok = 0, te_ok = 0;
  for (const auto& e : edges) {
    const auto r = ro.optimize(e.edge, e.collisions);
    if (r.success) {
      ++ro_ok;
      expectValidResult(*w, e.edge, r, limits, 2);
    }
    if (okr_test::timeEnlargementOnly(checker, e, limits, 1.0 / 0.9, 8)) ++te_ok;
  }
  std::printf("RO %d / %zu, time enlargement only %d / %zu\n", ro_ok, edges.size(), te_ok, edges.size());
  EXPECT_GT(ro_ok, te_ok);
  EXPECT_GE(ro_ok, static_cast<int>(edges.size()) / 10);
}

TEST(RegionalOptimizer, ConcurrentCallsGiveTheSameResults) {
  const auto w = smallForest(5, 14);
  std::mt19937_64 rng(23);
  const auto edges = okr_test::harvestEdges(w, rng, 24);
  optimization::RegionalOptimizerOptions o;
  o.astar.max_time_s = 0.0;  // deterministic: the expansion budget only
  const RegionalOptimizer ro(w, dynamics::DynamicLimits{}, 50.0, o);
  std::vector<optimization::RegionalResult> serial, parallel(edges.size());
  for (const auto& e : edges) serial.push_back(ro.optimize(e.edge, e.collisions));
  auto work = [&](std::size_t begin) {
    for (std::size_t i = begin; i < edges.size(); i += 2) parallel[i] = ro.optimize(edges[i].edge, edges[i].collisions);
  };
  std::thread a(work, 0), b(work, 1);
  a.join();
  b.join();
  for (std::size_t i = 0; i < edges.size(); ++i) {
    ASSERT_EQ(serial[i].success, parallel[i].success);
    ASSERT_EQ(serial[i].iterations, parallel[i].iterations);
    for (std::size_t k = 0; k < serial[i].trajectory.size(); ++k)
      EXPECT_EQ(serial[i].trajectory.segments()[k].coeffs, parallel[i].trajectory.segments()[k].coeffs);
  }
}

}  // namespace
