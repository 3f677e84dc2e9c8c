// Corridor with walls (W.) and the two-wall convergence box, after the authors' corridor generator
// (docs/reference.md §10.1). Our own generators.
#include <stdexcept>

#include "ompl_kino_ro/scenes/scene_generators.h"
#include "scene_params.h"
#include "scene_rng.h"
#include "scene_support.h"

namespace ompl_kino_ro::scenes {
namespace {

// Walls across y at -length/2 + end_blank + k step, k = 1..walls, step = (length - 2 end_blank) /
// (walls + 1); full height and 1 m beyond, end blocks 1 m past the side bounds.
void addWalls(Scene& s, detail::SceneRng& rng, double width, double length, double height, int walls, double thick,
              int gaps, double gap_width, double end_blank) {
  const double step = (length - 2.0 * end_blank) / (walls + 1);
  for (int k = 1; k <= walls; ++k) {
    const double y = -0.5 * length + end_blank + k * step;
    const auto blocks =
        detail::wallWithGaps(rng, y, thick, -0.5 * width, 0.5 * width, gaps, gap_width, -1.0, height + 1.0, 1.0);
    s.obstacles.insert(s.obstacles.end(), blocks.begin(), blocks.end());
  }
}

}  // namespace

Scene makeCorridor(const CorridorParams& params, unsigned long seed) {
  CorridorParams p = params;
  detail::Bindings bs = detail::bind(p);
  detail::checkRanges(bs, "corridor");
  Scene s = detail::sceneFrame("corridor", seed, p.width, p.length, p.height, p.robot_radius, p.resolution,
                               p.floor_ceiling != 0);
  s.parameters = detail::asMap(bs);
  detail::SceneRng rng_sg(seed, 1), rng_walls(seed, 2);
  const double b = rng_sg.uniform(-p.start_goal.offset_range, p.start_goal.offset_range);
  s.start = {p.start_goal.start_x + b, p.start_goal.start_y, p.start_goal.z};
  s.goal = {p.start_goal.goal_x + b, p.start_goal.goal_y, p.start_goal.z};
  s.parameters["derived.start_goal_offset"] = b;
  addWalls(s, rng_walls, p.width, p.length, p.height, p.walls, p.wall_thickness, p.gaps, p.gap_width, p.end_blank);
  detail::requireFreeStartGoal(s);
  return s;
}

Scene makeWalls(const WallsParams& params, unsigned long seed) {
  WallsParams p = params;
  detail::Bindings bs = detail::bind(p);
  detail::checkRanges(bs, "walls");
  Scene s = detail::sceneFrame("walls", seed, p.width, p.length, p.height, p.robot_radius, p.resolution,
                               p.floor_ceiling != 0);
  s.parameters = detail::asMap(bs);
  s.start = {p.start_x, p.start_y, p.z};
  s.goal = {p.goal_x, p.goal_y, p.z};
  detail::SceneRng rng_walls(seed, 2);
  addWalls(s, rng_walls, p.width, p.length, p.height, p.walls, p.wall_thickness, p.gaps, p.gap_width, p.end_blank);
  detail::requireFreeStartGoal(s);
  return s;
}

}  // namespace ompl_kino_ro::scenes
