// OMPL's own control planners (RRT, SST, KPIECE1, EST, PDST) on our control setup, with our
// propagator and jerk-ball control sampler: on seeded built-in scenes with short budgets they return
// without crashing, and they are honest — an exact answer reaches the goal region and passes a check
// against the problem (a fresh World of the scene, the problem's limits), anything else is reported as
// approximate or no solution.
#include <gtest/gtest.h>

#include <ompl/control/PathControl.h>
#include <ompl/control/planners/est/EST.h>
#include <ompl/control/planners/kpiece/KPIECE1.h>
#include <ompl/control/planners/pdst/PDST.h>
#include <ompl/control/planners/rrt/RRT.h>
#include <ompl/control/planners/sst/SST.h>
#include <ompl/util/Console.h>
#include <functional>
#include <string>
#include <vector>

#include "../support/test_budget.h"
#include "ompl_kino_ro/adapters/kino_setup.h"
#include "ompl_kino_ro/adapters/time_jerk_objective.h"
#include "ompl_kino_ro/adapters/trajectory_path.h"
#include "ompl_kino_ro/evaluation/trajectory_validator.h"
#include "ompl_kino_ro/scenes/scene_generators.h"

namespace ompl_kino_ro {
namespace {
namespace ob = ompl::base;
namespace oc = ompl::control;

using Factory = std::function<ob::PlannerPtr(const oc::SpaceInformationPtr&)>;

std::vector<std::pair<std::string, Factory>> nativePlanners() {
  return {{"RRT", [](const oc::SpaceInformationPtr& si) { return std::make_shared<oc::RRT>(si); }},
          {"SST", [](const oc::SpaceInformationPtr& si) { return std::make_shared<oc::SST>(si); }},
          {"KPIECE1", [](const oc::SpaceInformationPtr& si) { return std::make_shared<oc::KPIECE1>(si); }},
          {"EST", [](const oc::SpaceInformationPtr& si) { return std::make_shared<oc::EST>(si); }},
          {"PDST", [](const oc::SpaceInformationPtr& si) { return std::make_shared<oc::PDST>(si); }}};
}

class NativePlanners : public ::testing::TestWithParam<std::string> {};

TEST_P(NativePlanners, ReturnHonestAnswersOnEveryPlannerAndSceneWithShortBudgets) {
  ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
  const scenes::Scene scene = scenes::makeScene(GetParam(), 3);
  const std::shared_ptr<const collision::World> world = scenes::buildWorld(scene);
  std::shared_ptr<const collision::World> fresh_world;  // for the check, built only if needed
  for (const auto& [name, make] : nativePlanners()) {
    SCOPED_TRACE(name + " in " + GetParam());
    auto ss =
        adapters::makeSetup(world, dynamics::KinoState::atRest(scene.start), dynamics::KinoState::atRest(scene.goal));
    ASSERT_EQ(ss->problemError(), "");
    ss->setPlanner(make(ss->getSpaceInformation()));
    const ob::PlannerStatus status = ss->solve(okr_test::budgetS(0.3));
    // Each planner ends in one of these; a crash or an exception would end the test.
    EXPECT_TRUE(status == ob::PlannerStatus::EXACT_SOLUTION || status == ob::PlannerStatus::APPROXIMATE_SOLUTION ||
                status == ob::PlannerStatus::TIMEOUT)
        << status.asString();
    // The objective stays ours: SST installs a path-length objective only into a problem without one.
    EXPECT_EQ(ss->getProblemDefinition()->getOptimizationObjective().get(),
              static_cast<const ob::OptimizationObjective*>(ss->timeJerkObjective().get()));
    if (status != ob::PlannerStatus::EXACT_SOLUTION) continue;
    const auto* path = dynamic_cast<const oc::PathControl*>(ss->getProblemDefinition()->getSolutionPath().get());
    ASSERT_NE(path, nullptr);
    const core::PiecewiseTrajectory traj = adapters::toTrajectory(*path);
    if (!fresh_world) fresh_world = scenes::buildWorld(scene);
    const evaluation::TrajectoryValidator check(fresh_world, dynamics::DynamicLimits{});
    const evaluation::ValidationReport report = check.validate(traj);
    EXPECT_TRUE(report.valid) << report.message;
    EXPECT_LE((traj.position(traj.duration()) - scene.goal).norm(), 0.1);
  }
}

// With a goal region a random-jerk search can hit (goal threshold 1.5 in the state metric, goal 1 m
// away in free space), the native planners find exact answers, and those pass the check: the jerk-ball
// controls and the exact propagation keep every limit.
TEST(NativePlanners, ExactAnswersInAReachableGoalRegionPassTheCheck) {
  ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
  const collision::Bounds bounds{Eigen::Vector3d(-3, -3, 0), Eigen::Vector3d(3, 3, 3)};
  auto world = std::make_shared<collision::World>(bounds, std::vector<collision::Obstacle>{});
  adapters::SetupOptions options;
  options.goal_threshold = 1.5;
  int exact = 0;
  for (const auto& [name, make] : nativePlanners()) {
    SCOPED_TRACE(name);
    auto ss = adapters::makeSetup(world, dynamics::KinoState::atRest({0, 0, 1.5}),
                                  dynamics::KinoState::atRest({1, 0, 1.5}), options);
    ss->setPlanner(make(ss->getSpaceInformation()));
    if (ss->solve(okr_test::budgetS(0.5)) != ob::PlannerStatus::EXACT_SOLUTION) continue;
    ++exact;
    const auto* path = dynamic_cast<const oc::PathControl*>(ss->getProblemDefinition()->getSolutionPath().get());
    ASSERT_NE(path, nullptr);
    const core::PiecewiseTrajectory traj = adapters::toTrajectory(*path);
    const evaluation::ValidationReport report =
        evaluation::TrajectoryValidator(std::make_shared<collision::World>(bounds, std::vector<collision::Obstacle>{}),
                                        dynamics::DynamicLimits{})
            .validate(traj);
    EXPECT_TRUE(report.valid) << report.message;
    EXPECT_LE(report.maxima.max_jerk, 15.0 + 1e-9);
  }
  EXPECT_GE(exact, 3) << "most native planners reach a 1 m goal region in 0.5 s";
}

INSTANTIATE_TEST_SUITE_P(Scenes, NativePlanners, ::testing::Values("forest", "cave", "corridor", "walls"));

}  // namespace
}  // namespace ompl_kino_ro
