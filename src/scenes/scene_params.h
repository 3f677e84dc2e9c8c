#pragma once
// Internal: the parameter keys of each generator (Scene::parameters, makeScene overrides), bound
// to the fields of its parameter struct, and their validation.

#include <cmath>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "ompl_kino_ro/scenes/scene_generators.h"

namespace ompl_kino_ro::scenes::detail {

struct ParamBinding {
  std::string key;
  double* real = nullptr;
  int* integer = nullptr;
  double lo, hi;  ///< valid range (inclusive)
};

using Bindings = std::vector<ParamBinding>;

inline void bindStartGoal(Bindings& b, StartGoalParams& p) {
  b.push_back({"start_goal.start_x", &p.start_x, nullptr, -1e4, 1e4});
  b.push_back({"start_goal.start_y", &p.start_y, nullptr, -1e4, 1e4});
  b.push_back({"start_goal.goal_x", &p.goal_x, nullptr, -1e4, 1e4});
  b.push_back({"start_goal.goal_y", &p.goal_y, nullptr, -1e4, 1e4});
  b.push_back({"start_goal.z", &p.z, nullptr, -1e4, 1e4});
  b.push_back({"start_goal.offset_range", &p.offset_range, nullptr, 0.0, 1e3});
  b.push_back({"start_goal.clear_radius", &p.clear_radius, nullptr, 0.0, 1e3});
}

inline void bindCommon(Bindings& b, double& width, double& length, double& height, double& radius, double& res) {
  b.push_back({"width", &width, nullptr, 0.1, 1e4});
  b.push_back({"length", &length, nullptr, 0.1, 1e4});
  b.push_back({"height", &height, nullptr, 0.1, 1e3});
  b.push_back({"robot_radius", &radius, nullptr, 0.0, 10.0});
  b.push_back({"resolution", &res, nullptr, 0.01, 10.0});
}

inline Bindings bind(ForestParams& p) {
  Bindings b;
  bindCommon(b, p.width, p.length, p.height, p.robot_radius, p.resolution);
  b.push_back({"floor_ceiling", nullptr, &p.floor_ceiling, 0, 1});
  b.push_back({"forest_length", &p.forest_length, nullptr, 0.1, 1e4});
  b.push_back({"pillars", nullptr, &p.pillars, 0, 100000});
  b.push_back({"pillar_side_min", &p.pillar_side_min, nullptr, 0.01, 100});
  b.push_back({"pillar_side_max", &p.pillar_side_max, nullptr, 0.01, 100});
  b.push_back({"pillar_clearance", &p.pillar_clearance, nullptr, 0.0, 100});
  b.push_back({"rings", nullptr, &p.rings, 0, 10000});
  b.push_back({"ring_scale_min", &p.ring_scale_min, nullptr, 0.01, 100});
  b.push_back({"ring_scale_max", &p.ring_scale_max, nullptr, 0.01, 100});
  b.push_back({"ring_axis_min", &p.ring_axis_min, nullptr, 0.01, 100});
  b.push_back({"ring_axis_max", &p.ring_axis_max, nullptr, 0.01, 100});
  b.push_back({"ring_thickness", &p.ring_thickness, nullptr, 0.01, 10});
  b.push_back({"ring_z_min", &p.ring_z_min, nullptr, -1e3, 1e3});
  b.push_back({"ring_z_max", &p.ring_z_max, nullptr, -1e3, 1e3});
  b.push_back({"ring_pillar_gap", &p.ring_pillar_gap, nullptr, 0.0, 100});
  bindStartGoal(b, p.start_goal);
  return b;
}

inline Bindings bind(CaveParams& p) {
  Bindings b;
  bindCommon(b, p.width, p.length, p.height, p.robot_radius, p.resolution);
  b.push_back({"voxel", &p.voxel, nullptr, 0.02, 10});
  b.push_back({"fill", &p.fill, nullptr, 0.0, 0.9});
  b.push_back({"feature_size", &p.feature_size, nullptr, 0.05, 1e3});
  b.push_back({"octaves", nullptr, &p.octaves, 1, 8});
  b.push_back({"persistence", &p.persistence, nullptr, 0.0, 1.0});
  bindStartGoal(b, p.start_goal);
  return b;
}

inline void bindWallsCommon(Bindings& b, int& walls, double& thick, int& gaps, double& gap_width, double& end_blank) {
  b.push_back({"walls", nullptr, &walls, 0, 1000});
  b.push_back({"wall_thickness", &thick, nullptr, 0.01, 100});
  b.push_back({"gaps", nullptr, &gaps, 0, 1000});
  b.push_back({"gap_width", &gap_width, nullptr, 0.0, 100});
  b.push_back({"end_blank", &end_blank, nullptr, 0.0, 1e3});
}

inline Bindings bind(CorridorParams& p) {
  Bindings b;
  bindCommon(b, p.width, p.length, p.height, p.robot_radius, p.resolution);
  b.push_back({"floor_ceiling", nullptr, &p.floor_ceiling, 0, 1});
  bindWallsCommon(b, p.walls, p.wall_thickness, p.gaps, p.gap_width, p.end_blank);
  bindStartGoal(b, p.start_goal);
  return b;
}

inline Bindings bind(WallsParams& p) {
  Bindings b;
  bindCommon(b, p.width, p.length, p.height, p.robot_radius, p.resolution);
  b.push_back({"floor_ceiling", nullptr, &p.floor_ceiling, 0, 1});
  bindWallsCommon(b, p.walls, p.wall_thickness, p.gaps, p.gap_width, p.end_blank);
  b.push_back({"start_x", &p.start_x, nullptr, -1e4, 1e4});
  b.push_back({"start_y", &p.start_y, nullptr, -1e4, 1e4});
  b.push_back({"goal_x", &p.goal_x, nullptr, -1e4, 1e4});
  b.push_back({"goal_y", &p.goal_y, nullptr, -1e4, 1e4});
  b.push_back({"z", &p.z, nullptr, -1e4, 1e4});
  return b;
}

inline double valueOf(const ParamBinding& b) { return b.real ? *b.real : static_cast<double>(*b.integer); }

/// Throws std::invalid_argument naming the first parameter out of its range.
inline void checkRanges(const Bindings& bs, const std::string& type) {
  for (const auto& b : bs) {
    const double v = valueOf(b);
    if (!std::isfinite(v) || v < b.lo || v > b.hi) {
      std::ostringstream s;
      s << type << " parameter '" << b.key << "' = " << v << " is outside [" << b.lo << ", " << b.hi << "]";
      throw std::invalid_argument(s.str());
    }
  }
}

inline std::map<std::string, double> asMap(const Bindings& bs) {
  std::map<std::string, double> m;
  for (const auto& b : bs) m[b.key] = valueOf(b);
  return m;
}

/// Applies overrides; unknown keys and non-integral counts throw std::invalid_argument. Keys
/// under "derived." (values a generator reports, not inputs) are ignored, so a scene's parameter
/// map can be fed back to regenerate it.
inline void applyOverrides(Bindings& bs, const std::map<std::string, double>& overrides, const std::string& type) {
  for (const auto& [key, value] : overrides) {
    if (key.rfind("derived.", 0) == 0) continue;
    ParamBinding* hit = nullptr;
    for (auto& b : bs)
      if (b.key == key) hit = &b;
    if (!hit) {
      std::ostringstream s;
      s << "unknown " << type << " parameter '" << key << "'; valid:";
      for (const auto& b : bs) s << ' ' << b.key;
      throw std::invalid_argument(s.str());
    }
    if (hit->real) {
      *hit->real = value;
    } else {
      if (!std::isfinite(value) || value != std::floor(value) || std::abs(value) > 1e9)
        throw std::invalid_argument(type + " parameter '" + key + "' must be an integer");
      *hit->integer = static_cast<int>(value);
    }
  }
}

}  // namespace ompl_kino_ro::scenes::detail
