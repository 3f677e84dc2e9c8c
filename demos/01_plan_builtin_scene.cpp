// 01: plan in a built-in scene. The usage sample of adapters/kino_setup.h, compiled and run as
// written there, then the back-end refiner on the result (any optimization::TrajectoryRefiner,
// by name). Exits 1 if the plan fails.
#include <ompl/util/Console.h>
#include <cstdio>

#include "ompl_kino_ro/adapters/kino_setup.h"
#include "ompl_kino_ro/adapters/trajectory_path.h"
#include "ompl_kino_ro/optimization/trajectory_refiner.h"
#include "ompl_kino_ro/planners/kino_rrt_star.h"
#include "ompl_kino_ro/scenes/scene_generators.h"

int main() {
  using namespace ompl_kino_ro;
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  // --- the sample of kino_setup.h ---
  auto ss = adapters::makeSetup(scenes::makeScene("forest", 1));  // start/goal at rest from the scene
  ss->setPlanner(std::make_shared<planners::KinoRRTstar>(ss->getSpaceInformation()));
  if (ss->solve(1.0)) {
    const auto path = ss->trajectoryPath();  // the exact trajectory behind the PathControl
    // --- end of the sample ---
    if (!path || !ss->haveExactSolutionPath()) return 1;
    std::printf("kRRT*: %zu segments, %.2f s, cost/rho %.3f\n", path->segments().size(), path->trajectory().duration(),
                dynamics::trajectoryCost(path->trajectory(), ss->rho()) / ss->rho());
    const auto refiner = optimization::makeRefiner("proposed", ss->world(), ss->limits(), ss->rho());
    const optimization::RefineResult r = refiner->refine(path->trajectory());
    std::printf("%s refiner: %s in %d QP solves; cost/rho %.3f -> %.3f\n", refiner->name().c_str(),
                optimization::toString(r.status), r.iterations,
                dynamics::trajectoryCost(path->trajectory(), ss->rho()) / ss->rho(),
                dynamics::trajectoryCost(r.trajectory, ss->rho()) / ss->rho());
    return 0;
  }
  std::printf("no solution: %s\n", ss->getLastPlannerStatus().asString().c_str());
  return 1;
}
