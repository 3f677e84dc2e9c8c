#pragma once
// Internal: a static bounding-volume hierarchy over the primitives' AABBs, for exact nearest-
// obstacle queries far from obstacles (beyond the candidate lists' range). Branch and bound:
// children are visited nearest box first, and a subtree is skipped when its box is no closer
// than the best distance so far; distances are the closed forms of primitive.h.

#include <cstdint>
#include <vector>

#include "primitive.h"

namespace ompl_kino_ro::collision::detail {

class PrimitiveBvh {
 public:
  void build(const std::vector<Primitive>& prims);

  /// Squared distance from p to the nearest primitive (+inf without primitives), and its index
  /// (or -1). Only primitives closer than sqrt(best2) are considered.
  double nearest(const std::vector<Primitive>& prims, const Eigen::Vector3d& p, long& index,
                 double best2 = std::numeric_limits<double>::infinity()) const;

  std::size_t bytes() const { return nodes_.size() * sizeof(Node) + order_.size() * sizeof(std::uint32_t); }

 private:
  struct Node {
    Aabb box;
    std::uint32_t first = 0;  ///< leaf: first index into order_; inner: right child (left = this + 1)
    std::uint32_t count = 0;  ///< leaf: number of primitives; inner: 0
  };
  std::uint32_t buildNode(const std::vector<Primitive>& prims, std::uint32_t begin, std::uint32_t end);

  std::vector<Node> nodes_;
  std::vector<std::uint32_t> order_;
};

}  // namespace ompl_kino_ro::collision::detail
