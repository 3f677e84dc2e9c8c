#pragma once
// Internal: A fast geometric guide for the sampler (the authors' code uses a lattice-PRM
// path; here a weighted A* on a coarse 26-connected grid, then line-of-sight shortcutting).
//
// Two passes: first a cell is passable if the robot sphere at its centre has clearance >
// min_clearance_m (a guide through gaps the robot fits; an optimistic guide through gaps it cannot
// pass stalled the tree in the forest). If that finds no path (a passage narrower than a cell can
// hide between free centres), a cell is passable if some point of it could be free (clearance >
// -cell·√3/2; clearance is 1-Lipschitz), which keeps every real passage connected at any cell size.
// The guide only biases sampling, so it need not be collision-free itself.

#include <Eigen/Core>
#include <functional>
#include <vector>

#include "ompl_kino_ro/collision/world.h"
#include "ompl_kino_ro/planners/kino_rrt_star_options.h"

namespace ompl_kino_ro::planners {

struct GuideResult {
  bool found = false;
  bool relaxed = false;                    ///< found (or not) by the second, relaxed pass
  std::vector<Eigen::Vector3d> waypoints;  ///< start, corners..., goal (shortcut polyline)
  std::size_t expansions = 0;
  double time_s = 0.0;
};

/// Stops (found = false) after options.max_time_s (an infinite one never reads the clock), after
/// options.max_expansions (the strict pass may use half of them, the relaxed pass the rest), or when
/// `should_stop` returns true (asked every 256 expansions: the planner's termination condition).
GuideResult findGuidePath(const collision::World& world, const Eigen::Vector3d& start, const Eigen::Vector3d& goal,
                          const GuideOptions& options = {}, const std::function<bool()>& should_stop = {});

}  // namespace ompl_kino_ro::planners
