// validateScene and buildWorld: a scene's World (FCL geometry plus the fast grid at the scene's
// resolution).
#include "ompl_kino_ro/scenes/scene.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "collision/primitive.h"

namespace ompl_kino_ro::scenes {

void validateScene(const Scene& s) {
  collision::WorldOptions o;
  for (int k = 0; k < 3; ++k)
    if (!std::isfinite(s.bounds.min[k]) || !std::isfinite(s.bounds.max[k]) || !(s.bounds.max[k] > s.bounds.min[k]))
      throw std::invalid_argument("bounds must be finite with min < max on every axis");
  if (!std::isfinite(s.resolution) || s.resolution < 1e-3 || s.resolution > 1e3)
    throw std::invalid_argument("resolution must be in [0.001, 1000] m");
  if (!std::isfinite(s.robot_radius) || s.robot_radius < 0.0 || s.robot_radius > 1e3)
    throw std::invalid_argument("robot_radius must be in [0, 1000] m");
  const Eigen::Vector3d cells = s.bounds.size() / s.resolution;
  const double total = cells.x() * cells.y() * cells.z();
  if (total > 1000.0 * static_cast<double>(o.max_grid_cells)) {
    std::ostringstream m;
    m << "absurd grid: bounds " << s.bounds.size().transpose() << " m at resolution " << s.resolution << " m is "
      << total << " cells";
    throw std::invalid_argument(m.str());
  }
  for (std::size_t i = 0; i < s.obstacles.size(); ++i) collision::detail::validateObstacle(s.obstacles[i], i);
  if (s.has_start_goal && (!s.start.allFinite() || !s.goal.allFinite()))
    throw std::invalid_argument("start and goal must be finite");
}

std::shared_ptr<collision::World> buildWorld(const Scene& scene) {
  validateScene(scene);
  collision::WorldOptions o;
  o.robot_radius = scene.robot_radius;
  o.resolution = scene.resolution;
  return std::make_shared<collision::World>(scene.bounds, scene.obstacles, o);
}

}  // namespace ompl_kino_ro::scenes
