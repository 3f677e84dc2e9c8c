#pragma once
// Local grid A* between the two free ends of a collision (paper §III-D).
//
// A lattice of step `resolution` anchored at the start point, 26-connected, edge cost = Euclidean
// step, heuristic = 3-D octile distance × heuristic_weight (default 1 + 1e-4: the reference's
// tie-breaker), free test =
// World::isFree at the lattice point. The search stays inside the box spanned by start and goal
// padded by `window_margin_m` (and the scene bounds), and stops after `max_expansions` nodes or
// `max_time_s` wall-clock seconds, whichever comes first (the reference has only a 1 ms clock
// limit; the expansion budget keeps seeded runs reproducible on a loaded machine).
// Scratch memory is thread_local and reused, so a search allocates nothing in steady state and
// concurrent searches from different threads are independent.

#include <Eigen/Core>
#include <vector>

#include "ompl_kino_ro/collision/world.h"

namespace ompl_kino_ro::optimization {

struct GridAstarOptions {
  /// Lattice step (m); <= 0 means the world's resolution. Sensible: 0.05-0.2.
  double resolution_m = 0.0;
  /// Padding (m) of the search box around start and goal. Sensible: 0.5-2.
  double window_margin_m = 1.0;
  /// Node expansion budget (deterministic bound on the work).
  int max_expansions = 20000;
  /// Wall-clock limit (s); <= 0 disables it. The reference uses 1 ms.
  double max_time_s = 1e-3;
  /// Heuristic factor: 1.0001 is the reference's tie-breaker (optimal paths); > 1 trades path
  /// length for far fewer expansions (weighted A*: the path costs at most this factor times the
  /// optimum). Sensible: 1.0001-3.
  double heuristic_weight = 1.0001;
  /// A lattice point counts as free only with at least this clearance (m, World::clearance);
  /// 0 = World::isFree alone. With clearance >= step·√3/2 the straight moves between free
  /// lattice points are free too.
  double min_clearance_m = 0.0;

  /// Throws std::invalid_argument unless heuristic_weight >= 1 (the lattice step is checked by
  /// gridAstar(), where the world's resolution is known).
  void validate() const;
};

struct GridAstarResult {
  bool found = false;
  int expansions = 0;
  /// Lattice points from start to the goal's neighbourhood, then the goal itself (m).
  std::vector<Eigen::Vector3d> path;
};

/// A* from `start` to `goal` (both should be free). The goal is reached at any free lattice point
/// within one lattice step (Chebyshev) of it. Throws std::invalid_argument on non-finite input.
GridAstarResult gridAstar(const collision::World& world, const Eigen::Vector3d& start, const Eigen::Vector3d& goal,
                          const GridAstarOptions& options = {});

}  // namespace ompl_kino_ro::optimization
