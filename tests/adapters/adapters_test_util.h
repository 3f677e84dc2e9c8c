#pragma once
// Small worlds and helpers shared by the ompl-layer tests.
#include <memory>
#include <random>

#include "ompl_kino_ro/collision/world.h"
#include "ompl_kino_ro/dynamics/triple_integrator.h"

namespace okr_test {
using namespace ompl_kino_ro;

/// 20 x 10 x 3 m, one 1 m thick wall across x = 10 with a 2 m wide gap at y in [-1, 1].
inline std::shared_ptr<collision::World> wallWithGap(double gap = 2.0) {
  collision::Bounds b;
  b.min = {0, -5, 0};
  b.max = {20, 5, 3};
  const double side = (10.0 - gap) / 2.0;
  std::vector<collision::Obstacle> obs = {
      collision::Obstacle::box({10, -5 + side / 2, 1.5}, {1, side, 3}),
      collision::Obstacle::box({10, 5 - side / 2, 1.5}, {1, side, 3}),
  };
  return std::make_shared<collision::World>(b, obs);
}

inline std::shared_ptr<collision::World> emptyWorld() {
  collision::Bounds b;
  b.min = {0, -5, 0};
  b.max = {20, 5, 3};
  return std::make_shared<collision::World>(b, std::vector<collision::Obstacle>{});
}

inline dynamics::KinoState randomState(std::mt19937_64& rng, double vmax = 3.0, double amax = 2.0) {
  std::uniform_real_distribution<double> u(-1.0, 1.0), px(1.0, 19.0), py(-4.0, 4.0), pz(0.5, 2.5);
  dynamics::KinoState x;
  x.p = {px(rng), py(rng), pz(rng)};
  x.v = Eigen::Vector3d(u(rng), u(rng), u(rng)) * vmax / std::sqrt(3.0);
  x.a = Eigen::Vector3d(u(rng), u(rng), u(rng)) * amax / std::sqrt(3.0);
  return x;
}

}  // namespace okr_test
