// KinoRRTstar: kinodynamic shortcutting of the best solution (solution_shortcut.h), a count-based
// share of the iterations once a solution exists. A shortcut found by SolutionShortcutter is
// spliced in as tree nodes and edges: an interior end state splits its path edge into two exact
// pieces of the same polynomial, so the tree keeps feasible edges with exact costs, and the cost
// drop reaches every descendant through KinoTree::reparent().
#include "ompl_kino_ro/dynamics/trajectory_cost.h"
#include "ompl_kino_ro/planners/kino_rrt_star.h"
#include "planners/kino_tree.h"
#include "planners/solution_shortcut.h"

namespace ompl_kino_ro::planners {

namespace {
// The piece [t0, t1] (local times) of `e` as an edge. The head of a split edge is a shortcut
// piece, not an RO edge; the tail keeps the flag, so the RO edges in the tree stay the same.
Edge edgePiece(const Edge& e, double t0, double t1, bool regional, double rho) {
  Edge piece;
  piece.trajectory = subTrajectory(e.trajectory, t0, t1);
  piece.cost = dynamics::trajectoryCost(piece.trajectory, rho);
  piece.regional = regional;
  return piece;
}
}  // namespace

bool KinoRRTstar::shortcutDue() {
  if (!(options_.shortcut.fraction > 0) || !bestGoal()) return false;
  shortcut_credit_ += options_.shortcut.fraction;
  if (shortcut_credit_ < 1.0) return false;
  shortcut_credit_ -= 1.0;
  return true;
}

void KinoRRTstar::shortcutBestSolution() {
  ++stats_.shortcut_attempts;
  Shortcut s;
  if (!shortcutter_->propose(bestGoal(), *connector_, rho_, rng_, s)) return;
  ++stats_.shortcut_successes;
  std::vector<TreeNode*> added;
  // The start of the shortcut: a path node, or a new node splitting its edge (the head piece).
  TreeNode* from = s.from.child;
  if (!s.from.at_node) {
    from = insert(s.from.x, s.from.child->parent, edgePiece(s.from.child->edge, 0.0, s.from.t, false, rho_));
    added.push_back(from);
  }
  // The end: a path node re-parented onto the shortcut, or a new node at the end of the shortcut
  // that becomes the parent of the rest of its edge (the tail piece).
  TreeNode* to = s.to.child;
  if (s.to.at_node) {
    tree_->reparent(to, from, std::move(s.edge));
  } else {
    const Edge& e = to->edge;
    Edge tail = edgePiece(e, s.to.t, e.trajectory.duration(), e.regional, rho_);
    TreeNode* mid = insert(s.to.x, from, std::move(s.edge));
    tree_->reparent(to, mid, std::move(tail));
    added.push_back(mid);
  }
  // New nodes are like any inserted node: they try the goal and rewire their neighbourhood.
  for (TreeNode* n : added) {
    tryConnectGoal(n);
    if (options_.rewire) rewire(n);
  }
  publishIfImproved();
  followBestSolution();
}

}  // namespace ompl_kino_ro::planners
