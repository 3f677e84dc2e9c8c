// KinodynamicAstar: solutions on the seeded scenes checked by an oracle that shares no code with
// the planner (its own polynomial evaluation, its own sphere-vs-box / cylinder / sphere distances
// over the scene's obstacle list, dense sampling of the position and the derivative norms);
// honest statuses on an unreachable goal; the heuristic never above the true cost-to-go along
// the solution; determinism; OMPL conventions (parameters, progress properties, clear).
#include <gtest/gtest.h>

#include <ompl/base/PlannerData.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl/util/Exception.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <set>
#include <stdexcept>
#include <vector>

#include "../support/test_budget.h"
#include "ompl_kino_ro/adapters/kino_setup.h"
#include "ompl_kino_ro/adapters/time_jerk_objective.h"
#include "ompl_kino_ro/adapters/trajectory_path.h"
#include "ompl_kino_ro/planners/kinodynamic_astar.h"
#include "ompl_kino_ro/scenes/scene_generators.h"

namespace ob = ompl::base;
using namespace ompl_kino_ro;

namespace {

// --- the oracle ---------------------------------------------------------------------------------

// p_k(t) = Σ c_i t^i and its derivatives, straight from the coefficients.
Eigen::Vector3d derivativeAt(const core::PolySegment& s, int order, double t) {
  Eigen::Vector3d out = Eigen::Vector3d::Zero();
  for (int k = 0; k < 3; ++k) {
    double value = 0.0;
    for (int i = 5; i >= order; --i) {
      double falling = 1.0;  // i (i-1) ... (i-order+1)
      for (int m = 0; m < order; ++m) falling *= i - m;
      value = value * t + falling * s.coeffs(k, i);
    }
    out[k] = value;
  }
  return out;
}

// Distance from p to one obstacle's surface (0 inside).
double obstacleDistance(const collision::Obstacle& o, const Eigen::Vector3d& p) {
  switch (o.type) {
    case collision::Obstacle::Type::kBox: {
      const Eigen::Vector3d d = p - o.center;
      const double c = std::cos(-o.yaw), s = std::sin(-o.yaw);
      const Eigen::Vector3d local(c * d.x() - s * d.y(), s * d.x() + c * d.y(), d.z());
      const Eigen::Vector3d excess = (local.cwiseAbs() - 0.5 * o.size).cwiseMax(0.0);
      return excess.norm();
    }
    case collision::Obstacle::Type::kCylinder: {
      const double radial = std::max(0.0, std::hypot(p.x() - o.center.x(), p.y() - o.center.y()) - o.radius);
      const double axial = std::max(0.0, std::abs(p.z() - o.center.z()) - 0.5 * o.height);
      return std::hypot(radial, axial);
    }
    case collision::Obstacle::Type::kSphere:
      return std::max(0.0, (p - o.center).norm() - o.radius);
  }
  return 0.0;
}

// Obstacles bucketed by their bounding boxes (grown by the robot radius) into cubes of edge
// kBucket, so a point is tested only against the obstacles near it.
class SceneOracle {
 public:
  explicit SceneOracle(const scenes::Scene& scene, double radius) : scene_(scene), r_(radius) {
    for (std::size_t i = 0; i < scene.obstacles.size(); ++i) {
      const collision::Obstacle& o = scene.obstacles[i];
      const double extent = o.type == collision::Obstacle::Type::kBox        ? 0.5 * o.size.norm()
                            : o.type == collision::Obstacle::Type::kCylinder ? std::hypot(o.radius, 0.5 * o.height)
                                                                             : o.radius;
      const Eigen::Vector3i lo = bucketOf(o.center.array() - (extent + r_));
      const Eigen::Vector3i hi = bucketOf(o.center.array() + (extent + r_));
      for (int x = lo.x(); x <= hi.x(); ++x)
        for (int y = lo.y(); y <= hi.y(); ++y)
          for (int z = lo.z(); z <= hi.z(); ++z) buckets_[key(x, y, z)].push_back(i);
    }
  }

