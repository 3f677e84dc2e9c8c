#pragma once
// A scene: bounds, obstacles, robot radius, resolution, default start and goal, and the seed and
// parameters that generated it (CONTRACT.md "Scene JSON"; docs/scene-format.md).

#include <map>
#include <memory>
#include <string>

#include "ompl_kino_ro/world/world.h"

namespace ompl_kino_ro::world {

struct Scene {
  std::string name;  ///< "forest", "cave", "corridor", "walls", or the file name
  Bounds bounds;
  double resolution = 0.1;    ///< m
  double robot_radius = 0.3;  ///< m
  Eigen::Vector3d start = Eigen::Vector3d::Zero();
  Eigen::Vector3d goal = Eigen::Vector3d::Zero();
  unsigned long seed = 1;
  std::string generator;                     ///< generator name ("forest", ..., "file")
  std::map<std::string, double> parameters;  ///< generator parameters (sizes, counts, gap width, ...)
  std::vector<Obstacle> obstacles;
};

/// The World of a scene (FCL geometry plus fast grid).
std::shared_ptr<World> buildWorld(const Scene& scene);

}  // namespace ompl_kino_ro::world
