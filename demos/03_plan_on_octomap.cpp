// 03: plan on an OctoMap file. Usage: demo_03_plan_on_octomap [MAP.bt|MAP.ot [sx sy sz gx gy gz]].
// Without arguments it plans along the corridor of geb079.bt, the real indoor map (a 39 x 15 m office
// floor at 8 cm) that Debian's liboctomap-dev ships with its examples. The map's occupied voxels are
// merged into boxes; its extent is the planning bounds. Exits 1 if the plan fails.
#include <ompl/util/Console.h>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "ompl_kino_ro/adapters/kino_setup.h"
#include "ompl_kino_ro/adapters/trajectory_path.h"
#include "ompl_kino_ro/evaluation/trajectory_metrics.h"
#include "ompl_kino_ro/planners/kino_rrt_star.h"
#include "ompl_kino_ro/scenes/scene_io.h"

int main(int argc, char** argv) {
  using namespace ompl_kino_ro;
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  const std::string map = argc > 1 ? argv[1] : "/usr/share/doc/liboctomap-dev/examples/data/geb079.bt";
  Eigen::Vector3d start(-5.5, 0.0, 1.2), goal(27.0, 0.0, 1.2);  // the two ends of geb079's corridor (m)
  if (argc == 8) {
    start = {std::atof(argv[2]), std::atof(argv[3]), std::atof(argv[4])};
    goal = {std::atof(argv[5]), std::atof(argv[6]), std::atof(argv[7])};
  } else if (argc != 1 && argc != 2) {
    std::fprintf(stderr, "usage: %s [MAP.bt|MAP.ot [sx sy sz gx gy gz]]\n", argv[0]);
    return 2;
  }

  scenes::Scene scene;
  try {
    scene = scenes::loadOctomap(map);  // throws with the file name and the problem
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  }
  std::printf("%s: %zu boxes, bounds [%.2f %.2f %.2f] - [%.2f %.2f %.2f] m, resolution %.3f m\n", map.c_str(),
              scene.obstacles.size(), scene.bounds.min.x(), scene.bounds.min.y(), scene.bounds.min.z(),
              scene.bounds.max.x(), scene.bounds.max.y(), scene.bounds.max.z(), scene.resolution);

  auto ss = adapters::makeSetup(scene, dynamics::KinoState::atRest(start), dynamics::KinoState::atRest(goal));
  if (const std::string error = ss->problemError(); !error.empty()) {
    std::fprintf(stderr, "bad problem: %s\n", error.c_str());
    return 2;
  }
  ss->setPlanner(std::make_shared<planners::KinoRRTstar>(ss->getSpaceInformation()));
  if (!ss->solve(2.0) || !ss->haveExactSolutionPath()) {
    std::printf("no solution: %s\n", ss->getLastPlannerStatus().asString().c_str());
    return 1;
  }
  const auto m = evaluation::computeMetrics(ss->trajectoryPath()->trajectory(), ss->rho(), ss->world());
  std::printf("trajectory: %.2f s, %.1f m, cost/rho %.3f, max speed %.2f m/s, min clearance %.3f m\n", m.duration_s,
              m.length_m, m.cost_over_rho, m.max_speed, m.min_clearance_m);
  return 0;
}