  bool free(const Eigen::Vector3d& p) const {
    const collision::Bounds& b = scene_.bounds;
    if ((p.array() < b.min.array() - 1e-9).any() || (p.array() > b.max.array() + 1e-9).any()) return false;
    const Eigen::Vector3i c = bucketOf(p);
    const auto it = buckets_.find(key(c.x(), c.y(), c.z()));
    if (it == buckets_.end()) return true;
    for (const std::size_t i : it->second)
      if (obstacleDistance(scene_.obstacles[i], p) < r_) return false;
    return true;
  }

 private:
  static constexpr double kBucket = 1.0;
  static Eigen::Vector3i bucketOf(const Eigen::Vector3d& p) { return (p / kBucket).array().floor().cast<int>(); }
  static long long key(int x, int y, int z) {
    return (static_cast<long long>(x + 4096) << 40) | (static_cast<long long>(y + 4096) << 20) | (z + 4096);
  }
  const scenes::Scene& scene_;
  double r_;
  std::map<long long, std::vector<std::size_t>> buckets_;
};

struct Verdict {
  bool free = true, continuous = true, ends = true;
  double max_v = 0, max_a = 0, max_j = 0;
};

// Dense samples (dt) of the exact trajectory: position free, derivative norms, joints and ends.
Verdict checkTrajectory(const core::PiecewiseTrajectory& t, const SceneOracle& oracle, const Eigen::Vector3d& start,
                        const Eigen::Vector3d& goal, double dt = 2e-3) {
  Verdict v;
  const auto& segs = t.segments();
  for (std::size_t i = 0; i < segs.size(); ++i) {
    const core::PolySegment& s = segs[i];
    const int n = std::max(1, static_cast<int>(std::ceil(s.duration / dt)));
    for (int k = 0; k <= n; ++k) {
      const double tl = s.duration * k / n;
      if (!oracle.free(derivativeAt(s, 0, tl))) v.free = false;
      v.max_v = std::max(v.max_v, derivativeAt(s, 1, tl).norm());
      v.max_a = std::max(v.max_a, derivativeAt(s, 2, tl).norm());
      v.max_j = std::max(v.max_j, derivativeAt(s, 3, tl).norm());
    }
    if (i + 1 < segs.size())
      for (int order = 0; order < 3; ++order)
        if ((derivativeAt(s, order, s.duration) - derivativeAt(segs[i + 1], order, 0.0)).norm() > 1e-6)
          v.continuous = false;
  }
  const core::PolySegment &first = segs.front(), &last = segs.back();
  v.ends = (derivativeAt(first, 0, 0.0) - start).norm() < 1e-6 && derivativeAt(first, 1, 0.0).norm() < 1e-6 &&
           derivativeAt(first, 2, 0.0).norm() < 1e-6 && (derivativeAt(last, 0, last.duration) - goal).norm() < 1e-6 &&
           derivativeAt(last, 1, last.duration).norm() < 1e-6 && derivativeAt(last, 2, last.duration).norm() < 1e-6;
  return v;
}

// --- helpers ------------------------------------------------------------------------------------

std::shared_ptr<planners::KinodynamicAstar> plannerFor(adapters::KinoSetup& ss) {
  auto p = std::make_shared<planners::KinodynamicAstar>(ss.getSpaceInformation());
  ss.setPlanner(p);
  return p;
}

// 20 x 10 x 3 m; a wall across x = 10: with a 1.2 m window (0.4 m thick), or sealed (2 m thick,
// so that the guidance's conservative grid, which keeps any cell that could hold a free point,
// sees it closed).
std::shared_ptr<collision::World> wallWorld(bool window) {
  collision::Bounds b;
  b.min = {0, -5, 0};
  b.max = {20, 5, 3};
  std::vector<collision::Obstacle> o;
  if (window) {
    o = {collision::Obstacle::box({10, -2.9, 1.5}, {0.4, 4.2, 3}),
         collision::Obstacle::box({10, 2.9, 1.5}, {0.4, 4.2, 3})};
  } else {
    o = {collision::Obstacle::box({10, 0, 1.5}, {2.0, 10.2, 3.2})};
  }
  return std::make_shared<collision::World>(b, o);
}

}  // namespace

