#include "planners/position_index.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace ompl_kino_ro::planners {

PositionIndex::PositionIndex(const collision::Bounds& bounds, double cell_size) : origin_(bounds.min) {
  if (!(cell_size > 0 && std::isfinite(cell_size))) throw std::invalid_argument("PositionIndex: cell size must be > 0");
  inv_cell_ = 1.0 / cell_size;
  const Eigen::Vector3d extent = bounds.size();
  for (int k = 0; k < 3; ++k) {
    const double n = std::ceil(std::max(extent[k], 0.0) * inv_cell_);
    if (!(n < 4096)) throw std::invalid_argument("PositionIndex: too many cells");
    dims_[k] = std::max(1, static_cast<int>(n));
  }
  cells_.resize(static_cast<std::size_t>(dims_.x()) * dims_.y() * dims_.z());
}

Eigen::Vector3i PositionIndex::cellOf(const Eigen::Vector3d& p) const {
  Eigen::Vector3i c;
  for (int k = 0; k < 3; ++k) {
    const double f = std::floor((p[k] - origin_[k]) * inv_cell_);
    c[k] = static_cast<int>(std::clamp(f, 0.0, static_cast<double>(dims_[k] - 1)));
  }
  return c;
}

void PositionIndex::insert(const Eigen::Vector3d& p, std::uint32_t id) {
  const Eigen::Vector3i c = cellOf(p);
  cells_[index(c.x(), c.y(), c.z())].push_back(id);
  ++size_;
}

bool PositionIndex::erase(const Eigen::Vector3d& p, std::uint32_t id) {
  const Eigen::Vector3i c = cellOf(p);
  std::vector<std::uint32_t>& cell = cells_[index(c.x(), c.y(), c.z())];
  const auto it = std::find(cell.begin(), cell.end(), id);
  if (it == cell.end()) return false;
  *it = cell.back();  // the order within a cell is not kept
  cell.pop_back();
  --size_;
  return true;
}

void PositionIndex::clear() {
  for (auto& c : cells_) c.clear();
  size_ = 0;
}

}  // namespace ompl_kino_ro::planners
