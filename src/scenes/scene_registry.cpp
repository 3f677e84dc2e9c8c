// makeScene: the built-in scene types by name, with parameter overrides.
#include <stdexcept>

#include "ompl_kino_ro/scenes/scene_generators.h"
#include "scene_params.h"

namespace ompl_kino_ro::scenes {
namespace {

template <typename Params, typename Make>
Scene generate(const std::string& type, unsigned long seed, const std::map<std::string, double>& overrides, Make make) {
  Params p;
  detail::Bindings bs = detail::bind(p);
  detail::applyOverrides(bs, overrides, type);
  return make(p, seed);
}

}  // namespace

const std::vector<std::string>& sceneTypes() {
  static const std::vector<std::string> types{"forest", "cave", "corridor", "walls"};
  return types;
}

Scene makeScene(const std::string& type, unsigned long seed, const std::map<std::string, double>& overrides) {
  if (type == "forest") return generate<ForestParams>(type, seed, overrides, makeForest);
  if (type == "cave") return generate<CaveParams>(type, seed, overrides, makeCave);
  if (type == "corridor") return generate<CorridorParams>(type, seed, overrides, makeCorridor);
  if (type == "walls") return generate<WallsParams>(type, seed, overrides, makeWalls);
  throw std::invalid_argument("unknown scene type '" + type + "' (forest, cave, corridor or walls)");
}

std::map<std::string, double> defaultParameters(const std::string& type) {
  if (type == "forest") {
    ForestParams p;
    return detail::asMap(detail::bind(p));
  }
  if (type == "cave") {
    CaveParams p;
    return detail::asMap(detail::bind(p));
  }
  if (type == "corridor") {
    CorridorParams p;
    return detail::asMap(detail::bind(p));
  }
  if (type == "walls") {
    WallsParams p;
    return detail::asMap(detail::bind(p));
  }
  throw std::invalid_argument("unknown scene type '" + type + "' (forest, cave, corridor or walls)");
}

}  // namespace ompl_kino_ro::scenes