// The oracle itself can fail: a straight flight through a wall collides, a fast one exceeds |v|,
// a rotated box and a cylinder are hit where their geometry says.
TEST(KinodynamicAstarOracle, DetectsCollisionsAndLimitViolations) {
  scenes::Scene scene;
  scene.bounds.min = {0, -5, 0};
  scene.bounds.max = {20, 5, 3};
  scene.robot_radius = 0.3;
  scene.obstacles = {collision::Obstacle::box({10, 0, 1.5}, {0.4, 10, 3}, 0.3),
                     collision::Obstacle::cylinder({4, 3, 1.5}, 0.5, 3)};
  const SceneOracle oracle(scene, scene.robot_radius);
  EXPECT_FALSE(oracle.free({10, 0, 1.5}));
  EXPECT_FALSE(oracle.free({4, 3.75, 1.5}));  // 0.25 from the cylinder
  EXPECT_TRUE(oracle.free({4, 3.85, 1.5}));   // 0.35
  EXPECT_FALSE(oracle.free({25, 0, 1.5}));    // out of bounds
  // The box is yawed by 0.3 rad: a point 4.9 m along its long side, rotated, is inside; the same
  // distance along the world's y axis is 1.2 m clear of it.
  EXPECT_FALSE(oracle.free({10 - 4.9 * std::sin(0.3), 4.9 * std::cos(0.3), 1.5}));
  EXPECT_TRUE(oracle.free({10, 4.9 * std::cos(0.3), 1.5}));
  core::PolySegment s;
  s.duration = 2.0;
  s.coeffs.col(0) = Eigen::Vector3d(2, 0, 1.5);
  s.coeffs.col(1) = Eigen::Vector3d(8, 0, 0);  // 8 m/s through the wall
  const Verdict v = checkTrajectory(core::PiecewiseTrajectory({s}), oracle, {2, 0, 1.5}, {18, 0, 1.5});
  EXPECT_FALSE(v.free);
  EXPECT_NEAR(v.max_v, 8.0, 1e-9);
  EXPECT_FALSE(v.ends);  // not at rest
}

// --- solutions on the seeded scenes -----------------------------------------------------------

// Short budgets: a greedier bound (w = 3) than the default; in the walls box the primitives
// reach the jerk limit (levels 0, ±7.5, ±15), the set that threads its thin walls (the default
// 5 m/s³ set does not within seconds: docs/planner.md). What is checked is the validity of what
// is returned, whatever the configuration.
struct SceneCase {
  const char* type;
  unsigned long seed;
  double primitive_jerk;
};

class OnSeededScenes : public ::testing::TestWithParam<SceneCase> {};

TEST_P(OnSeededScenes, ExactSolutionsPassTheIndependentOracle) {
  const SceneCase c = GetParam();
  const scenes::Scene scene = scenes::makeScene(c.type, c.seed);
  auto ss = adapters::makeSetup(scene);
  auto p = plannerFor(*ss);
  p->setHeuristicWeight(3.0);
  p->setInitialWeight(3.0);
  p->setPrimitiveJerk(c.primitive_jerk);
  const ob::PlannerStatus st = ss->solve(okr_test::budgetS(60.0));
  ASSERT_EQ(st, ob::PlannerStatus::EXACT_SOLUTION) << c.type << " seed " << c.seed;
  auto path = ss->trajectoryPath();
  ASSERT_TRUE(path);
  EXPECT_TRUE(p->statistics().validated);
  const SceneOracle oracle(scene, scene.robot_radius);
  const Verdict v = checkTrajectory(path->trajectory(), oracle, scene.start, scene.goal);
  EXPECT_TRUE(v.free) << "a sample collides";
  EXPECT_TRUE(v.continuous) << "p/v/a jump at a joint";
  EXPECT_TRUE(v.ends) << "does not start / end at rest at the scene's start / goal";
  const dynamics::DynamicLimits& l = ss->limits();
  EXPECT_LE(v.max_v, l.v_max * (1 + 1e-6));
  EXPECT_LE(v.max_a, l.a_max * (1 + 1e-6));
  EXPECT_LE(v.max_j, l.j_max * (1 + 1e-6));
  // The statistics and the published cost agree with the trajectory.
  EXPECT_NEAR(path->cost(ss->timeJerkObjective()).value(), dynamics::trajectoryCost(path->trajectory(), ss->rho()),
              1e-9 * path->cost(ss->timeJerkObjective()).value());
  EXPECT_GT(p->statistics().expansions, 0u);
}

