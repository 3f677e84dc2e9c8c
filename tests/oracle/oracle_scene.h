#pragma once
// Test oracle, part 2: a scene read straight from its JSON file (nlohmann_json, not the library's
// loader) and signed distances from a point to its primitives by our own closed forms. Shares no
// code with the library.
//
// Geometry (the scene JSON's conventions): a box has a centre, full edge lengths and a yaw about
// +z through its centre; a cylinder's axis is +z through its centre, `height` long; a sphere is a
// centre and a radius. The robot is a sphere of `robot_radius` (default 0.3 m); the bounds bound
// its centre (closed box). Signed distance: > 0 outside (Euclidean distance to the solid), < 0
// inside (minus the depth to the nearest surface).
#include <nlohmann/json.hpp>

#include <array>
#include <cmath>
#include <fstream>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

namespace oracle {

using Vec3 = std::array<double, 3>;

inline double norm(const Vec3& v) { return std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]); }
inline Vec3 minus(const Vec3& a, const Vec3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }

struct Box {
  Vec3 center{}, half{};  ///< half edge lengths (m)
  double yaw = 0.0;       ///< rad about +z
};
struct Cylinder {
  Vec3 center{};
  double radius = 0.0, height = 0.0;
};
struct Sphere {
  Vec3 center{};
  double radius = 0.0;
};

struct Scene {
  Vec3 bounds_min{}, bounds_max{};
  double robot_radius = 0.3;
  std::vector<Box> boxes;
  std::vector<Cylinder> cylinders;
  std::vector<Sphere> spheres;
};

/// Signed distance from q to the box [-half, half] (both in the box frame).
inline double boxSignedDistanceLocal(const Vec3& q, const Vec3& half) {
  Vec3 out{};
  double inside = -std::numeric_limits<double>::infinity();
  for (int k = 0; k < 3; ++k) {
    const double d = std::abs(q[k]) - half[k];
    out[k] = std::max(d, 0.0);
    inside = std::max(inside, d);
  }
  return inside > 0.0 ? norm(out) : inside;
}

inline double signedDistance(const Box& b, const Vec3& p) {
  const Vec3 d = minus(p, b.center);
  const double c = std::cos(b.yaw), s = std::sin(b.yaw);
  // Into the box frame: rotate by -yaw about +z.
  const Vec3 q{c * d[0] + s * d[1], -s * d[0] + c * d[1], d[2]};
  return boxSignedDistanceLocal(q, b.half);
}

inline double signedDistance(const Cylinder& cyl, const Vec3& p) {
  const Vec3 d = minus(p, cyl.center);
  const double radial = std::hypot(d[0], d[1]) - cyl.radius;
  const double axial = std::abs(d[2]) - 0.5 * cyl.height;
  if (radial > 0.0 || axial > 0.0) return std::hypot(std::max(radial, 0.0), std::max(axial, 0.0));
  return std::max(radial, axial);
}

inline double signedDistance(const Sphere& s, const Vec3& p) { return norm(minus(p, s.center)) - s.radius; }

/// min over all primitives (+inf without obstacles).
inline double signedDistance(const Scene& scene, const Vec3& p) {
  double d = std::numeric_limits<double>::infinity();
  for (const auto& b : scene.boxes) d = std::min(d, signedDistance(b, p));
  for (const auto& c : scene.cylinders) d = std::min(d, signedDistance(c, p));
  for (const auto& s : scene.spheres) d = std::min(d, signedDistance(s, p));
  return d;
}

/// Signed distance of the robot sphere at p: > 0 free, <= 0 touching or overlapping.
inline double robotClearance(const Scene& scene, const Vec3& p) {
  return signedDistance(scene, p) - scene.robot_radius;
}

inline bool insideBounds(const Scene& scene, const Vec3& p) {
  for (int k = 0; k < 3; ++k)
    if (!(p[k] >= scene.bounds_min[k] && p[k] <= scene.bounds_max[k])) return false;
  return true;
}

namespace detail {
inline Vec3 vec3(const nlohmann::json& j) {
  if (!j.is_array() || j.size() != 3) throw std::runtime_error("oracle: expected [x, y, z]");
  return {j[0].get<double>(), j[1].get<double>(), j[2].get<double>()};
}
inline double positive(const nlohmann::json& j) {
  const double v = j.get<double>();
  if (!(v > 0.0) || !std::isfinite(v)) throw std::runtime_error("oracle: expected a finite number > 0");
  return v;
}
}  // namespace detail

inline Scene sceneFromJson(const nlohmann::json& j) {
  Scene s;
  s.bounds_min = detail::vec3(j.at("bounds").at("min"));
  s.bounds_max = detail::vec3(j.at("bounds").at("max"));
  if (j.contains("robot_radius")) s.robot_radius = j.at("robot_radius").get<double>();
  for (const auto& o : j.at("obstacles")) {
    const std::string type = o.at("type").get<std::string>();
    if (type == "box") {
      Box b;
      b.center = detail::vec3(o.at("center"));
      const Vec3 size = detail::vec3(o.at("size"));
      for (int k = 0; k < 3; ++k) b.half[k] = 0.5 * size[k];
      b.yaw = o.value("yaw", 0.0);
      s.boxes.push_back(b);
    } else if (type == "cylinder") {
      s.cylinders.push_back(
          {detail::vec3(o.at("center")), detail::positive(o.at("radius")), detail::positive(o.at("height"))});
    } else if (type == "sphere") {
      s.spheres.push_back({detail::vec3(o.at("center")), detail::positive(o.at("radius"))});
    } else {
      throw std::runtime_error("oracle: unknown obstacle type " + type);
    }
  }
  return s;
}

inline Scene loadScene(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("oracle: cannot open " + path);
  return sceneFromJson(nlohmann::json::parse(in));
}

}  // namespace oracle
