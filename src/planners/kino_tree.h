#pragma once
// The search tree of the kinodynamic tree planners: nodes with their exact incoming edges, costs
// from the root kept exact on re-parenting (the cost change is propagated to every descendant —
// the reference code leaves them stale), and the trajectory to a node.

#include <cstdint>
#include <deque>
#include <vector>

#include "ompl_kino_ro/core/piecewise_trajectory.h"
#include "ompl_kino_ro/dynamics/triple_integrator.h"
#include "planners/edge_connector.h"

namespace ompl {
namespace base {
class State;
}
}  // namespace ompl

namespace ompl_kino_ro::planners {

struct TreeNode {
  dynamics::KinoState x;
  TreeNode* parent = nullptr;
  std::vector<TreeNode*> children;
  double cost = 0.0;  ///< J from the root
  Edge edge;          ///< parent -> this (empty for a root)
  std::uint32_t id = 0;
  bool goal = false;                     ///< a goal node: never a parent, not in the near-set index
  ::ompl::base::State* state = nullptr;  ///< OMPL copy of x, owned by the planner (for PlannerData)
};

class KinoTree {
 public:
  TreeNode* addRoot(const dynamics::KinoState& x);
  /// A new node under `parent` with cost parent->cost + edge.cost.
  TreeNode* add(const dynamics::KinoState& x, TreeNode* parent, Edge edge, bool goal = false);
  /// Moves `node` under `parent` with a new incoming edge; the cost change reaches every descendant.
  /// The caller guarantees that `parent` is not in node's subtree (true whenever the new cost is
  /// lower, since every edge costs > 0).
  void reparent(TreeNode* node, TreeNode* parent, Edge edge);

  /// The root -> node trajectory (concatenated edges).
  core::PiecewiseTrajectory trajectoryTo(const TreeNode* node) const;

  std::size_t size() const { return nodes_.size(); }
  std::deque<TreeNode>& nodes() { return nodes_; }
  const std::deque<TreeNode>& nodes() const { return nodes_; }
  TreeNode& node(std::uint32_t id) { return nodes_[id]; }
  void clear() { nodes_.clear(); }

 private:
  std::deque<TreeNode> nodes_;  // stable addresses
};

}  // namespace ompl_kino_ro::planners
