// The geometric pipeline (OMPL's geometric RRT*/Informed RRT*/BIT* on positions, a feasible spline
// through the waypoints, our refiner, the independent check) on seeded built-in scenes with short
// budgets: an exact answer starts and ends at the problem's states and passes a check against the
// problem built here (a fresh World of the scene, the problem's limits); failures are not exact.
#include <gtest/gtest.h>

#include <ompl/util/Console.h>
#include <iostream>

#include "../../src/planners/waypoint_spline.h"
#include "../support/test_budget.h"
#include "ompl_kino_ro/adapters/kino_setup.h"
#include "ompl_kino_ro/adapters/trajectory_path.h"
#include "ompl_kino_ro/evaluation/trajectory_validator.h"
#include "ompl_kino_ro/planners/geometric_pipeline.h"
#include "ompl_kino_ro/scenes/scene_generators.h"

namespace ompl_kino_ro::planners {
namespace {
namespace ob = ompl::base;

TEST(GeometricPipeline, ExactAnswersPassTheCheckAgainstTheProblemOnEveryScene) {
  ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
  int exact = 0, runs = 0;
  for (const std::string scene_name : {"forest", "cave", "corridor", "walls"}) {
    const scenes::Scene scene = scenes::makeScene(scene_name, 2);
    const auto world = scenes::buildWorld(scene);
    const auto fresh_world = scenes::buildWorld(scene);  // the check's own World
    for (const std::string& name : GeometricPipeline::geometricPlannerNames()) {
      ++runs;
      SCOPED_TRACE(name + " in " + scene_name);
      auto ss =
          adapters::makeSetup(world, dynamics::KinoState::atRest(scene.start), dynamics::KinoState::atRest(scene.goal));
      auto planner = std::make_shared<GeometricPipeline>(ss->getSpaceInformation(), name);
      planner->params().setParam("geometric_time", "1.0");
      ss->setPlanner(planner);
      const ob::PlannerStatus status = ss->solve(okr_test::budgetS(3.0));
      ob::PlannerData data(ss->getSpaceInformation());
      planner->getPlannerData(data);
      if (status != ob::PlannerStatus::EXACT_SOLUTION) {
        EXPECT_FALSE(ss->haveExactSolutionPath());
        EXPECT_NE(data.properties["stage TEXT"], "done");
        std::cout << name << " in " << scene_name << ": " << status.asString() << ", stopped at "
                  << data.properties["stage TEXT"] << "\n";
        continue;
      }
      ++exact;
      const core::PiecewiseTrajectory& t = ss->trajectoryPath()->trajectory();
      const evaluation::ValidationReport report =
          evaluation::TrajectoryValidator(fresh_world, dynamics::DynamicLimits{})
              .validate(t, dynamics::KinoState::atRest(scene.start), dynamics::KinoState::atRest(scene.goal));
      EXPECT_TRUE(report.valid) << report.message;
      EXPECT_EQ(data.properties["independent check BOOLEAN"], "1");
      EXPECT_GT(std::stod(data.properties["geometric path length REAL"]), (scene.goal - scene.start).norm() - 1e-6);
    }
  }
  // Forest, cave and walls leave room for the 1 s geometric phase; the corridor's 0.75 m gaps often do not.
  EXPECT_GE(exact, runs / 3) << exact << " exact of " << runs;
}

TEST(WaypointSpline, ThroughAnLShapedPathWithinTheLimitsAndFree) {
  const collision::Bounds b{Eigen::Vector3d(-1, -1, 0), Eigen::Vector3d(11, 11, 3)};
  // A block in the inner corner of the L: the straight start-goal line crosses it.
  auto world = std::make_shared<collision::World>(
      b, std::vector<collision::Obstacle>{collision::Obstacle::box({6, 4, 1.5}, {8, 6, 3})});
  const std::vector<Eigen::Vector3d> path = {{0, 0, 1.5}, {0, 9, 1.5}, {10, 9, 1.5}};
  WaypointSplineOptions o;
  const auto r = splineThroughWaypoints(path, dynamics::KinoState::atRest(path.front()),
                                        dynamics::KinoState::atRest(path.back()), world, o);
  ASSERT_TRUE(r.trajectory.has_value());
  const evaluation::ValidationReport report =
      evaluation::TrajectoryValidator(world, o.limits)
          .validate(*r.trajectory, dynamics::KinoState::atRest(path.front()), dynamics::KinoState::atRest(path.back()));
  EXPECT_TRUE(report.valid) << report.message;
}

TEST(WaypointSpline, FailsHonestlyWhenTheWaypointsCrossAnObstacle) {
  const collision::Bounds b{Eigen::Vector3d(-1, -1, 0), Eigen::Vector3d(11, 3, 3)};
  auto world = std::make_shared<collision::World>(
      b, std::vector<collision::Obstacle>{collision::Obstacle::box({5, 1, 1.5}, {1, 4, 3})});  // a full wall
  const std::vector<Eigen::Vector3d> path = {{0, 1, 1.5}, {10, 1, 1.5}};
  const auto r = splineThroughWaypoints(path, dynamics::KinoState::atRest(path.front()),
                                        dynamics::KinoState::atRest(path.back()), world, WaypointSplineOptions{});
  EXPECT_FALSE(r.trajectory.has_value());
}

}  // namespace
}  // namespace ompl_kino_ro::planners
