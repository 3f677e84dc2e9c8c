#pragma once
// A dense occupancy bitmap of cubic voxels, and its exact decomposition into boxes.
//
// Voxel (i, j, k) is the cube origin + size [i, i+1) x [j, j+1) x [k, k+1). toBoxes() merges the
// occupied voxels greedily (runs along x, then rows along y, then slabs along z) into
// axis-aligned boxes whose union is exactly the union of the occupied cubes, so distances and
// collisions against the boxes equal those against the voxels, with far fewer FCL objects.

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "ompl_kino_ro/collision/world.h"

namespace ompl_kino_ro::collision {

class VoxelMap {
 public:
  /// Largest map accepted (voxels): 10^9 bits = 125 MB.
  static constexpr double kMaxVoxels = 1e9;

  /// Throws std::invalid_argument for a non-finite origin, a voxel size not in (0, 1000] m, a
  /// count < 1 or a map above kMaxVoxels (the message gives the numbers).
  VoxelMap(const Eigen::Vector3d& origin, double voxel_size, long nx, long ny, long nz);

  const Eigen::Vector3d& origin() const { return origin_; }
  double voxelSize() const { return size_; }
  long nx() const { return nx_; }
  long ny() const { return ny_; }
  long nz() const { return nz_; }

  bool get(long i, long j, long k) const {
    const std::uint64_t b = bit(i, j, k);
    return (bits_[b >> 6] >> (b & 63)) & 1u;
  }
  void set(long i, long j, long k, bool occupied = true) {
    const std::uint64_t b = bit(i, j, k);
    if (occupied)
      bits_[b >> 6] |= std::uint64_t{1} << (b & 63);
    else
      bits_[b >> 6] &= ~(std::uint64_t{1} << (b & 63));
  }
  /// Marks the run of voxels (i, j, k) .. (i + n - 1, j, k), word by word (a pruned octree leaf
  /// of side n fills n² runs instead of n³ single voxels). The run must lie inside the map.
  void setRun(long i, long j, long k, long n);
  /// Marks the voxel holding p (ignored if p lies outside the map).
  void setPoint(const Eigen::Vector3d& p);
  Eigen::Vector3d center(long i, long j, long k) const {
    return origin_ + size_ * Eigen::Vector3d(i + 0.5, j + 0.5, k + 0.5);
  }
  /// Number of occupied voxels.
  std::uint64_t count() const;

  /// Boxes (Obstacle::box, yaw 0) whose union is exactly the occupied voxels.
  std::vector<Obstacle> toBoxes() const;

 private:
  std::uint64_t bit(long i, long j, long k) const {
    return static_cast<std::uint64_t>(i) +
           static_cast<std::uint64_t>(nx_) *
               (static_cast<std::uint64_t>(j) + static_cast<std::uint64_t>(ny_) * static_cast<std::uint64_t>(k));
  }
  Eigen::Vector3d origin_;
  double size_;
  long nx_, ny_, nz_;
  std::vector<std::uint64_t> bits_;
};

}  // namespace ompl_kino_ro::collision
