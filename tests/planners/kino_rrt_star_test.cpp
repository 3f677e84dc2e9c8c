// KinoRRTstar: solutions that pass the independent check, honest statuses, OMPL conventions
// (params, progress properties, planner data, clear), goal regions, and a consistent tree.
#include <gtest/gtest.h>

#include <ompl/base/PlannerData.h>
#include <ompl/base/goals/GoalRegion.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl/base/goals/GoalStates.h>

#include "../adapters/adapters_test_util.h"
#include "../support/test_budget.h"
#include "ompl_kino_ro/adapters/kino_setup.h"
#include "ompl_kino_ro/adapters/time_jerk_objective.h"
#include "ompl_kino_ro/adapters/trajectory_path.h"
#include "ompl_kino_ro/dynamics/derivative_limits.h"
#include "ompl_kino_ro/evaluation/trajectory_validator.h"
#include "ompl_kino_ro/planners/kino_rrt_star.h"
#include "ompl_kino_ro/scenes/scene_generators.h"

namespace ob = ompl::base;
using namespace ompl_kino_ro;

namespace {

std::shared_ptr<planners::KinoRRTstar> plannerFor(adapters::KinoSetup& ss, bool ro, unsigned long seed) {
  auto p = std::make_shared<planners::KinoRRTstar>(ss.getSpaceInformation());
  p->setRegionalOptimization(ro);
  p->setSeed(seed);
  ss.setPlanner(p);
  return p;
}

// A 20 m wide slab wall at x = 10 with a narrow window (1.2 m x 1.2 m) off the straight line.
std::shared_ptr<collision::World> windowWorld() {
  collision::Bounds b;
  b.min = {0, -5, 0};
  b.max = {20, 5, 3};
  std::vector<collision::Obstacle> o = {
      collision::Obstacle::box({10, -2.2, 1.5}, {0.4, 5.6, 3}),    // y in [-5, 0.6]
      collision::Obstacle::box({10, 3.9, 1.5}, {0.4, 2.2, 3}),     // y in [2.8, 5]
      collision::Obstacle::box({10, 1.7, 0.45}, {0.4, 2.2, 0.9}),  // below the window
      collision::Obstacle::box({10, 1.7, 2.55}, {0.4, 2.2, 0.9}),  // above the window
  };
  return std::make_shared<collision::World>(b, o);
}

}  // namespace

TEST(KinoRRTstar, DirectShotInAnEmptyWorld) {
  auto ss = adapters::makeSetup(okr_test::emptyWorld(), dynamics::KinoState::atRest({2, 0, 1}),
                                dynamics::KinoState::atRest({12, 1, 2}));
  auto p = plannerFor(*ss, true, 1);
  ASSERT_EQ(ss->solve(okr_test::budgetS(0.2)), ob::PlannerStatus::EXACT_SOLUTION);
  auto path = ss->trajectoryPath();
  ASSERT_TRUE(path);
  EXPECT_TRUE(path->check());
  EXPECT_EQ(path->segments().size(), 1u);
  EXPECT_TRUE(p->statistics().validated);
  EXPECT_GE(p->statistics().first_solution_time_s, 0.0);
  // The direct steer is the global optimum: J equals J* of start -> goal.
  const double J = dynamics::trajectoryCost(path->trajectory(), 50.0);
  EXPECT_NEAR(J,
              ss->timeJerkObjective()
                  ->motionCost(ss->getProblemDefinition()->getStartState(0),
                               ss->getProblemDefinition()->getGoal()->as<ob::GoalState>()->getState())
                  .value(),
              1e-6 * J);
}

class ThroughAWindow : public ::testing::TestWithParam<bool> {};

TEST_P(ThroughAWindow, ExactSolutionsPassTheIndependentCheck) {
  const bool ro = GetParam();
  auto world = windowWorld();
  int solved = 0;
  for (unsigned long seed = 1; seed <= 3; ++seed) {
    auto ss = adapters::makeSetup(world, dynamics::KinoState::atRest({2, -2, 1.5}),
                                  dynamics::KinoState::atRest({18, -2, 1.5}));
    auto p = plannerFor(*ss, ro, seed);
    const ob::PlannerStatus st = ss->solve(okr_test::budgetS(0.5));
    if (st != ob::PlannerStatus::EXACT_SOLUTION) {
      EXPECT_EQ(st, ob::PlannerStatus::APPROXIMATE_SOLUTION);
      continue;
    }
    ++solved;
    auto path = ss->trajectoryPath();
    ASSERT_TRUE(path);
    EXPECT_TRUE(path->check());
    const evaluation::TrajectoryValidator v(world, ss->limits());
    const auto report = v.validate(path->trajectory(), ss->startState(), ss->goalState());
    EXPECT_TRUE(report.valid) << report.message;
    EXPECT_TRUE(p->statistics().validated);
    // Anytime: the returned cost is no worse than the first solution's.
    EXPECT_LE(dynamics::trajectoryCost(path->trajectory(), 50.0), p->statistics().first_solution_cost * (1 + 1e-9));
    EXPECT_GT(p->statistics().steerCallsPerSample(), 0.0);
  }
  EXPECT_GE(solved, 2) << (ro ? "RO on" : "RO off");
}

