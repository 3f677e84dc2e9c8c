#pragma once
// Internal: helpers shared by the scene generators.

#include <Eigen/Core>
#include <vector>

#include "collision/primitive.h"
#include "ompl_kino_ro/scenes/scene_generators.h"

namespace ompl_kino_ro::scenes::detail {

/// A segment of possible start (or goal) positions: a + s (b - a), s in [0, 1].
struct Zone {
  Eigen::Vector3d a, b;
};

/// A lower bound on the distance from the primitive to every point of the zone (sampled every
/// 2 cm, minus the half spacing).
double zoneDistance(const collision::detail::Primitive& prim, const Zone& zone);

/// The start and goal zones of the front-end benchmark rule.
std::vector<Zone> startGoalZones(const StartGoalParams& p);

/// An empty generated scene: name and generator `name`, seed, robot radius r, resolution res and
/// bounds x in [-w/2, w/2], y in [-l/2, l/2], z in [0, h]; has_start_goal set.
Scene sceneFrame(const std::string& name, unsigned long seed, double w, double l, double h, double r, double res,
                 bool floor_ceiling = false);

/// Throws std::invalid_argument unless the scene's start and goal lie inside the bounds and the
/// robot sphere there touches no obstacle (closed-form distances).
void requireFreeStartGoal(const Scene& s);

/// Blocks of one wall across y at `y`: the x range [x0, x1] split by `gaps` gaps of `gap_width`
/// at random positions (docs/reference.md §10.1: block lengths min + allo r_i, r ~ Dirichlet(1, ..., 1),
/// min = solid / (gaps + 1) / 6, allo = solid 5 / 6). The end blocks are extended by `overrun`
/// past x0 and x1; the wall spans z in [z0, z1].
class SceneRng;
std::vector<collision::Obstacle> wallWithGaps(SceneRng& rng, double y, double thickness, double x0, double x1, int gaps,
                                              double gap_width, double z0, double z1, double overrun);

}  // namespace ompl_kino_ro::scenes::detail
