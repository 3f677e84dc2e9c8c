#pragma once
// A fast geometric guide for the sampler (algorithm-notes §5.2a: the reference uses a lattice-PRM
// path; here a weighted A* on a coarse 26-connected grid, then line-of-sight shortcutting).
//
// A cell is passable if the robot sphere at its centre has clearance > -cell·√3/2, i.e. if some
// point of the cell could be free (clearance is 1-Lipschitz): narrow passages stay connected at any
// cell size. The guide only biases sampling, so it need not be collision-free itself.

#include <Eigen/Core>
#include <vector>

#include "ompl_kino_ro/world/world.h"

namespace ompl_kino_ro::planners {

struct GuideOptions {
  double cell_size_m = 0.25;      ///< grid cell (m); 0.1-0.5 is sensible
  double heuristic_weight = 2.0;  ///< weighted A* (>= 1; 1 = optimal on the grid)
  double min_clearance_m =
      0.0;  ///< a cell is passable if its centre has at least this clearance (m, robot radius excluded)
  double max_time_s = 0.25;  ///< give up after this (the planner then samples without a guide)
};

struct GuideResult {
  bool found = false;
  std::vector<Eigen::Vector3d> waypoints;  ///< start, corners..., goal (shortcut polyline)
  std::size_t expansions = 0;
  double time_s = 0.0;
};

GuideResult findGuidePath(const world::World& world, const Eigen::Vector3d& start, const Eigen::Vector3d& goal,
                          const GuideOptions& options = {});

}  // namespace ompl_kino_ro::planners