INSTANTIATE_TEST_SUITE_P(KinodynamicAstar, OnSeededScenes,
                         ::testing::Values(SceneCase{"forest", 1, 5.0}, SceneCase{"cave", 1, 5.0},
                                           SceneCase{"corridor", 1, 5.0}, SceneCase{"walls", 1, 15.0}),
                         [](const ::testing::TestParamInfo<SceneCase>& i) { return std::string(i.param.type); });

// --- honest statuses ------------------------------------------------------------------------------

// A wall sealing the goal: the geodesic guidance proves the goal unreachable, so the open set
// runs empty at once; without guidance the search runs until the budget. Neither is exact, and
// both return within the budget (plus the time to build the answer).
TEST(KinodynamicAstar, UnreachableGoalGivesNoExactSolution) {
  for (const bool guidance : {true, false}) {
    auto ss = adapters::makeSetup(wallWorld(false), dynamics::KinoState::atRest({3, 0, 1.5}),
                                  dynamics::KinoState::atRest({17, 0, 1.5}));
    auto p = plannerFor(*ss);
    p->setGeodesicGuidance(guidance);
    const double budget = okr_test::budgetS(1.0);
    const auto t0 = std::chrono::steady_clock::now();
    const ob::PlannerStatus st = ss->solve(budget);
    const double took = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    EXPECT_NE(st, ob::PlannerStatus::EXACT_SOLUTION);
    EXPECT_FALSE(p->statistics().validated);
    EXPECT_LT(took, budget + okr_test::budgetS(1.0)) << "guidance " << guidance;
    if (guidance) {
      EXPECT_TRUE(p->statistics().exhausted);
      EXPECT_EQ(st, ob::PlannerStatus::ABORT);
    } else {
      EXPECT_TRUE(p->statistics().interrupted);
      // The chain to the node nearest the goal, reported as approximate, stays on the start side.
      ASSERT_EQ(st, ob::PlannerStatus::APPROXIMATE_SOLUTION);
      const auto& t = p->solutionTrajectory();
      ASSERT_FALSE(t.empty());
      EXPECT_LT(t.position(t.duration()).x(), 10.0);
      EXPECT_TRUE(ss->getProblemDefinition()->hasApproximateSolution());
    }
  }
}

// max_cpu_time ends the search like the termination condition (here long before the 60 s wall
// budget: without guidance the sealed goal keeps the search busy).
TEST(KinodynamicAstar, CpuTimeBoundEndsTheSearch) {
  auto ss = adapters::makeSetup(wallWorld(false), dynamics::KinoState::atRest({3, 0, 1.5}),
                                dynamics::KinoState::atRest({17, 0, 1.5}));
  auto p = plannerFor(*ss);
  p->setGeodesicGuidance(false);
  p->setMaxCpuTime(0.3);
  const ob::PlannerStatus st = ss->solve(okr_test::budgetS(60.0));
  EXPECT_NE(st, ob::PlannerStatus::EXACT_SOLUTION);
  EXPECT_TRUE(p->statistics().interrupted);
  EXPECT_FALSE(p->statistics().exhausted);
  EXPECT_GE(p->statistics().solve_cpu_time_s, 0.3);
  EXPECT_LT(p->statistics().solve_cpu_time_s, 10.0);
  EXPECT_LE(p->statistics().solve_cpu_time_s, p->statistics().solve_time_s + 1e-3);
}

