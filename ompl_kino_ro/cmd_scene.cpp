// `ompl_kino_ro scene`: writes a built-in scene (forest, cave, corridor, walls) as scene JSON
// (docs/scene-format.md), or converts a map file (.bt, .ot, .pcd, .json) to one.
//
//   ompl_kino_ro scene --type forest --seed 7 --out forest.json [--set pillars=100,rings=0]
//   ompl_kino_ro scene --from map.bt --out map.json [--pcd-resolution 0.1]
//   ompl_kino_ro scene --type walls --list-params
#include <cstdio>
#include <sstream>

#include "command.h"
#include "ompl_kino_ro/scenes/scene_generators.h"
#include "ompl_kino_ro/scenes/scene_io.h"
#include "progress.h"

namespace ompl_kino_ro::cli {
namespace {

// "key=value,key=value" -> overrides.
std::map<std::string, double> parseOverrides(const std::string& s) {
  std::map<std::string, double> out;
  std::stringstream ss(s);
  std::string item;
  while (std::getline(ss, item, ',')) {
    const auto eq = item.find('=');
    if (eq == std::string::npos || eq == 0)
      throw UsageError("--set expects key=value[,key=value...], got '" + item + "'");
    const std::string v = item.substr(eq + 1);
    try {
      std::size_t pos = 0;
      const double d = std::stod(v, &pos);
      if (pos != v.size()) throw std::invalid_argument(v);
      out[item.substr(0, eq)] = d;
    } catch (const std::exception&) {
      throw UsageError("--set " + item.substr(0, eq) + " expects a number, got '" + v + "'");
    }
  }
  return out;
}

int runScene(const Args& a) {
  if (a.has("list-params")) {
    const std::string type = a.require("type");
    try {
      for (const auto& [k, v] : scenes::defaultParameters(type)) std::printf("%s = %g\n", k.c_str(), v);
    } catch (const std::invalid_argument& e) {
      throw UsageError(e.what());
    }
    return 0;
  }
  const std::string out = a.require("out");
  scenes::Scene scene;
  if (a.has("from")) {
    if (a.has("type") || a.has("set")) throw UsageError("--from cannot be combined with --type or --set");
    scenes::MapLoadOptions o;
    o.pcd_resolution = a.getDouble("pcd-resolution", o.pcd_resolution);
    ProgressReporter progress(progressWanted(a), "scene");
    progress.phase("loading " + a.require("from"));
    scene = scenes::loadSceneFile(a.require("from"), o);
  } else {
    const std::string type = a.require("type");
    const long seed = a.getInt("seed", 1);
    if (seed < 0) throw UsageError("--seed must be >= 0");
    try {
      scene = scenes::makeScene(type, static_cast<unsigned long>(seed),
                                a.has("set") ? parseOverrides(a.get("set", "")) : std::map<std::string, double>{});
    } catch (const std::invalid_argument& e) {
      throw UsageError(e.what());
    }
  }
  scenes::saveSceneJson(scene, out);
  std::printf("scene %s (seed %lu): %zu obstacles, bounds [%g, %g, %g] - [%g, %g, %g] m", scene.name.c_str(),
              scene.seed, scene.obstacles.size(), scene.bounds.min.x(), scene.bounds.min.y(), scene.bounds.min.z(),
              scene.bounds.max.x(), scene.bounds.max.y(), scene.bounds.max.z());
  if (scene.has_start_goal)
    std::printf(", start (%g, %g, %g), goal (%g, %g, %g)", scene.start.x(), scene.start.y(), scene.start.z(),
                scene.goal.x(), scene.goal.y(), scene.goal.z());
  std::printf(" -> %s\n", out.c_str());
  return 0;
}

const Registrar kRegistrar{
    {"scene",
     "write a built-in scene (forest, cave, corridor, walls) or a converted map as scene JSON",
     "--type forest|cave|corridor|walls [--seed N] [--set key=value,...] --out FILE.json\n"
     "--from MAP.bt|MAP.ot|MAP.pcd|SCENE.json [--pcd-resolution M] --out FILE.json\n"
     "--type TYPE --list-params",
     {{"type", "TYPE", "built-in scene type: forest, cave, corridor or walls"},
      {"seed", "N", "generator seed, >= 0 (default 1)"},
      {"set", "key=value,...", "override generator parameters (--list-params shows them)"},
      {"from", "FILE", "convert a map or scene file (.bt, .ot, .pcd, .json) instead of generating"},
      {"pcd-resolution", "M", "voxel edge for a .pcd cloud, m (default 0.1)"},
      {"list-params", "", "print the parameters of --type with their defaults and exit"},
      {"out", "FILE.json", "the scene JSON to write (required unless --list-params)"},
      progressOption()},
     runScene,
     "docs/scene-format.md describes the scene JSON; maps load as merged voxel boxes at their own resolution."}};

}  // namespace
}  // namespace ompl_kino_ro::cli
