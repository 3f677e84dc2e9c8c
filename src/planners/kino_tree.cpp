#include "planners/kino_tree.h"

#include <algorithm>

namespace ompl_kino_ro::planners {

TreeNode* KinoTree::addRoot(const dynamics::KinoState& x) {
  TreeNode& n = nodes_.emplace_back();
  n.x = x;
  n.id = static_cast<std::uint32_t>(nodes_.size() - 1);
  return &n;
}

TreeNode* KinoTree::add(const dynamics::KinoState& x, TreeNode* parent, Edge edge, bool goal) {
  TreeNode& n = nodes_.emplace_back();
  n.x = x;
  n.id = static_cast<std::uint32_t>(nodes_.size() - 1);
  n.parent = parent;
  n.cost = parent->cost + edge.cost;
  n.edge = std::move(edge);
  n.goal = goal;
  parent->children.push_back(&n);
  return &n;
}

void KinoTree::reparent(TreeNode* node, TreeNode* parent, Edge edge) {
  if (node->parent) {
    auto& siblings = node->parent->children;
    siblings.erase(std::remove(siblings.begin(), siblings.end(), node), siblings.end());
  }
  const double delta = parent->cost + edge.cost - node->cost;
  node->parent = parent;
  node->edge = std::move(edge);
  parent->children.push_back(node);
  // Propagate the change to the whole subtree (iterative DFS).
  std::vector<TreeNode*> stack{node};
  while (!stack.empty()) {
    TreeNode* n = stack.back();
    stack.pop_back();
    n->cost += delta;
    for (TreeNode* c : n->children) stack.push_back(c);
  }
}

core::PiecewiseTrajectory KinoTree::trajectoryTo(const TreeNode* node) const {
  std::vector<const TreeNode*> chain;
  for (const TreeNode* n = node; n && n->parent; n = n->parent) chain.push_back(n);
  core::PiecewiseTrajectory t;
  for (auto it = chain.rbegin(); it != chain.rend(); ++it) t.append((*it)->edge.trajectory);
  return t;
}

}  // namespace ompl_kino_ro::planners