// A first phase that expands fallback_expansions nodes without a solution restarts once with the
// greedier fallback bound; one that solves in time does not.
TEST(KinodynamicAstar, FruitlessFirstPhaseFallsBackOnce) {
  auto sealed = adapters::makeSetup(wallWorld(false), dynamics::KinoState::atRest({3, 0, 1.5}),
                                    dynamics::KinoState::atRest({17, 0, 1.5}));
  auto p = plannerFor(*sealed);
  p->setGeodesicGuidance(false);  // else the sealed goal is proven unreachable at once
  p->setFallbackExpansions(1000);
  p->setMaxCpuTime(0.5);
  EXPECT_NE(sealed->solve(okr_test::budgetS(60.0)), ob::PlannerStatus::EXACT_SOLUTION);
  EXPECT_TRUE(p->statistics().fell_back);
  EXPECT_EQ(p->statistics().phases, 2u);
  EXPECT_GE(p->statistics().expansions, 1000u);
  auto open = adapters::makeSetup(wallWorld(true), dynamics::KinoState::atRest({2, -3, 1.5}),
                                  dynamics::KinoState::atRest({18, 3, 1.5}));
  auto q = plannerFor(*open);
  ASSERT_EQ(open->solve(okr_test::budgetS(10.0)), ob::PlannerStatus::EXACT_SOLUTION);
  EXPECT_FALSE(q->statistics().fell_back);
  EXPECT_EQ(q->statistics().phases, 1u);
}

// --- the heuristic ---------------------------------------------------------------------------------

// Admissibility along the found path: at every joint of the solution (the primitive boundaries
// after merging, and the start of the goal edge) h is at most the cost of the rest of the
// solution, which is one feasible trajectory to the goal.
TEST(KinodynamicAstar, HeuristicNeverExceedsTheCostToGoAlongTheSolution) {
  auto ss = adapters::makeSetup(wallWorld(true), dynamics::KinoState::atRest({2, -3, 1.5}),
                                dynamics::KinoState::atRest({18, 3, 1.5}));
  auto p = plannerFor(*ss);
  ASSERT_EQ(ss->solve(okr_test::budgetS(10.0)), ob::PlannerStatus::EXACT_SOLUTION);
  const auto& segs = ss->trajectoryPath()->trajectory().segments();
  ASSERT_GE(segs.size(), 2u);
  double rest = 0.0;
  std::size_t checked = 0;
  for (std::size_t i = segs.size(); i-- > 0;) {
    rest += ss->rho() * segs[i].duration + 0.5 * segs[i].jerkIntegral();
    const dynamics::KinoState x = dynamics::stateAt(segs[i], 0.0);
    EXPECT_LE(p->heuristic(x), rest * (1 + 1e-9)) << "joint " << i;
    ++checked;
  }
  EXPECT_EQ(checked, segs.size());
  // The bound is never below the unconstrained optimal steer cost J* (here, over 17 m, J* itself:
  // its duration already exceeds the limit-aware minimum; the long-flight case is in
  // tests/dynamics/cost_lower_bound_test.cpp).
  const auto& obj = *ss->timeJerkObjective();
  const auto pdef = ss->getProblemDefinition();
  const double jstar = obj.motionCost(pdef->getStartState(0), pdef->getGoal()->as<ob::GoalState>()->getState()).value();
  EXPECT_GE(p->heuristic(ss->startState()), jstar * (1 - 1e-12));
}

// --- determinism and OMPL conventions ----------------------------------------------------------------