INSTANTIATE_TEST_SUITE_P(RoOnOff, ThroughAWindow, ::testing::Values(true, false));

TEST(KinoRRTstar, TreeCostsStayConsistentAfterRewiring) {
  auto ss = adapters::makeSetup(windowWorld(), dynamics::KinoState::atRest({2, -2, 1.5}),
                                dynamics::KinoState::atRest({18, -2, 1.5}));
  auto p = plannerFor(*ss, true, 7);
  ss->solve(okr_test::budgetS(0.3));
  ob::PlannerData data(ss->getSpaceInformation());
  p->getPlannerData(data);
  ASSERT_GT(data.numVertices(), 10u);
  EXPECT_EQ(data.numEdges(), data.numVertices() - data.numStartVertices());
  // Every node's cost = its parent's cost + the edge's J, and each edge joins the two states.
  EXPECT_TRUE(p->treeIsConsistent()) << "costs or edges out of sync";
}

TEST(KinoRRTstar, ParamsAndProgressPropertiesFollowOmplConventions) {
  auto ss = adapters::makeSetup(okr_test::emptyWorld(), dynamics::KinoState::atRest({2, 0, 1}),
                                dynamics::KinoState::atRest({12, 1, 2}));
  auto p = plannerFor(*ss, true, 1);
  for (const char* name : {"rho", "v_max", "a_max", "j_max", "regional_optimization", "ro_pieces", "near_cost_bound",
                           "max_near_candidates", "refine", "seed", "uniform_fraction", "guide_cell_size"})
    EXPECT_TRUE(p->params().hasParam(name)) << name;
  EXPECT_TRUE(p->params().setParam("regional_optimization", "0"));
  EXPECT_FALSE(p->getRegionalOptimization());
  EXPECT_TRUE(p->params().setParam("near_cost_bound", "1.5"));
  EXPECT_DOUBLE_EQ(p->getNearCostBound(), 1.5);
  const auto& props = p->getPlannerProgressProperties();
  for (const char* name :
       {"best cost REAL", "iterations INTEGER", "tree size INTEGER", "ro calls INTEGER", "ro successes INTEGER"})
    ASSERT_TRUE(props.count(name)) << name;
  for (const auto& [name, fn] : props) {
    for (char c : name)
      EXPECT_TRUE((c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == ' ' || (c >= 'A' && c <= 'Z'));
  }
  const auto spec = p->getSpecs();
  EXPECT_TRUE(spec.approximateSolutions && spec.optimizingPaths && spec.directed);
  ss->solve(okr_test::budgetS(0.1));
  EXPECT_NE(props.at("best cost REAL")(), "inf");
  p->clear();
  EXPECT_EQ(props.at("tree size INTEGER")(), "0");
  EXPECT_EQ(props.at("iterations INTEGER")(), "0");
  ob::PlannerData data(ss->getSpaceInformation());
  p->getPlannerData(data);
  EXPECT_EQ(data.numVertices(), 0u);
}

TEST(KinoRRTstar, HonestStatusesForInvalidProblems) {
  auto world = windowWorld();
  {
    auto ss = adapters::makeSetup(world, dynamics::KinoState::atRest({10, -3, 1.5}),  // inside the wall
                                  dynamics::KinoState::atRest({18, -2, 1.5}));
    plannerFor(*ss, true, 1);
    EXPECT_EQ(ss->solve(okr_test::budgetS(0.1)), ob::PlannerStatus::INVALID_START);
  }
  {
    auto ss = adapters::makeSetup(world, dynamics::KinoState::atRest({2, -2, 1.5}),
                                  dynamics::KinoState::atRest({10, -3, 1.5}));
    plannerFor(*ss, true, 1);
    EXPECT_EQ(ss->solve(okr_test::budgetS(0.1)), ob::PlannerStatus::INVALID_GOAL);
  }
  {
    // A goal region that cannot be sampled: not a full goal state.
    struct XGoal : ob::GoalRegion {
      using ob::GoalRegion::GoalRegion;
      double distanceGoal(const ob::State* s) const override {
        return std::abs(s->as<ob::RealVectorStateSpace::StateType>()->values[0] - 18.0);
      }
    };
    auto ss = adapters::makeSetup(world, dynamics::KinoState::atRest({2, -2, 1.5}),
                                  dynamics::KinoState::atRest({18, -2, 1.5}));
    ss->setGoal(std::make_shared<XGoal>(ss->getSpaceInformation()));
    plannerFor(*ss, true, 1);
    EXPECT_EQ(ss->solve(okr_test::budgetS(0.1)), ob::PlannerStatus::UNRECOGNIZED_GOAL_TYPE);
  }
}

TEST(KinoRRTstar, SampleableGoalRegionsAreAccepted) {
  auto ss = adapters::makeSetup(okr_test::emptyWorld(), dynamics::KinoState::atRest({2, 0, 1}),
                                dynamics::KinoState::atRest({12, 1, 2}));
  auto goals = std::make_shared<ob::GoalStates>(ss->getSpaceInformation());
  ob::ScopedState<> g1(ss->getStateSpace()), g2(ss->getStateSpace());
  adapters::fromKinoState(dynamics::KinoState::atRest({15, 3, 2}), g1.get());
  adapters::fromKinoState(dynamics::KinoState::atRest({6, -1, 1}), g2.get());  // the nearer one
  goals->addState(g1);
  goals->addState(g2);
  ss->setGoal(goals);
  auto p = plannerFor(*ss, false, 3);
  ASSERT_EQ(ss->solve(okr_test::budgetS(0.2)), ob::PlannerStatus::EXACT_SOLUTION);
  const auto& t = ss->trajectoryPath()->trajectory();
  EXPECT_LT((t.position(t.duration()) - Eigen::Vector3d(6, -1, 1)).norm(), 1e-6);
}

// A successful RO edge enters the tree as one node per junction (docs/reference.md §7.7): the tree stays
// consistent (costs and joined states) with the junction nodes on, and RO did succeed (forest:
// ~10 RO successes per 0.5 s).
TEST(KinoRRTstar, RegionalEdgesEnterTheTreeAsJunctionNodes) {
  const scenes::Scene scene = scenes::makeScene("forest", 3);
  auto ss = adapters::makeSetup(scene);
  auto p = plannerFor(*ss, true, 3);
  ASSERT_TRUE(p->params().setParam("ro_junction_nodes", "1"));
  ASSERT_TRUE(p->params().setParam("ro_time_fraction", "1"));
  ss->solve(okr_test::budgetS(0.5));
  EXPECT_GT(p->statistics().ro_successes, 0u) << "no RO success: the junction-node path was not exercised";
  EXPECT_TRUE(p->treeIsConsistent());
}

// OMPL's intermediate-solution callback (the planner declares canReportIntermediateSolutions):
// one report per published improvement, root -> goal states, strictly decreasing costs.
TEST(KinoRRTstar, ReportsIntermediateSolutionsThroughOmplsCallback) {
  auto ss = adapters::makeSetup(scenes::makeScene("forest", 2));
  auto p = plannerFor(*ss, true, 2);
  std::vector<double> costs;
  bool ends_ok = true;
  const auto pdef = ss->getProblemDefinition();
  pdef->setIntermediateSolutionCallback(
      [&](const ob::Planner* planner, const std::vector<const ob::State*>& states, const ob::Cost cost) {
        ends_ok = ends_ok && planner == p.get() && states.size() >= 2 &&
                  ss->getStateSpace()->distance(states.front(), pdef->getStartState(0)) < 1e-9 &&
                  pdef->getGoal()->isSatisfied(states.back());
        costs.push_back(cost.value());
      });
  ASSERT_EQ(ss->solve(okr_test::budgetS(0.5)), ob::PlannerStatus::EXACT_SOLUTION);
  ASSERT_FALSE(costs.empty());
  EXPECT_TRUE(ends_ok);
  EXPECT_EQ(costs.size(), p->statistics().improvements);
  for (std::size_t k = 1; k < costs.size(); ++k) EXPECT_LT(costs[k], costs[k - 1]);
  EXPECT_NEAR(costs.front(), p->statistics().first_solution_cost, 1e-9 * costs.front());
}
