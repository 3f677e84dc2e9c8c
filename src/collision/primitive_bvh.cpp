// Static BVH over primitive AABBs: median split on the longest axis of the centroid box.
#include "primitive_bvh.h"

#include <algorithm>
#include <limits>

namespace ompl_kino_ro::collision::detail {
namespace {

constexpr std::uint32_t kLeafSize = 4;

}  // namespace

void PrimitiveBvh::build(const std::vector<Primitive>& prims) {
  nodes_.clear();
  order_.resize(prims.size());
  for (std::uint32_t i = 0; i < order_.size(); ++i) order_[i] = i;
  if (!prims.empty()) {
    nodes_.reserve(2 * prims.size() / kLeafSize + 2);
    buildNode(prims, 0, static_cast<std::uint32_t>(prims.size()));
  }
}

std::uint32_t PrimitiveBvh::buildNode(const std::vector<Primitive>& prims, std::uint32_t begin, std::uint32_t end) {
  const auto self = static_cast<std::uint32_t>(nodes_.size());
  nodes_.emplace_back();
  Aabb box{Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity()),
           Eigen::Vector3d::Constant(-std::numeric_limits<double>::infinity())};
  Eigen::Vector3d cmin = box.lo, cmax = box.hi;
  for (std::uint32_t i = begin; i < end; ++i) {
    const Aabb& b = prims[order_[i]].aabb;
    box.lo = box.lo.cwiseMin(b.lo);
    box.hi = box.hi.cwiseMax(b.hi);
    const Eigen::Vector3d c = 0.5 * (b.lo + b.hi);
    cmin = cmin.cwiseMin(c);
    cmax = cmax.cwiseMax(c);
  }
  nodes_[self].box = box;
  if (end - begin <= kLeafSize) {
    nodes_[self].first = begin;
    nodes_[self].count = end - begin;
    return self;
  }
  int axis = 0;
  (cmax - cmin).maxCoeff(&axis);
  const std::uint32_t mid = begin + (end - begin) / 2;
  std::nth_element(
      order_.begin() + begin, order_.begin() + mid, order_.begin() + end, [&](std::uint32_t a, std::uint32_t b) {
        return prims[a].aabb.lo[axis] + prims[a].aabb.hi[axis] < prims[b].aabb.lo[axis] + prims[b].aabb.hi[axis];
      });
  buildNode(prims, begin, mid);  // left child = self + 1
  const std::uint32_t right = buildNode(prims, mid, end);
  nodes_[self].first = right;
  nodes_[self].count = 0;
  return self;
}

double PrimitiveBvh::nearest(const std::vector<Primitive>& prims, const Eigen::Vector3d& p, long& index,
                             double best2) const {
  index = -1;
  if (nodes_.empty()) return best2;
  std::uint32_t stack[64];
  int top = 0;
  stack[top++] = 0;
  while (top > 0) {
    const Node& n = nodes_[stack[--top]];
    if (n.box.squaredDistance(p) >= best2) continue;
    if (n.count > 0) {
      for (std::uint32_t i = n.first; i < n.first + n.count; ++i) {
        const std::uint32_t id = order_[i];
        if (prims[id].aabb.squaredDistance(p) >= best2) continue;
        const double d2 = prims[id].squaredDistance(p);
        if (d2 < best2) {
          best2 = d2;
          index = static_cast<long>(id);
        }
      }
      continue;
    }
    // Push the farther child first so the nearer one is visited next.
    const std::uint32_t left = static_cast<std::uint32_t>(&n - nodes_.data()) + 1, right = n.first;
    const double dl = nodes_[left].box.squaredDistance(p), dr = nodes_[right].box.squaredDistance(p);
    if (top + 2 > 64) continue;  // cannot happen: depth <= log2(2^32 / 4) + 1
    if (dl < dr) {
      stack[top++] = right;
      stack[top++] = left;
    } else {
      stack[top++] = left;
      stack[top++] = right;
    }
  }
  return best2;
}

}  // namespace ompl_kino_ro::collision::detail
