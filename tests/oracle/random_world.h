#pragma once
// A seeded random world for tests that compare the library with the oracle, built twice from the
// same draws: as a library World and as the oracle's own scene. Bounds [0, 20] x [-5, 5] x [0, 3] m;
// boxes (with yaw; one in four a plate 0.3-0.9 mm thin), cylinders and spheres.
#include <memory>
#include <random>
#include <vector>

#include "from_library.h"
#include "ompl_kino_ro/collision/world.h"

namespace oracle {

struct RandomWorld {
  std::shared_ptr<ompl_kino_ro::collision::World> world;
  Scene scene;
};

inline RandomWorld randomWorld(std::uint64_t seed, double robot_radius, int obstacles) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  RandomWorld rw;
  ompl_kino_ro::collision::Bounds b;
  b.min = {0, -5, 0};
  b.max = {20, 5, 3};
  rw.scene.bounds_min = fromLibrary(b.min);
  rw.scene.bounds_max = fromLibrary(b.max);
  rw.scene.robot_radius = robot_radius;
  std::vector<ompl_kino_ro::collision::Obstacle> obs;
  for (int i = 0; i < obstacles; ++i) {
    const Eigen::Vector3d c(20 * u(rng), -5 + 10 * u(rng), 3 * u(rng));
    const int kind = static_cast<int>(4 * u(rng));
    if (kind <= 1) {
      Eigen::Vector3d size(0.1 + 1.4 * u(rng), 0.1 + 1.4 * u(rng), 0.1 + 2.0 * u(rng));
      if (kind == 1) size.x() = 0.3e-3 + 0.6e-3 * u(rng);  // a thin plate
      const double yaw = 3.14159 * (2 * u(rng) - 1);
      obs.push_back(ompl_kino_ro::collision::Obstacle::box(c, size, yaw));
      rw.scene.boxes.push_back({fromLibrary(c), fromLibrary(Eigen::Vector3d(size / 2)), yaw});
    } else if (kind == 2) {
      const double r = 0.05 + 0.6 * u(rng), h = 0.2 + 2.5 * u(rng);
      obs.push_back(ompl_kino_ro::collision::Obstacle::cylinder(c, r, h));
      rw.scene.cylinders.push_back({fromLibrary(c), r, h});
    } else {
      const double r = 0.05 + 0.6 * u(rng);
      obs.push_back(ompl_kino_ro::collision::Obstacle::sphere(c, r));
      rw.scene.spheres.push_back({fromLibrary(c), r});
    }
  }
  ompl_kino_ro::collision::WorldOptions wo;
  wo.robot_radius = robot_radius;
  rw.world = std::make_shared<ompl_kino_ro::collision::World>(b, obs, wo);
  return rw;
}

}  // namespace oracle
