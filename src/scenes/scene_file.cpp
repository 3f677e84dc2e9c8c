// loadSceneFile (dispatch on the extension) and loadOrGenerateScene (the CLI's --scene, docs/cli.md).
#include <algorithm>
#include <cctype>
#include <stdexcept>

#include "ompl_kino_ro/scenes/scene_generators.h"
#include "ompl_kino_ro/scenes/scene_io.h"

namespace ompl_kino_ro::scenes {
namespace {

std::string lowerExtension(const std::string& path) {
  const auto slash = path.find_last_of('/');
  const auto dot = path.find_last_of('.');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return "";
  std::string e = path.substr(dot);
  std::transform(e.begin(), e.end(), e.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return e;
}

}  // namespace

Scene loadSceneFile(const std::string& path, const MapLoadOptions& options) {
  const std::string ext = lowerExtension(path);
  if (ext == ".json") return loadSceneJson(path);
  if (ext == ".bt" || ext == ".ot") return loadOctomap(path, options);
  if (ext == ".pcd") return loadPcd(path, options);
  throw std::runtime_error(path + ": unsupported scene file extension '" + ext +
                           "' (expected .json, .bt, .ot or .pcd)");
}

Scene loadOrGenerateScene(const std::string& name_or_path, unsigned long seed) {
  const auto& types = sceneTypes();
  if (std::find(types.begin(), types.end(), name_or_path) != types.end()) return makeScene(name_or_path, seed);
  return loadSceneFile(name_or_path);
}

}  // namespace ompl_kino_ro::scenes
