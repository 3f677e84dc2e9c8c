// Fuzz target: the scene JSON reader (sceneFromJson, docs/scene-format.md), then the World built
// from every scene it accepts.
//
// Promise checked: any text either gives a Scene or a std::runtime_error naming the origin; an
// accepted scene round-trips through sceneToJson, and a World builds from it (or rejects it with
// std::invalid_argument) and answers point queries without crashing.
#include <Eigen/Core>
#include <cmath>
#include <string>

#include "fuzz_support.h"
#include "ompl_kino_ro/collision/world.h"
#include "ompl_kino_ro/scenes/scene_io.h"

namespace {

namespace scenes = ompl_kino_ro::scenes;
namespace collision = ompl_kino_ro::collision;

constexpr const char* kOrigin = "fuzz.json";
/// A small fast-grid budget (cells) keeps one World build in the millisecond range; a larger
/// request is coarsened exactly as with the default budget (world.h).
constexpr std::size_t kFuzzGridCells = 1 << 15;
/// World::clearance equals clearanceExact to this (world.h).
constexpr double kClearanceAgreement_m = 1e-6;

void queryWorld(const scenes::Scene& scene) {
  collision::WorldOptions o;
  o.robot_radius = scene.robot_radius;
  o.resolution = scene.resolution;
  o.max_grid_cells = kFuzzGridCells;
  try {
    const collision::World w(scene.bounds, scene.obstacles, o);
    const Eigen::Vector3d mid = 0.5 * (scene.bounds.min + scene.bounds.max);
    for (const Eigen::Vector3d& p : {mid, scene.bounds.min, scene.bounds.max, scene.start, scene.goal}) {
      const bool fast = w.isFree(p);
      okr_fuzz::check(fast == w.isFreeExact(p), "World::isFree and isFreeExact disagree");
      const double fast_c = w.clearance(p), exact_c = w.clearanceExact(p);
      okr_fuzz::check(!std::isnan(fast_c), "World::clearance is NaN at a finite point");
      okr_fuzz::check(fast_c == exact_c || std::abs(fast_c - exact_c) <= kClearanceAgreement_m,
                      "World::clearance and clearanceExact differ by more than 1e-6 m");
    }
  } catch (const std::invalid_argument&) {
    // documented rejection of a scene the World cannot represent
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  scenes::Scene scene;
  try {
    scene = scenes::sceneFromJson(text, kOrigin);
  } catch (const std::exception& e) {
    okr_fuzz::checkLoaderError(e, kOrigin);
    return 0;
  }
  // An accepted scene writes and reads back to the same obstacles and bounds.
  const scenes::Scene again = scenes::sceneFromJson(scenes::sceneToJson(scene), kOrigin);
  okr_fuzz::check(again.obstacles.size() == scene.obstacles.size() && again.bounds.min == scene.bounds.min &&
                      again.bounds.max == scene.bounds.max,
                  "scene JSON does not round-trip");
  queryWorld(scene);
  return 0;
}
