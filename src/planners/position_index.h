#pragma once
// A uniform grid over positions holding item ids: the spatial index of the near-set queries
// (the authors' code uses a kd-tree over positions, docs/reference.md; a grid is simpler and as fast here, because
// the query radius is a fixed multiple of the cell size and the scene bounds are known).

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "ompl_kino_ro/collision/world.h"

namespace ompl_kino_ro::planners {

class PositionIndex {
 public:
  /// Cells of `cell_size` m over `bounds` (positions outside are clamped into the border cells).
  PositionIndex(const collision::Bounds& bounds, double cell_size);

  void insert(const Eigen::Vector3d& p, std::uint32_t id);
  /// Removes `id`, inserted at `p`; false if it is not there. Costs a scan of its cell.
  bool erase(const Eigen::Vector3d& p, std::uint32_t id);
  void clear();
  std::size_t size() const { return size_; }

  /// Calls f(id) for every id whose cell intersects the axis-aligned box of half-width `radius`
  /// around `center` (a superset of the ball; callers filter by their exact bound).
  template <class F>
  void forEachNear(const Eigen::Vector3d& center, double radius, F&& f) const {
    const Eigen::Vector3i lo = cellOf((center.array() - radius).matrix()),
                          hi = cellOf((center.array() + radius).matrix());
    for (int z = lo.z(); z <= hi.z(); ++z)
      for (int y = lo.y(); y <= hi.y(); ++y)
        for (int x = lo.x(); x <= hi.x(); ++x)
          for (std::uint32_t id : cells_[index(x, y, z)]) f(id);
  }

 private:
  Eigen::Vector3i cellOf(const Eigen::Vector3d& p) const;
  std::size_t index(int x, int y, int z) const {
    return (static_cast<std::size_t>(z) * dims_.y() + static_cast<std::size_t>(y)) * dims_.x() +
           static_cast<std::size_t>(x);
  }

  Eigen::Vector3d origin_;
  double inv_cell_;
  Eigen::Vector3i dims_;
  std::vector<std::vector<std::uint32_t>> cells_;
  std::size_t size_ = 0;
};

}  // namespace ompl_kino_ro::planners
