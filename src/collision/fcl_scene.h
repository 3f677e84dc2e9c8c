#pragma once
// Internal: the FCL ground truth (a DynamicAABBTree broadphase of the obstacles). The only
// translation unit that includes FCL headers is fcl_scene.cpp (they cost ~7 s to compile).

#include <Eigen/Core>
#include <memory>
#include <vector>

#include "ompl_kino_ro/collision/world.h"

namespace ompl_kino_ro::collision::detail {

class FclScene {
 public:
  explicit FclScene(const std::vector<Obstacle>& obstacles);
  ~FclScene();
  FclScene(const FclScene&) = delete;
  FclScene& operator=(const FclScene&) = delete;

  /// FCL collide: does the sphere of radius r at p touch any obstacle? Thread-safe.
  bool collides(const Eigen::Vector3d& p, double r) const;
  /// FCL distance (GST_INDEP) from the point p to the nearest obstacle: 0 if p is inside one,
  /// +inf without obstacles. If `nearest` is given it receives the nearest obstacle point
  /// (p itself when inside). Thread-safe.
  double distance(const Eigen::Vector3d& p, Eigen::Vector3d* nearest = nullptr) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace ompl_kino_ro::collision::detail
