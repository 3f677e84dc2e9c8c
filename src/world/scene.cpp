// buildWorld: a scene's World (FCL geometry plus the fast grid at the scene's resolution).
#include "ompl_kino_ro/world/scene.h"

namespace ompl_kino_ro::world {

std::shared_ptr<World> buildWorld(const Scene& scene) {
  WorldOptions o;
  o.robot_radius = scene.robot_radius;
  o.resolution = scene.resolution;
  return std::make_shared<World>(scene.bounds, scene.obstacles, o);
}

}  // namespace ompl_kino_ro::world
