// 02: plan around obstacles you define in code: a 0.3 m thick wall across the room with a 1.2 m
// square window, built as four boxes around the window. The planner must thread the window; the
// demo checks that the trajectory crosses the wall's plane inside the window. Exits 1 on failure.
#include <ompl/util/Console.h>
#include <cmath>
#include <cstdio>
#include <memory>
#include <vector>

#include "ompl_kino_ro/adapters/kino_setup.h"
#include "ompl_kino_ro/adapters/trajectory_path.h"
#include "ompl_kino_ro/collision/world.h"
#include "ompl_kino_ro/evaluation/trajectory_metrics.h"
#include "ompl_kino_ro/planners/kino_rrt_star.h"

int main() {
  using namespace ompl_kino_ro;
  using Eigen::Vector3d;
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);

  // A 10 x 12 x 4 m room; the wall is the plane y = 0, the window spans x in [-0.6, 0.6], z in [1.4, 2.6].
  const collision::Bounds bounds{Vector3d(-5, -6, 0), Vector3d(5, 6, 4)};
  const double t = 0.3;  // wall thickness (m)
  const std::vector<collision::Obstacle> wall = {
      collision::Obstacle::box({-2.8, 0, 2}, {4.4, t, 4}),   // left of the window
      collision::Obstacle::box({2.8, 0, 2}, {4.4, t, 4}),    // right of the window
      collision::Obstacle::box({0, 0, 0.7}, {1.2, t, 1.4}),  // below
      collision::Obstacle::box({0, 0, 3.3}, {1.2, t, 1.4}),  // above
  };
  collision::WorldOptions world_options;
  world_options.robot_radius = 0.25;  // m: the window leaves 0.35 m of slack on each side
  const auto world = std::make_shared<collision::World>(bounds, wall, world_options);

  const auto start = dynamics::KinoState::atRest(Vector3d(-3, -4, 1));
  const auto goal = dynamics::KinoState::atRest(Vector3d(3, 4, 1));
  auto ss = adapters::makeSetup(world, start, goal);
  if (const std::string error = ss->problemError(); !error.empty()) {
    std::printf("bad problem: %s\n", error.c_str());
    return 1;
  }
  ss->setPlanner(std::make_shared<planners::KinoRRTstar>(ss->getSpaceInformation()));
  if (!ss->solve(1.0) || !ss->haveExactSolutionPath()) {
    std::printf("no solution: %s\n", ss->getLastPlannerStatus().asString().c_str());
    return 1;
  }
  const core::PiecewiseTrajectory& traj = ss->trajectoryPath()->trajectory();

  // Where does the trajectory cross the wall's plane y = 0? Sample finely and report it.
  const double dt = 1e-3;  // s
  for (double time = 0.0; time + dt <= traj.duration(); time += dt) {
    const Vector3d a = traj.position(time), b = traj.position(time + dt);
    if (a.y() < 0.0 && b.y() >= 0.0) {
      const bool in_window = std::abs(a.x()) < 0.6 && a.z() > 1.4 && a.z() < 2.6;
      std::printf("crosses the wall at t = %.2f s, x = %.2f m, z = %.2f m: %s\n", time, a.x(), a.z(),
                  in_window ? "through the window" : "NOT in the window");
      const evaluation::TrajectoryMetrics m = evaluation::computeMetrics(traj, ss->rho(), world);
      std::printf("%.2f s, cost/rho %.3f, min clearance %.3f m\n", m.duration_s, m.cost_over_rho, m.min_clearance_m);
      return in_window ? 0 : 1;
    }
  }
  std::printf("the trajectory never crosses the wall\n");
  return 1;
}
