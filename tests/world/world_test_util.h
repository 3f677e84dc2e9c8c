#pragma once
// Shared helpers for the world tests: random points, and points placed near obstacle surfaces
// (at a signed offset from the surface, or from the robot-radius offset surface).

#include <Eigen/Core>
#include <random>
#include <vector>

#include "ompl_kino_ro/world/world.h"

namespace okr_test {

using ompl_kino_ro::world::Bounds;
using ompl_kino_ro::world::Obstacle;
using ompl_kino_ro::world::World;

inline Eigen::Vector3d uniformIn(std::mt19937_64& rng, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  return lo + (hi - lo).cwiseProduct(Eigen::Vector3d(u(rng), u(rng), u(rng)));
}

/// Axis-aligned half extents of an obstacle's bounding box.
inline Eigen::Vector3d obstacleHalfExtent(const Obstacle& o) {
  switch (o.type) {
    case Obstacle::Type::kBox: {
      const double c = std::abs(std::cos(o.yaw)), s = std::abs(std::sin(o.yaw));
      const Eigen::Vector3d h = 0.5 * o.size;
      return {c * h.x() + s * h.y(), s * h.x() + c * h.y(), h.z()};
    }
    case Obstacle::Type::kCylinder:
      return {o.radius, o.radius, 0.5 * o.height};
    case Obstacle::Type::kSphere:
      return Eigen::Vector3d::Constant(o.radius);
  }
  return Eigen::Vector3d::Zero();
}

/// A point at signed distance ~`offset` from the surface of a random obstacle (negative =
/// inside), found by moving along the exact clearance gradient. Falls back to a random point
/// in the bounds if the construction fails. Points may land outside the bounds.
inline Eigen::Vector3d nearSurfacePoint(std::mt19937_64& rng, const World& w, double offset) {
  const auto& obs = w.obstacles();
  std::uniform_int_distribution<std::size_t> pick(0, obs.size() - 1);
  const Obstacle& o = obs[pick(rng)];
  const Eigen::Vector3d e = obstacleHalfExtent(o) + Eigen::Vector3d::Constant(0.5);
  const Eigen::Vector3d q = uniformIn(rng, o.center - e, o.center + e);
  Eigen::Vector3d g;
  const double d = w.clearance(q, &g) + w.robotRadius();
  if (!(d > 1e-6) || !std::isfinite(d) || g.norm() < 0.5) return uniformIn(rng, w.bounds().min, w.bounds().max);
  const Eigen::Vector3d n = q - g * d;  // nearest obstacle point
  return n + g * offset;
}

}  // namespace okr_test