TEST(KinodynamicAstar, SameProblemSameTrajectoryAlsoAfterClear) {
  const scenes::Scene scene = scenes::makeScene("forest", 2);
  std::vector<core::PiecewiseTrajectory> runs;
  auto ss = adapters::makeSetup(scene);
  auto p = plannerFor(*ss);
  p->setHeuristicWeight(3.0);
  p->setInitialWeight(3.0);
  ASSERT_EQ(ss->solve(okr_test::budgetS(60.0)), ob::PlannerStatus::EXACT_SOLUTION);
  runs.push_back(ss->trajectoryPath()->trajectory());
  ss->clear();  // the planner's clear(): back to the constructed state
  EXPECT_EQ(p->getPlannerProgressProperties().at("expansions INTEGER")(), "0");
  EXPECT_DOUBLE_EQ(p->getHeuristicWeight(), 3.0);  // parameters survive clear()
  ASSERT_EQ(ss->solve(okr_test::budgetS(60.0)), ob::PlannerStatus::EXACT_SOLUTION);
  runs.push_back(ss->trajectoryPath()->trajectory());
  auto ss2 = adapters::makeSetup(scene);  // a fresh planner
  auto p2 = plannerFor(*ss2);
  p2->setHeuristicWeight(3.0);
  p2->setInitialWeight(3.0);
  ASSERT_EQ(ss2->solve(okr_test::budgetS(60.0)), ob::PlannerStatus::EXACT_SOLUTION);
  runs.push_back(ss2->trajectoryPath()->trajectory());
  for (std::size_t r = 1; r < runs.size(); ++r) {
    ASSERT_EQ(runs[r].size(), runs[0].size()) << "run " << r;
    for (std::size_t i = 0; i < runs[0].size(); ++i) {
      EXPECT_EQ(runs[r].segments()[i].duration, runs[0].segments()[i].duration);
      EXPECT_TRUE(runs[r].segments()[i].coeffs == runs[0].segments()[i].coeffs) << "run " << r << " segment " << i;
    }
  }
}

TEST(KinodynamicAstar, BadParametersAreRejected) {
  auto ss = adapters::makeSetup(wallWorld(true), dynamics::KinoState::atRest({2, -3, 1.5}),
                                dynamics::KinoState::atRest({18, 3, 1.5}));
  auto p = plannerFor(*ss);
  EXPECT_THROW(p->setJerkLevels(1), std::invalid_argument);
  EXPECT_THROW(p->setPrimitiveDuration(0.0), std::invalid_argument);
  EXPECT_THROW(p->setPositionCell(-1.0), std::invalid_argument);
  EXPECT_THROW(p->setHeuristicWeight(0.5), std::invalid_argument);
  EXPECT_THROW(p->setHeuristicWeight(std::nan("")), std::invalid_argument);
  EXPECT_THROW(p->setParameter("heuristic_weight", "1.5x"), std::invalid_argument);
  EXPECT_THROW(p->setParameter("no_such_parameter", "1"), std::invalid_argument);
  // OMPL's ParamSet turns the exception into `false`.
  EXPECT_FALSE(p->params().setParam("heuristic_weight", "0.9"));
  EXPECT_FALSE(p->params().setParam("no_such_parameter", "1"));
  EXPECT_DOUBLE_EQ(p->getHeuristicWeight(), planners::KinodynamicAstarOptions{}.bound.heuristic_weight);  // unchanged
  planners::KinodynamicAstarOptions o;
  o.primitives.duration_levels = 5;
  EXPECT_THROW(p->setOptions(o), std::invalid_argument);
  // A primitive set with nothing inside the jerk limit (2 levels of ±15 per axis: |j| = 26) is
  // refused by solve(), not run.
  p->setJerkLevels(2);
  p->setPrimitiveJerk(15.0);
  EXPECT_EQ(ss->solve(okr_test::budgetS(1.0)), ob::PlannerStatus::ABORT);
}

