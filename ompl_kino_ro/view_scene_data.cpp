#include "view_scene_data.h"

#include <cmath>
#include <cstdint>
#include <limits>

#include "base64.h"
#include "view_colors.h"

namespace ompl_kino_ro::cli {
namespace {

using collision::Obstacle;
using nlohmann::json;

/// A lattice coordinate must be this close to an integer (in voxels) to count as one.
constexpr double kLatticeTolerance = 1e-4;
constexpr long kMaxLatticeIndex = std::numeric_limits<std::uint16_t>::max();

json vec3(const Eigen::Vector3d& v) { return json::array({v.x(), v.y(), v.z()}); }

json packed(std::size_t count, const std::vector<float>& values) { return {{"count", count}, {"f32", base64(values)}}; }

/// Lattice index of `v` (m) at `res`, if it is an integer multiple of res.
bool latticeIndex(double v, double res, long& index) {
  const double q = v / res;
  index = std::lround(q);
  return std::fabs(q - static_cast<double>(index)) < kLatticeTolerance;
}

/// An axis-aligned box whose corners lie on the lattice of spacing `res`: min corner and size in voxels.
bool onLattice(const Obstacle& o, double res, std::array<long, 6>& cell) {
  if (o.type != Obstacle::Type::kBox || o.yaw != 0.0) return false;
  for (int a = 0; a < 3; ++a)
    if (!latticeIndex(o.center[a] - o.size[a] / 2, res, cell[a]) || !latticeIndex(o.size[a], res, cell[3 + a]) ||
        cell[3 + a] < 1)
      return false;
  return true;
}

json obstaclesData(const scenes::Scene& scene) {
  std::vector<float> boxes, cylinders, spheres;
  std::vector<std::array<long, 6>> cells;
  std::vector<const Obstacle*> lattice_boxes, free_boxes;
  std::size_t hidden_above = 0;
  for (const Obstacle& o : scene.obstacles) {
    const double bottom = o.center.z() - (o.type == Obstacle::Type::kBox        ? o.size.z() / 2
                                          : o.type == Obstacle::Type::kCylinder ? o.height / 2
                                                                                : o.radius);
    if (bottom >= scene.bounds.max.z()) {  // a ceiling would hide the whole scene from above
      ++hidden_above;
      continue;
    }
    std::array<long, 6> cell{};
    if (onLattice(o, scene.resolution, cell)) {
      cells.push_back(cell);
      lattice_boxes.push_back(&o);
    } else if (o.type == Obstacle::Type::kBox) {
      free_boxes.push_back(&o);
    } else if (o.type == Obstacle::Type::kCylinder) {
      cylinders.insert(cylinders.end(), {float(o.center.x()), float(o.center.y()), float(o.center.z()), float(o.radius),
                                         float(o.height)});
    } else {
      spheres.insert(spheres.end(), {float(o.center.x()), float(o.center.y()), float(o.center.z()), float(o.radius)});
    }
  }
  // Lattice boxes as uint16 offsets from the lowest lattice corner; if the map is too large
  // for 16 bits, as free boxes.
  long lowest[3] = {0, 0, 0}, highest[3] = {0, 0, 0};
  for (int a = 0; a < 3 && !cells.empty(); ++a) {
    lowest[a] = highest[a] = cells.front()[a];
    for (const auto& c : cells)
      lowest[a] = std::min(lowest[a], c[a]), highest[a] = std::max(highest[a], c[a] + c[3 + a]);
  }
  bool fits = true;
  for (int a = 0; a < 3; ++a) fits = fits && highest[a] - lowest[a] <= kMaxLatticeIndex;
  json out;
  if (fits && !cells.empty()) {
    std::vector<std::uint16_t> packed_cells;
    packed_cells.reserve(6 * cells.size());
    for (const auto& c : cells)
      for (int a = 0; a < 6; ++a) packed_cells.push_back(static_cast<std::uint16_t>(a < 3 ? c[a] - lowest[a] : c[a]));
    const double r = scene.resolution;
    out["voxel_boxes"] = {{"count", cells.size()},
                          {"resolution", r},
                          {"origin", vec3(Eigen::Vector3d(lowest[0] * r, lowest[1] * r, lowest[2] * r))},
                          {"u16", base64(packed_cells)}};
  } else {
    free_boxes.insert(free_boxes.end(), lattice_boxes.begin(), lattice_boxes.end());
  }
  for (const Obstacle* o : free_boxes)
    boxes.insert(boxes.end(), {float(o->center.x()), float(o->center.y()), float(o->center.z()), float(o->size.x()),
                               float(o->size.y()), float(o->size.z()), float(o->yaw)});
  out["boxes"] = packed(free_boxes.size(), boxes);
  out["cylinders"] = packed(cylinders.size() / 5, cylinders);
  out["spheres"] = packed(spheres.size() / 4, spheres);
  out["hidden_above"] = hidden_above;
  return out;
}

json trajectoryData(const std::vector<TrajectorySample>& samples, double vmax) {
  std::vector<float> values;
  std::vector<std::uint8_t> rgb;
  values.reserve(5 * samples.size());
  rgb.reserve(3 * samples.size());
  for (const TrajectorySample& s : samples) {
    values.insert(values.end(), {float(s.t_s), float(s.position_m.x()), float(s.position_m.y()),
                                 float(s.position_m.z()), float(s.speed_mps)});
    const Rgb c = speedColor(s.speed_mps, vmax);
    rgb.insert(rgb.end(), {c.r, c.g, c.b});
  }
  return {{"count", samples.size()}, {"f32", base64(values)}, {"rgb", base64(rgb)}};
}

}  // namespace

json viewerData(const ViewInputs& in, double vmax) {
  json d;
  d["max_speed"] = vmax;
  const json& r = in.result;
  for (const char* key : {"start", "goal"}) {
    if (r.contains(key) && r[key].is_array() && r[key].size() == 3)
      d[key] = r[key];
    else if (in.scene && in.scene->has_start_goal)
      d[key] = vec3(std::string(key) == "start" ? in.scene->start : in.scene->goal);
    else if (std::string(key) == "start" && !in.trajectory.empty())
      d[key] = vec3(in.trajectory.front().position_m);
    else if (!in.trajectory.empty())
      d[key] = vec3(in.trajectory.back().position_m);
  }
  if (in.scene) {
    d["bounds"] = {{"min", vec3(in.scene->bounds.min)}, {"max", vec3(in.scene->bounds.max)}};
    d["robot_radius"] = in.scene->robot_radius;
    d["obstacles"] = obstaclesData(*in.scene);
  } else {
    d["robot_radius"] = r.value("robot_radius_m", 0.3);
  }
  d["trajectory"] = trajectoryData(in.trajectory, vmax);
  if (!in.second.empty()) {
    std::vector<float> xyz;
    for (const auto& s : in.second)
      xyz.insert(xyz.end(), {float(s.position_m.x()), float(s.position_m.y()), float(s.position_m.z())});
    d["second"] = packed(in.second.size(), xyz);
    d["second"]["label"] = in.second_label;
  }
  if (!in.tree_edges.empty()) {
    std::vector<float> xyz;
    for (const auto& e : in.tree_edges)
      for (const auto& p : e) xyz.insert(xyz.end(), {float(p.x()), float(p.y()), float(p.z())});
    d["tree"] = packed(in.tree_edges.size(), xyz);
  }
  if (!in.flight.empty()) {
    std::vector<float> v;
    for (const FlightPose& p : in.flight)
      v.insert(v.end(), {float(p.t_s), float(p.position_m.x()), float(p.position_m.y()), float(p.position_m.z()),
                         float(p.rpy_rad.x()), float(p.rpy_rad.y()), float(p.rpy_rad.z())});
    d["flight"] = packed(in.flight.size(), v);
  }
  return d;
}

}  // namespace ompl_kino_ro::cli
