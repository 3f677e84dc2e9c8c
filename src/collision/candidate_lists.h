#pragma once
// Internal: per-block lists of the primitives that can matter for a point in the block.
//
// The grid is cut into blocks of kBlockCells^3 cells. A block lists every primitive whose AABB
// comes within `range` of the block box, with that box-to-AABB gap, sorted by gap. For a point p
// in the block and a listed primitive O, d_O(p) >= dist(p, AABB_O) >= gap, so a scan can stop at
// the first gap that cannot beat the best distance so far; and a primitive missing from the list
// is farther than `range` from p.

#include <cstddef>
#include <cstdint>
#include <functional>
#include <vector>

#include "primitive.h"

namespace ompl_kino_ro::collision::detail {

struct Candidate {
  std::uint32_t id;  ///< index into the primitive array
  float gap;         ///< lower bound (m) on the distance from any point of the block to the primitive
};

class CandidateLists {
 public:
  static constexpr int kBlockShift = 3;  ///< blocks of 8 x 8 x 8 cells

  void build(const GridInfo& grid, const std::vector<Primitive>& prims, double range);

  double range() const { return range_; }
  std::size_t bytes() const {
    return entries_.size() * sizeof(Candidate) + (offsets_.size() + nearest_.size()) * sizeof(std::uint32_t);
  }
  std::size_t entryCount() const { return entries_.size(); }

  /// Records, per block, the primitive nearest to the block centre (`nearest(centre)`, -1 for
  /// none): a good first guess for exact nearest-obstacle searches from the block.
  void computeBlockNearest(const GridInfo& grid, const std::function<long(const Eigen::Vector3d&)>& nearest);
  /// The primitive nearest to the centre of the block holding cell (ix, iy, iz), or -1.
  long blockNearest(int ix, int iy, int iz) const {
    const std::uint32_t v = nearest_[block(ix, iy, iz)];
    return v == kNone ? -1 : static_cast<long>(v);
  }

  /// Candidates of the block holding cell (ix, iy, iz), sorted by gap.
  const Candidate* begin(int ix, int iy, int iz) const { return entries_.data() + offsets_[block(ix, iy, iz)]; }
  const Candidate* end(int ix, int iy, int iz) const { return entries_.data() + offsets_[block(ix, iy, iz) + 1]; }

 private:
  std::size_t block(int ix, int iy, int iz) const {
    return static_cast<std::size_t>(ix >> kBlockShift) +
           nbx_ * (static_cast<std::size_t>(iy >> kBlockShift) + nby_ * static_cast<std::size_t>(iz >> kBlockShift));
  }

  static constexpr std::uint32_t kNone = 0xFFFFFFFFu;
  std::size_t nbx_ = 0, nby_ = 0, nbz_ = 0;
  std::vector<std::uint32_t> nearest_;
  double range_ = 0.0;
  std::vector<std::uint32_t> offsets_;
  std::vector<Candidate> entries_;
};

}  // namespace ompl_kino_ro::collision::detail
