#pragma once
// Internal: kinodynamic shortcutting of the best solution, an anytime local improvement of kRRT*
// (like rewiring, but along the solution instead of around a new sample).
//
// Every state of the best trajectory is a valid full state (p, v, a) reachable at the
// trajectory's cost-to-come. A shortcut picks two of them, x(t1) and x(t2) with t1 < t2 (each a
// tree node on the path or an interior state of a path edge), and steers x(t1) -> x(t2) with the
// optimal-time steer. If that edge satisfies the limits, is collision-free (the planner's own edge
// test, EdgeConnector::connect) and costs less than the stretch [t1, t2] it replaces, the planner
// splices it into the tree as nodes and edges (splitting the path edges at interior states), so
// the cost-to-come of every descendant drops and later samples and rewires build on it.
//
// Where: the span t2 - t1 is log-uniform in [min_span_s, D] (D = the path's duration) and t1
// uniform in [0, D - span]; each end snaps to the nearest path node with probability
// node_snap_probability (the goal among them), so shortcuts between nodes and into the goal are
// tried as well as between interior states. Long spans replace the most but collide most often;
// the log-uniform span gives every scale the same share.
//
// Clearance: a shortcut pulls the path taut around obstacles, so its edges would end up touching
// them (clearance ~0, which the edge test accepts and the independent check, with its 1e-6 m
// contact tolerance, may not), and the back-end refiners would have no room left. A shortcut
// edge must therefore keep a clearance of at least options.min_clearance_m (parameter
// `shortcut_clearance`; the checker's 1 mm step is added on top).
//
// This only ever replaces a stretch of the path by a cheaper feasible one, so the tree stays a
// tree of feasible edges with exact costs; it adds no sample and removes none, which is why it
// leaves probabilistic completeness and asymptotic optimality untouched (docs/planner.md §
// Convergence).

#include <memory>
#include <random>
#include <vector>

#include "ompl_kino_ro/collision/trajectory_checker.h"
#include "ompl_kino_ro/collision/world.h"
#include "ompl_kino_ro/core/piecewise_trajectory.h"
#include "ompl_kino_ro/dynamics/triple_integrator.h"
#include "ompl_kino_ro/planners/kino_rrt_star_options.h"
#include "planners/edge_connector.h"
#include "planners/kino_tree.h"

namespace ompl_kino_ro::planners {

/// A state on the tree path: on the edge parent(child) -> child at local time `t` in [0, T] of
/// that edge (t = T: the node `child` itself), with its cost-to-come.
struct PathPoint {
  TreeNode* child = nullptr;
  double t = 0.0;
  bool at_node = false;  ///< the state is `child` itself (t = T); no edge split needed
  double time = 0.0;     ///< global time on the path (s)
  dynamics::KinoState x;
  double cost = 0.0;
};

/// A feasible edge from one path point to a later one (at least min_span_s later), cheaper than
/// the path between them.
struct Shortcut {
  PathPoint from, to;
  Edge edge;
};

/// The part of `t` on global times [t0, t1] (0 <= t0 < t1 <= duration), re-expanded to start at 0.
core::PiecewiseTrajectory subTrajectory(const core::PiecewiseTrajectory& t, double t0, double t1);

class SolutionShortcutter {
 public:
  SolutionShortcutter(std::shared_ptr<const collision::World> world, const SolutionShortcutOptions& options);

  /// One attempt on the tree path root -> `goal`: draws two path points, steers between them and
  /// returns true with `out` filled if the edge is feasible and cheaper than the stretch it replaces.
  bool propose(TreeNode* goal, EdgeConnector& connector, double rho, std::mt19937_64& rng, Shortcut& out);

 private:
  /// The path point at global time `time` (snapped to a node if `snap`).
  PathPoint pointAt(double time, bool snap, double rho) const;

  collision::TrajectoryChecker checker_;
  SolutionShortcutOptions options_;
  std::vector<TreeNode*> path_;     // scratch: the path's nodes after the root, in order
  std::vector<double> node_times_;  // scratch: global time of each path_ node (s)
};

}  // namespace ompl_kino_ro::planners
