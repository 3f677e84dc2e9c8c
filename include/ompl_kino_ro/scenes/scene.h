#pragma once
// A scene: bounds, obstacles, robot radius, resolution, default start and goal, and the seed and
// parameters that generated it (the scene JSON of docs/scene-format.md).

#include <map>
#include <memory>
#include <string>

#include "ompl_kino_ro/collision/world.h"

namespace ompl_kino_ro::scenes {

struct Scene {
  std::string name;  ///< "forest", "cave", "corridor", "walls", or the file name
  collision::Bounds bounds;
  double resolution = 0.1;    ///< m
  double robot_radius = 0.3;  ///< m
  Eigen::Vector3d start = Eigen::Vector3d::Zero();
  Eigen::Vector3d goal = Eigen::Vector3d::Zero();
  bool has_start_goal = false;  ///< false for a loaded map without start/goal
  unsigned long seed = 1;
  std::string generator;                     ///< generator name ("forest", ..., "file")
  std::map<std::string, double> parameters;  ///< generator parameters (sizes, counts, gap width, ...)
  std::vector<collision::Obstacle> obstacles;
};

/// The World of a scene (FCL geometry plus fast grid). Throws std::invalid_argument on an
/// invalid scene (see validateScene).
std::shared_ptr<collision::World> buildWorld(const Scene& scene);

/// Throws std::invalid_argument naming the first problem: bounds not finite or min >= max, a
/// resolution outside [0.001, 1000] m, a robot radius outside [0, 1000] m, an absurd grid (more
/// cells than 1000 x WorldOptions::max_grid_cells at the resolution), an invalid obstacle
/// (negative or zero size, non-finite values), or a non-finite start/goal.
void validateScene(const Scene& scene);

}  // namespace ompl_kino_ro::scenes
