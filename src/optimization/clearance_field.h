#pragma once
// Internal (Base 3): a signed Euclidean distance field of the robot's configuration-space
// obstacles, read back by trilinear interpolation with the interpolant's exact gradient. It plays
// the part of the ESDF in B-spline trajectory optimization: built once per world before any
// planning (its build time is reported separately), then cheap to query.
//
// Build: every vertex of a lattice with spacing h (aligned with the world's grid cell centres,
// covering the bounds plus one vertex beyond every face) is marked colliding or free with
// World::isFree (robot sphere vs obstacles, the query point clamped into the bounds, so the bounds
// themselves are no obstacle). One exact squared EDT (Felzenszwalb-Huttenlocher) from the
// colliding vertices next to a free one gives every free vertex the distance D+ to the nearest
// colliding vertex, and every colliding vertex its distance to the collision region's boundary
// layer (within one cell of the distance D- to the nearest free vertex). The field is h (D+ - 1/2)
// on free and -h (D + 1/2) on colliding vertices (in cells: the boundary is taken midway between
// the two kinds). The distance from a free point to the set {clearance <= 0} is exactly its
// clearance (distance to the nearest obstacle minus the robot radius), so the field approximates
// World::clearance outside the obstacles to about one cell, and continues it with negative values
// inside them, so that its gradient points out of the collision region everywhere.
//
// Outside the lattice the field reads +infinity with a zero gradient.

#include <Eigen/Core>
#include <cstddef>
#include <memory>
#include <vector>

#include "ompl_kino_ro/collision/world.h"

namespace ompl_kino_ro::optimization::detail {

class ClearanceField {
 public:
  /// Samples `world` at vertex spacing `resolution_m` (coarsened if the lattice would exceed
  /// `max_vertices`). Throws std::invalid_argument on a non-positive or non-finite resolution or
  /// max_vertices < 8.
  ClearanceField(const collision::World& world, double resolution_m, std::size_t max_vertices);

  /// A field for (world, resolution, max_vertices), shared with every other caller that asked
  /// for the same while a previous result is still alive (keyed by the world's address, checked
  /// against a weak pointer so that a new world at a reused address is not mistaken for it).
  static std::shared_ptr<const ClearanceField> shared(const std::shared_ptr<const collision::World>& world,
                                                      double resolution_m, std::size_t max_vertices);

  /// Interpolated signed clearance (m) at p; `gradient` (may be null) receives its gradient.
  double value(const Eigen::Vector3d& p, Eigen::Vector3d* gradient) const;

  /// The stored value (m) of vertex (ix, iy, iz) and its position.
  double vertexValue(int ix, int iy, int iz) const { return at(ix, iy, iz); }
  Eigen::Vector3d vertex(int ix, int iy, int iz) const { return origin_ + h_ * Eigen::Vector3d(ix, iy, iz); }
  Eigen::Vector3i dimensions() const { return {nx_, ny_, nz_}; }

  double resolution() const { return h_; }
  double buildTimeS() const { return build_time_s_; }
  std::size_t bytes() const { return v_.size() * sizeof(float); }

 private:
  float at(int ix, int iy, int iz) const {
    return v_[static_cast<std::size_t>(ix) +
              static_cast<std::size_t>(nx_) *
                  (static_cast<std::size_t>(iy) + static_cast<std::size_t>(ny_) * static_cast<std::size_t>(iz))];
  }

  Eigen::Vector3d origin_;
  double h_ = 0.0, inv_h_ = 0.0;
  int nx_ = 0, ny_ = 0, nz_ = 0;
  std::vector<float> v_;
  double build_time_s_ = 0.0;
};

}  // namespace ompl_kino_ro::optimization::detail
