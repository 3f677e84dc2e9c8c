// 02: plan with kRRT* + regional optimization through OMPL's own API, in ten lines:
// a scene, the setup factory (state space, propagator, validity checker, objective, start, goal),
// the planner, solve(), and the exact trajectory of the solution.
#include <ompl/util/Console.h>
#include <cstdio>

#include "ompl_kino_ro/adapters/kino_setup.h"
#include "ompl_kino_ro/adapters/trajectory_path.h"
#include "ompl_kino_ro/planners/kino_rrt_star.h"
#include "ompl_kino_ro/scenes/scene_generators.h"

int main() {
  using namespace ompl_kino_ro;
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  auto ss = adapters::makeSetup(scenes::makeScene("forest", 1));  // a ready control::SimpleSetup
  auto planner = std::make_shared<planners::KinoRRTstar>(ss->getSpaceInformation());
  planner->params().setParam("regional_optimization", "1");  // OMPL parameters, as Benchmark sets them
  ss->setPlanner(planner);
  const ompl::base::PlannerStatus status = ss->solve(1.0);  // anytime: improves until 1 s
  std::printf("status: %s\n", status.asString().c_str());
  if (status != ompl::base::PlannerStatus::EXACT_SOLUTION) return 0;  // an honest answer, not a crash
  const auto path = ss->trajectoryPath();                             // an ompl::control::PathControl ...
  std::printf("PathControl check: %s, %zu steps of %.2f s\n", path->check() ? "ok" : "FAILED", path->getControlCount(),
              ss->getSpaceInformation()->getPropagationStepSize());
  std::printf("exact trajectory: %zu segments, %.2f s, cost/rho %.3f, first solution after %.1f ms\n",
              path->segments().size(), path->trajectory().duration(),
              path->cost(ss->getProblemDefinition()->getOptimizationObjective()).value() / ss->rho(),
              1e3 * planner->statistics().first_solution_time_s);  // ... with the exact quintics
  return path->check() ? 0 : 1;
}
