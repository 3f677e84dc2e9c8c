// Scene JSON (docs/scene-format.md): writer and strict reader.
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

#include "collision/primitive.h"
#include "ompl_kino_ro/scenes/scene_io.h"

namespace ompl_kino_ro::scenes {
namespace {

using nlohmann::json;

constexpr int kFormatVersion = 1;

json vec(const Eigen::Vector3d& v) { return json::array({v.x(), v.y(), v.z()}); }

// Reader helpers: every failure names the JSON path.
[[noreturn]] void bad(const std::string& where, const std::string& what) {
  throw std::invalid_argument(where + ": " + what);
}

double number(const json& j, const std::string& where) {
  if (!j.is_number()) bad(where, "expected a number");
  const double v = j.get<double>();
  if (!std::isfinite(v)) bad(where, "must be finite");
  return v;
}

Eigen::Vector3d vector3(const json& j, const std::string& where) {
  if (!j.is_array() || j.size() != 3) bad(where, "expected [x, y, z]");
  return {number(j[0], where + "[0]"), number(j[1], where + "[1]"), number(j[2], where + "[2]")};
}

const json& field(const json& obj, const char* key, const std::string& where) {
  const auto it = obj.find(key);
  if (it == obj.end()) bad(where, std::string("missing key '") + key + "'");
  return *it;
}

collision::Obstacle obstacleFrom(const json& j, const std::string& where) {
  if (!j.is_object()) bad(where, "expected an object");
  const json& t = field(j, "type", where);
  if (!t.is_string()) bad(where + ".type", "expected a string");
  const std::string type = t.get<std::string>();
  const Eigen::Vector3d c = vector3(field(j, "center", where), where + ".center");
  if (type == "box") {
    const double yaw = j.contains("yaw") ? number(j["yaw"], where + ".yaw") : 0.0;
    return collision::Obstacle::box(c, vector3(field(j, "size", where), where + ".size"), yaw);
  }
  if (type == "cylinder")
    return collision::Obstacle::cylinder(c, number(field(j, "radius", where), where + ".radius"),
                                         number(field(j, "height", where), where + ".height"));
  if (type == "sphere") return collision::Obstacle::sphere(c, number(field(j, "radius", where), where + ".radius"));
  bad(where + ".type", "unknown obstacle type '" + type + "' (box, cylinder or sphere)");
}

}  // namespace

std::string sceneToJson(const Scene& s) {
  json j;
  j["format"] = "ompl_kino_ro.scene";
  j["version"] = kFormatVersion;
  j["name"] = s.name;
  j["bounds"] = {{"min", vec(s.bounds.min)}, {"max", vec(s.bounds.max)}};
  j["resolution"] = s.resolution;
  j["robot_radius"] = s.robot_radius;
  if (s.has_start_goal) {
    j["start"] = vec(s.start);
    j["goal"] = vec(s.goal);
  }
  j["seed"] = s.seed;
  j["generator"] = {{"name", s.generator}, {"parameters", s.parameters}};
  json obs = json::array();
  for (const collision::Obstacle& o : s.obstacles) {
    switch (o.type) {
      case collision::Obstacle::Type::kBox:
        obs.push_back({{"type", "box"}, {"center", vec(o.center)}, {"size", vec(o.size)}, {"yaw", o.yaw}});
        break;
      case collision::Obstacle::Type::kCylinder:
        obs.push_back({{"type", "cylinder"}, {"center", vec(o.center)}, {"radius", o.radius}, {"height", o.height}});
        break;
      case collision::Obstacle::Type::kSphere:
        obs.push_back({{"type", "sphere"}, {"center", vec(o.center)}, {"radius", o.radius}});
        break;
    }
  }
  j["obstacles"] = std::move(obs);
  return j.dump(1);
}

Scene sceneFromJson(const std::string& text, const std::string& origin) {
  json j;
  try {
    j = json::parse(text);
  } catch (const json::exception& e) {
    throw std::runtime_error(origin + ": invalid JSON: " + e.what());
  }
  try {
    if (!j.is_object()) bad("(top level)", "expected an object");
    if (j.contains("version") && (!j["version"].is_number_integer() || j["version"].get<long>() > kFormatVersion))
      bad("version", "unsupported scene format version (this build reads version <= 1)");
    Scene s;
    s.name = j.contains("name") && j["name"].is_string() ? j["name"].get<std::string>() : origin;
    const json& b = field(j, "bounds", "(top level)");
    if (!b.is_object()) bad("bounds", "expected {\"min\": [...], \"max\": [...]}");
    s.bounds.min = vector3(field(b, "min", "bounds"), "bounds.min");
    s.bounds.max = vector3(field(b, "max", "bounds"), "bounds.max");
    if (j.contains("resolution")) s.resolution = number(j["resolution"], "resolution");
    if (j.contains("robot_radius")) s.robot_radius = number(j["robot_radius"], "robot_radius");
    if (j.contains("start") != j.contains("goal")) bad("start/goal", "give both or neither");
    if (j.contains("start")) {
      s.start = vector3(j["start"], "start");
      s.goal = vector3(j["goal"], "goal");
      s.has_start_goal = true;
    }
    if (j.contains("seed")) {
      if (!j["seed"].is_number_unsigned()) bad("seed", "expected a non-negative integer");
      s.seed = j["seed"].get<unsigned long>();
    }
    s.generator = "file";
    if (j.contains("generator")) {
      const json& g = j["generator"];
      if (!g.is_object()) bad("generator", "expected {\"name\": ..., \"parameters\": {...}}");
      if (g.contains("name")) {
        if (!g["name"].is_string()) bad("generator.name", "expected a string");
        s.generator = g["name"].get<std::string>();
      }
      if (g.contains("parameters")) {
        if (!g["parameters"].is_object()) bad("generator.parameters", "expected an object of numbers");
        for (const auto& [k, v] : g["parameters"].items()) s.parameters[k] = number(v, "generator.parameters." + k);
      }
    }
    const json& obs = field(j, "obstacles", "(top level)");
    if (!obs.is_array()) bad("obstacles", "expected an array");
    s.obstacles.reserve(obs.size());
    for (std::size_t i = 0; i < obs.size(); ++i)
      s.obstacles.push_back(obstacleFrom(obs[i], "obstacles[" + std::to_string(i) + "]"));
    validateScene(s);
    return s;
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error(origin + ": " + e.what());
  } catch (const json::exception& e) {
    throw std::runtime_error(origin + ": " + e.what());
  }
}

void saveSceneJson(const Scene& scene, const std::string& path) {
  std::ofstream f(path, std::ios::binary | std::ios::trunc);
  if (!f) throw std::runtime_error(path + ": cannot open for writing");
  f << sceneToJson(scene) << '\n';
  f.close();
  if (!f) throw std::runtime_error(path + ": write failed");
}

Scene loadSceneJson(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw std::runtime_error(path + ": cannot open");
  std::ostringstream ss;
  ss << f.rdbuf();
  if (f.bad()) throw std::runtime_error(path + ": read failed");
  return sceneFromJson(ss.str(), path);
}

}  // namespace ompl_kino_ro::scenes
