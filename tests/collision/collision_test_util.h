#pragma once
// Shared helpers for the world tests: random points, and points placed near obstacle surfaces
// (at a signed offset from the surface, or from the robot-radius offset surface).

#include <Eigen/Core>
#include <random>
#include <vector>

#include "ompl_kino_ro/collision/world.h"

namespace okr_test {

using ompl_kino_ro::collision::Bounds;
using ompl_kino_ro::collision::Obstacle;
using ompl_kino_ro::collision::World;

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

#include "ompl_kino_ro/core/piecewise_trajectory.h"

namespace okr_test {

/// The quintic with p, v, a given at t = 0 and t = T (closed-form Hermite solution).
inline ompl_kino_ro::core::PolySegment quinticSegment(const Eigen::Vector3d& p0, const Eigen::Vector3d& v0,
                                                      const Eigen::Vector3d& a0, const Eigen::Vector3d& p1,
                                                      const Eigen::Vector3d& v1, const Eigen::Vector3d& a1, double T) {
  ompl_kino_ro::core::PolySegment s;
  s.duration = T;
  const Eigen::Vector3d d = p1 - (p0 + v0 * T + 0.5 * a0 * T * T);
  const Eigen::Vector3d dv = (v1 - (v0 + a0 * T)) * T;
  const Eigen::Vector3d da = (a1 - a0) * T * T;
  s.coeffs.col(0) = p0;
  s.coeffs.col(1) = v0;
  s.coeffs.col(2) = 0.5 * a0;
  s.coeffs.col(3) = (10 * d - 4 * dv + 0.5 * da) / std::pow(T, 3);
  s.coeffs.col(4) = (-15 * d + 7 * dv - da) / std::pow(T, 4);
  s.coeffs.col(5) = (6 * d - 3 * dv + 0.5 * da) / std::pow(T, 5);
  return s;
}

/// The straight line p0 + v t, t in [0, T].
inline ompl_kino_ro::core::PolySegment lineSegment(const Eigen::Vector3d& p0, const Eigen::Vector3d& v, double T) {
  ompl_kino_ro::core::PolySegment s;
  s.duration = T;
  s.coeffs.col(0) = p0;
  s.coeffs.col(1) = v;
  return s;
}

}  // namespace okr_test