TEST(KinodynamicAstar, ParamsProgressPropertiesAndPlannerData) {
  auto ss = adapters::makeSetup(wallWorld(true), dynamics::KinoState::atRest({2, -3, 1.5}),
                                dynamics::KinoState::atRest({18, 3, 1.5}));
  auto p = plannerFor(*ss);
  for (const char* name : {"rho",
                           "v_max",
                           "a_max",
                           "j_max",
                           "jerk_levels",
                           "primitive_jerk",
                           "primitive_jerk_min",
                           "primitive_duration",
                           "duration_levels",
                           "position_cell",
                           "velocity_cell",
                           "cell_refinement_levels",
                           "heuristic_weight",
                           "initial_weight",
                           "limit_aware_heuristic",
                           "geodesic_guidance",
                           "geodesic_cell",
                           "goal_shot_distance",
                           "time_enlargement",
                           "max_nodes",
                           "max_cpu_time",
                           "fallback_weight",
                           "fallback_expansions"})
    EXPECT_TRUE(p->params().hasParam(name)) << name;
  EXPECT_TRUE(p->params().setParam("heuristic_weight", "1.25"));
  EXPECT_DOUBLE_EQ(p->getHeuristicWeight(), 1.25);
  const auto& props = p->getPlannerProgressProperties();
  for (const char* name : {"best cost REAL", "expansions INTEGER", "open size INTEGER"})
    ASSERT_TRUE(props.count(name)) << name;
  EXPECT_EQ(props.at("best cost REAL")(), "inf");
  ASSERT_EQ(ss->solve(okr_test::budgetS(10.0)), ob::PlannerStatus::EXACT_SOLUTION);
  EXPECT_NE(props.at("best cost REAL")(), "inf");
  EXPECT_NE(props.at("expansions INTEGER")(), "0");
  ob::PlannerData data(ss->getSpaceInformation());
  p->getPlannerData(data);
  EXPECT_EQ(data.numVertices(), p->statistics().nodes);
  EXPECT_EQ(data.numEdges(), data.numVertices() - 1);  // a tree over the expanded nodes
  p->clear();
  EXPECT_EQ(props.at("best cost REAL")(), "inf");
  EXPECT_EQ(props.at("open size INTEGER")(), "0");
  ob::PlannerData empty(ss->getSpaceInformation());
  p->getPlannerData(empty);
  EXPECT_EQ(empty.numVertices(), 0u);
}

// The parameter table drives the declared OMPL parameters (names and range suggestions) and
// every default lies inside its range.
TEST(KinodynamicAstar, DeclaredParametersAreTheTableRows) {
  auto ss = adapters::makeSetup(wallWorld(true), dynamics::KinoState::atRest({2, -3, 1.5}),
                                dynamics::KinoState::atRest({18, 3, 1.5}));
  auto p = plannerFor(*ss);
  const auto& table = planners::kinodynamicAstarParameters();
  std::vector<std::string> declared;
  p->params().getParamNames(declared);
  std::set<std::string> rows;
  for (const auto& row : table.parameters()) {
    rows.insert(row.name);
    ASSERT_TRUE(p->params().hasParam(row.name)) << row.name;
    EXPECT_EQ(p->params()[row.name].getRangeSuggestion(), row.range) << row.name;
    EXPECT_EQ(p->params()[row.name].getValue(), table.value(p->options(), row.name)) << row.name;
  }
  EXPECT_EQ(std::set<std::string>(declared.begin(), declared.end()), rows);
  EXPECT_EQ(rows.size(), table.parameters().size()) << "duplicate parameter names";
  EXPECT_NO_THROW(planners::KinodynamicAstarOptions{}.validate());
  // A setter reaches the nested member.
  p->setParameter("velocity_cell", "0.75");
  EXPECT_DOUBLE_EQ(p->options().closed_set.velocity_cell_mps, 0.75);
}

// A small primitive jerk (2.5 m/s³ per axis) is an option that caps the primitives only.
TEST(KinodynamicAstar, PrimitiveJerkCapIsAnOption) {
  auto ss = adapters::makeSetup(wallWorld(true), dynamics::KinoState::atRest({2, -3, 1.5}),
                                dynamics::KinoState::atRest({18, 3, 1.5}));
  auto p = plannerFor(*ss);
  EXPECT_NE(p->getPrimitiveJerk(), 2.5);
  p->setPrimitiveJerk(2.5);
  ASSERT_EQ(ss->solve(okr_test::budgetS(10.0)), ob::PlannerStatus::EXACT_SOLUTION);
  const auto& segs = ss->trajectoryPath()->trajectory().segments();
  // Every segment but the goal edge is a primitive: constant jerk within 2.5 per axis.
  for (std::size_t i = 0; i + 1 < segs.size(); ++i) {
    const Eigen::Vector3d j = segs[i].jerk(0.0);
    EXPECT_LE(j.cwiseAbs().maxCoeff(), 2.5 + 1e-12) << i;
    EXPECT_LT((segs[i].jerk(segs[i].duration) - j).norm(), 1e-9) << i;
  }
}
