// Obstacle factories, validation and compilation into fast primitives.
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "primitive.h"

namespace ompl_kino_ro::collision {

Obstacle Obstacle::box(const Eigen::Vector3d& center, const Eigen::Vector3d& size, double yaw) {
  Obstacle o;
  o.type = Type::kBox;
  o.center = center;
  o.size = size;
  o.yaw = yaw;
  return o;
}

Obstacle Obstacle::cylinder(const Eigen::Vector3d& center, double radius, double height) {
  Obstacle o;
  o.type = Type::kCylinder;
  o.center = center;
  o.radius = radius;
  o.height = height;
  return o;
}

Obstacle Obstacle::sphere(const Eigen::Vector3d& center, double radius) {
  Obstacle o;
  o.type = Type::kSphere;
  o.center = center;
  o.radius = radius;
  return o;
}

namespace detail {
namespace {

// Largest coordinate or size accepted (m): beyond it double rounding would exceed the 1e-6 m
// agreement the checker promises.
constexpr double kMaxMagnitude = 1e6;

bool sane(double v) { return std::isfinite(v) && std::abs(v) <= kMaxMagnitude; }

[[noreturn]] void fail(std::size_t index, const std::string& what) {
  std::ostringstream s;
  s << "obstacle " << index << ": " << what;
  throw std::invalid_argument(s.str());
}

}  // namespace

void validateObstacle(const Obstacle& o, std::size_t index) {
  if (!sane(o.center.x()) || !sane(o.center.y()) || !sane(o.center.z()))
    fail(index, "center must be finite (|x| <= 1e6 m)");
  switch (o.type) {
    case Obstacle::Type::kBox:
      for (int k = 0; k < 3; ++k)
        if (!sane(o.size[k]) || !(o.size[k] > 0.0)) fail(index, "box size must be three finite numbers > 0");
      if (!sane(o.yaw)) fail(index, "box yaw must be finite");
      break;
    case Obstacle::Type::kCylinder:
      if (!sane(o.radius) || !(o.radius > 0.0)) fail(index, "cylinder radius must be finite and > 0");
      if (!sane(o.height) || !(o.height > 0.0)) fail(index, "cylinder height must be finite and > 0");
      break;
    case Obstacle::Type::kSphere:
      if (!sane(o.radius) || !(o.radius > 0.0)) fail(index, "sphere radius must be finite and > 0");
      break;
    default:
      fail(index, "unknown obstacle type");
  }
}

Primitive compilePrimitive(const Obstacle& o) {
  Primitive p;
  p.type = o.type;
  p.center = o.center;
  Eigen::Vector3d ext = Eigen::Vector3d::Zero();  // AABB half extents
  switch (o.type) {
    case Obstacle::Type::kBox: {
      p.cos_yaw = std::cos(o.yaw);
      p.sin_yaw = std::sin(o.yaw);
      p.half = 0.5 * o.size;
      const double c = std::abs(p.cos_yaw), s = std::abs(p.sin_yaw);
      ext = Eigen::Vector3d(c * p.half.x() + s * p.half.y(), s * p.half.x() + c * p.half.y(), p.half.z());
      break;
    }
    case Obstacle::Type::kCylinder:
      p.radius = o.radius;
      p.half_height = 0.5 * o.height;
      ext = Eigen::Vector3d(o.radius, o.radius, p.half_height);
      break;
    case Obstacle::Type::kSphere:
      p.radius = o.radius;
      ext = Eigen::Vector3d::Constant(o.radius);
      break;
  }
  // Pad by a rounding margin so the AABB bounds the solid as the distance formulas see it.
  const double margin = 1e-9 * (1.0 + ext.maxCoeff() + o.center.cwiseAbs().maxCoeff());
  p.aabb.lo = o.center - ext - Eigen::Vector3d::Constant(margin);
  p.aabb.hi = o.center + ext + Eigen::Vector3d::Constant(margin);
  return p;
}

}  // namespace detail
}  // namespace ompl_kino_ro::collision
