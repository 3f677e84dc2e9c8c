#pragma once
// Seeded, reproducible generators of the paper's environments (after the authors' generators,
// docs/reference.md §10.1), written for this project: forest, cave, corridor and the two-wall
// convergence box.
// Every scene carries its bounds, obstacles, a default start and goal (free for the robot
// sphere), the seed, and the parameters that made it (Scene::parameters, same keys as below).
// Units: m, rad. Frame: world, z up; the floor of the bounds is z = 0.
//
// Same seed and parameters => the same scene on every platform (own uniform draws from
// std::mt19937_64, whose sequence the C++ standard fixes).

#include <map>
#include <string>
#include <vector>

#include "ompl_kino_ro/scenes/scene.h"

namespace ompl_kino_ro::scenes {

/// Start/goal rule of the front-end benchmark (docs/reference.md §10.2): start (start_x + b, start_y, z),
/// goal (goal_x + b, goal_y, z), b ~ U(-offset_range, offset_range) drawn from the seed.
/// Obstacles keep `clear_radius` (plus the robot radius) away from every start/goal that any b
/// could give, so a benchmark may redraw b freely.
struct StartGoalParams {
  double start_x = -5.0, start_y = -30.0;
  double goal_x = 5.0, goal_y = 30.0;
  double z = 1.2;
  double offset_range = 1.0;
  double clear_radius = 1.0;
};

/// Forest (F.): pillars (square cross-section, random yaw, Halton-placed) and elliptic rings
/// (chains of small spheres spaced 1.5 radii apart, so the tube is 0.10-0.15 m thick). Bounds x in [-width/2, width/2],
/// y in [-length/2, length/2], z in [0, height]; obstacles fill the central forest_length of y (docs/scene-format.md:
/// the authors' 55 m forest does not hold the +-30 m starts, so the bounds are their 70 m planning map around the
/// 55 m forest).
struct ForestParams {
  double width = 18.0, length = 70.0, height = 3.5;
  double forest_length = 55.0;
  int pillars = 70;
  double pillar_side_min = 0.4, pillar_side_max = 2.0;
  double pillar_clearance = 2.0;  ///< pillars stay this far from start/goal (m)
  int rings = 60;
  double ring_scale_min = 0.6, ring_scale_max = 2.0;  ///< R
  double ring_axis_min = 0.5, ring_axis_max = 2.0;    ///< semi-axes a R, b R
  double ring_thickness = 0.15;                       ///< sphere diameter (m); 0.1 m between spheres
  double ring_z_min = 1.0, ring_z_max = 2.5;          ///< ring centre height (m)
  double ring_pillar_gap = 1.0;                       ///< pillars stay this far from rings (m)
  double robot_radius = 0.3, resolution = 0.1;
  /// 1: solid slabs below z = 0 and above z = height, so the robot sphere keeps its radius from
  /// the floor and the ceiling (0, the default as in the reference benchmark: only the sphere's
  /// centre must stay inside the bounds).
  int floor_ceiling = 0;
  StartGoalParams start_goal;
};

/// Cave (C.): 3-D Perlin noise (perlin_noise.h) on a voxel grid, thresholded so a `fill`
/// fraction of voxels is occupied (as mockamap does), obstacles = voxel cubes (merged into
/// boxes). Start and goal are carved free, and the generator guarantees they are connected for
/// the robot sphere: a flood fill over the cells with a certified free ball; if they are not
/// connected, it carves along the least-obstructed cell path.
struct CaveParams {
  double width = 18.0, length = 70.0, height = 3.5;
  double voxel = 0.1;         ///< voxel edge (m)
  double fill = 0.12;         ///< occupied fraction before carving
  double feature_size = 2.0;  ///< noise wavelength (m)
  int octaves = 2;
  double persistence = 0.5;  ///< amplitude ratio between octaves
  double robot_radius = 0.3, resolution = 0.1;
  StartGoalParams start_goal;
};

/// Corridor with walls (W.): `walls` walls across y, `wall_thickness` thick, each split by `gaps`
/// gaps of `gap_width` at random positions (block lengths min + allo Dirichlet(1..1),
/// docs/reference.md §10.1). Walls span the full height; the end blocks run past the side bounds.
struct CorridorParams {
  double width = 16.0, length = 70.0, height = 3.5;
  int walls = 3;
  double wall_thickness = 2.5;
  int gaps = 4;
  double gap_width = 0.75;
  double end_blank = 1.5;
  double robot_radius = 0.3, resolution = 0.1;
  int floor_ceiling = 0;  ///< as ForestParams::floor_ceiling
  StartGoalParams start_goal;
};

/// The convergence box (docs/reference.md §10.1): 30 x 30 x 3.5 m, 2 walls 0.5 m thick with 20 gaps of
/// 0.75 m; start (12, -12, z) -> goal (-12, 12, z).
struct WallsParams {
  double width = 30.0, length = 30.0, height = 3.5;
  int walls = 2;
  double wall_thickness = 0.5;
  int gaps = 20;
  double gap_width = 0.75;
  double end_blank = 1.5;
  double start_x = 12.0, start_y = -12.0, goal_x = -12.0, goal_y = 12.0, z = 1.2;
  double robot_radius = 0.3, resolution = 0.1;
  int floor_ceiling = 0;  ///< as ForestParams::floor_ceiling
};

Scene makeForest(const ForestParams& p, unsigned long seed);
Scene makeCave(const CaveParams& p, unsigned long seed);
Scene makeCorridor(const CorridorParams& p, unsigned long seed);
Scene makeWalls(const WallsParams& p, unsigned long seed);

/// The scene types: {"forest", "cave", "corridor", "walls"}.
const std::vector<std::string>& sceneTypes();

/// A built-in scene with default parameters, or with `overrides` (keys as in
/// Scene::parameters, e.g. {"pillars", 100}, {"start_goal.z", 1.5}). Throws
/// std::invalid_argument for an unknown type, an unknown key (the message lists the valid
/// ones) or an invalid value.
Scene makeScene(const std::string& type, unsigned long seed, const std::map<std::string, double>& overrides = {});

/// The parameter keys and default values of a scene type.
std::map<std::string, double> defaultParameters(const std::string& type);

}  // namespace ompl_kino_ro::scenes
