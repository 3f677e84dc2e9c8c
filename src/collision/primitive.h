#pragma once
// Internal: an obstacle compiled for fast exact point queries, and its closed-form distances.
//
// The distance from a point to a primitive is closed form (the same formulas FCL uses for
// sphere-box, sphere-cylinder and sphere-sphere, fcl/narrowphase/detail/primitive_shape_algorithm):
// clamp the point, in the primitive's frame, to the solid and measure the offset. Inside the
// solid the (unsigned) distance is 0. The robot sphere of radius r at p collides with the
// primitive iff squaredDistance(p) <= r^2 (FCL counts touching as contact).

#include <Eigen/Core>
#include <algorithm>
#include <cmath>

#include "ompl_kino_ro/collision/world.h"

namespace ompl_kino_ro::collision::detail {

struct Aabb {
  Eigen::Vector3d lo = Eigen::Vector3d::Zero();
  Eigen::Vector3d hi = Eigen::Vector3d::Zero();
  /// Squared Euclidean distance from p to the box (0 inside).
  double squaredDistance(const Eigen::Vector3d& p) const {
    double s = 0.0;
    for (int k = 0; k < 3; ++k) {
      const double e = std::max({lo[k] - p[k], 0.0, p[k] - hi[k]});
      s += e * e;
    }
    return s;
  }
};

struct Primitive {
  Obstacle::Type type = Obstacle::Type::kBox;
  Eigen::Vector3d center = Eigen::Vector3d::Zero();
  double cos_yaw = 1.0, sin_yaw = 0.0;             ///< box rotation about +z
  Eigen::Vector3d half = Eigen::Vector3d::Zero();  ///< box half extents
  double radius = 0.0;                             ///< cylinder, sphere
  double half_height = 0.0;                        ///< cylinder
  Aabb aabb;                                       ///< padded outward by a rounding margin

  /// Squared distance from p to the solid (0 inside).
  double squaredDistance(const Eigen::Vector3d& p) const {
    const double dx = p.x() - center.x(), dy = p.y() - center.y(), dz = p.z() - center.z();
    switch (type) {
      case Obstacle::Type::kBox: {
        // Box frame = world frame rotated by yaw: local = R(yaw)^T (p - c).
        const double u = cos_yaw * dx + sin_yaw * dy, v = -sin_yaw * dx + cos_yaw * dy;
        const double eu = std::max(std::abs(u) - half.x(), 0.0);
        const double ev = std::max(std::abs(v) - half.y(), 0.0);
        const double ew = std::max(std::abs(dz) - half.z(), 0.0);
        return eu * eu + ev * ev + ew * ew;
      }
      case Obstacle::Type::kCylinder: {
        const double rho2 = dx * dx + dy * dy;
        const double ew = std::max(std::abs(dz) - half_height, 0.0);
        double er = 0.0;
        if (rho2 > radius * radius) er = std::sqrt(rho2) - radius;
        return er * er + ew * ew;
      }
      case Obstacle::Type::kSphere: {
        const double c2 = dx * dx + dy * dy + dz * dz;
        if (c2 <= radius * radius) return 0.0;
        const double e = std::sqrt(c2) - radius;
        return e * e;
      }
    }
    return 0.0;
  }

  double distance(const Eigen::Vector3d& p) const { return std::sqrt(squaredDistance(p)); }

  /// The support function max over the solid of n · y (the half-space n · y <= support(n)
  /// contains the solid; |n| = 1 not required).
  double support(const Eigen::Vector3d& n) const {
    const double along = n.dot(center);
    switch (type) {
      case Obstacle::Type::kBox: {
        const double nu = cos_yaw * n.x() + sin_yaw * n.y(), nv = -sin_yaw * n.x() + cos_yaw * n.y();
        return along + std::abs(nu) * half.x() + std::abs(nv) * half.y() + std::abs(n.z()) * half.z();
      }
      case Obstacle::Type::kCylinder:
        return along + radius * std::hypot(n.x(), n.y()) + half_height * std::abs(n.z());
      case Obstacle::Type::kSphere:
        return along + radius * n.norm();
    }
    return along;
  }

  /// The point of the solid nearest to p (p itself if inside).
  Eigen::Vector3d nearestPoint(const Eigen::Vector3d& p) const {
    const Eigen::Vector3d d = p - center;
    switch (type) {
      case Obstacle::Type::kBox: {
        const double u = cos_yaw * d.x() + sin_yaw * d.y(), v = -sin_yaw * d.x() + cos_yaw * d.y();
        const double cu = std::clamp(u, -half.x(), half.x()), cv = std::clamp(v, -half.y(), half.y());
        const double cw = std::clamp(d.z(), -half.z(), half.z());
        return center + Eigen::Vector3d(cos_yaw * cu - sin_yaw * cv, sin_yaw * cu + cos_yaw * cv, cw);
      }
      case Obstacle::Type::kCylinder: {
        Eigen::Vector3d q = d;
        q.z() = std::clamp(d.z(), -half_height, half_height);
        const double rho = std::hypot(d.x(), d.y());
        if (rho > radius) {
          q.x() *= radius / rho;
          q.y() *= radius / rho;
        }
        return center + q;
      }
      case Obstacle::Type::kSphere: {
        const double n = d.norm();
        if (n <= radius) return p;
        return center + d * (radius / n);
      }
    }
    return p;
  }
};

/// Compiles a validated obstacle (sizes > 0, finite values).
Primitive compilePrimitive(const Obstacle& o);

/// Throws std::invalid_argument naming obstacle `index` and the problem if o is not valid.
void validateObstacle(const Obstacle& o, std::size_t index);

}  // namespace ompl_kino_ro::collision::detail
