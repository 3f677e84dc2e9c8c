#pragma once
// Internal: the fast path's distance field. One uint16 per cell holds a certified lower bound
// on the distance D(x_c) from the cell centre x_c to the nearest obstacle, in quanta of
// kQuantum m; near obstacles (D < band cap) the bound is D itself rounded down (so D lies in
// [v q, (v + 1) q)), elsewhere it comes from an EDT (see distance_grid.cpp for the proof).
//
// For a point p in the cell, |d(p) - D(x_c)| <= |p - x_c| (a distance function is 1-Lipschitz),
// which is what lets a single lookup decide "free" or "colliding" away from the radius boundary.

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "huge_page_allocator.h"
#include "primitive.h"

namespace ompl_kino_ro::collision::detail {

class DistanceGrid {
 public:
  static constexpr double kQuantum = 1.0 / 1024.0;  ///< m per stored unit (exact in binary)

  /// Chooses the resolution (>= `resolution`, coarsened to fit `max_cells`), pads the bounds
  /// by the band cap on every side, and builds the field. Throws std::invalid_argument for an
  /// absurd grid (more than 1000 x max_cells at the requested resolution).
  void build(const Bounds& bounds, const std::vector<Primitive>& prims, double robot_radius, double resolution,
             std::size_t max_cells);

  const GridInfo& info() const { return info_; }
  double resolution() const { return info_.resolution; }
  /// Distance (m) below which cell values are exact (rounded down to a quantum).
  double bandCap() const { return cap_; }
  double halfDiagonal() const { return half_diag_; }
  std::size_t bytes() const { return v_.size() * sizeof(std::uint16_t) + free_blocks_.size() * sizeof(std::uint64_t); }

  /// Cell of p; false if p lies outside the grid (or is NaN).
  bool cellOf(const Eigen::Vector3d& p, int& ix, int& iy, int& iz) const {
    const double fx = (p.x() - info_.origin.x()) * inv_h_;
    const double fy = (p.y() - info_.origin.y()) * inv_h_;
    const double fz = (p.z() - info_.origin.z()) * inv_h_;
    if (!(fx >= 0.0 && fy >= 0.0 && fz >= 0.0 && fx < info_.nx && fy < info_.ny && fz < info_.nz)) return false;
    ix = static_cast<int>(fx);
    iy = static_cast<int>(fy);
    iz = static_cast<int>(fz);
    return true;
  }
  std::size_t index(int ix, int iy, int iz) const {
    return static_cast<std::size_t>(ix) +
           static_cast<std::size_t>(info_.nx) *
               (static_cast<std::size_t>(iy) + static_cast<std::size_t>(info_.ny) * static_cast<std::size_t>(iz));
  }
  std::uint16_t value(std::size_t idx) const { return v_[idx]; }
  /// True if every point of every cell in the 4 x 4 x 4-cell block holding cell (ix, iy, iz) is
  /// certified free by the grid (v q - r > delta). A bitmap of a few kB, so the common free-space
  /// query is answered from cache without touching the 2-byte cells.
  bool blockSurelyFree(int ix, int iy, int iz) const {
    const std::size_t b = static_cast<std::size_t>(ix >> 2) +
                          fbx_ * (static_cast<std::size_t>(iy >> 2) + fby_ * static_cast<std::size_t>(iz >> 2));
    return (free_blocks_[b >> 6] >> (b & 63)) & 1u;
  }
  Eigen::Vector3d center(int ix, int iy, int iz) const {
    return info_.origin + info_.resolution * Eigen::Vector3d(ix + 0.5, iy + 0.5, iz + 0.5);
  }

 private:
  void chooseGeometry(const Bounds& bounds, double robot_radius, double resolution, std::size_t max_cells);
  void rasterizeBand(const std::vector<Primitive>& prims);
  void fillFarField(const Bounds& bounds, bool obstacles_leave_grid);
  void markFreeBlocks(double robot_radius);

  GridInfo info_;
  double inv_h_ = 0.0;
  double cap_ = 0.0;
  double half_diag_ = 0.0;
  std::vector<std::uint16_t, HugePageAllocator<std::uint16_t>> v_;
  std::size_t fbx_ = 0, fby_ = 0;
  std::vector<std::uint64_t> free_blocks_;
};

}  // namespace ompl_kino_ro::collision::detail
