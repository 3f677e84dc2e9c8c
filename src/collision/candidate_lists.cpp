// Per-block candidate lists (CSR layout): a count pass, a fill pass, then a sort by gap.
#include "candidate_lists.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace ompl_kino_ro::collision::detail {
namespace {

// Float not above x (x >= 0), so a stored gap stays a lower bound.
float floatBelow(double x) {
  float f = static_cast<float>(x);
  if (static_cast<double>(f) > x) f = std::nextafter(f, 0.0f);
  return f;
}

}  // namespace

void CandidateLists::build(const GridInfo& grid, const std::vector<Primitive>& prims, double range) {
  if (prims.size() > 0xFFFFFFF0u) throw std::invalid_argument("too many obstacles (more than 2^32)");
  range_ = range;
  const int cells = 1 << kBlockShift;
  const double bs = cells * grid.resolution;  // block edge (m)
  nbx_ = static_cast<std::size_t>((grid.nx + cells - 1) / cells);
  nby_ = static_cast<std::size_t>((grid.ny + cells - 1) / cells);
  nbz_ = static_cast<std::size_t>((grid.nz + cells - 1) / cells);
  const std::size_t nb[3] = {nbx_, nby_, nbz_};
  const double range2 = range * range;

  // Visits (block, gap) for every block whose box lies within `range` of the primitive's AABB.
  auto forEachBlock = [&](const Primitive& p, auto&& visit) {
    long lo[3], hi[3];
    for (int k = 0; k < 3; ++k) {
      lo[k] = std::max(0L, static_cast<long>(std::floor((p.aabb.lo[k] - range - grid.origin[k]) / bs)));
      hi[k] = std::min(static_cast<long>(nb[k]) - 1,
                       static_cast<long>(std::floor((p.aabb.hi[k] + range - grid.origin[k]) / bs)));
      if (lo[k] > hi[k]) return;
    }
    for (long bz = lo[2]; bz <= hi[2]; ++bz)
      for (long by = lo[1]; by <= hi[1]; ++by)
        for (long bx = lo[0]; bx <= hi[0]; ++bx) {
          const long b[3] = {bx, by, bz};
          double g2 = 0.0;
          for (int k = 0; k < 3; ++k) {
            const double blo = grid.origin[k] + bs * static_cast<double>(b[k]), bhi = blo + bs;
            const double e = std::max({p.aabb.lo[k] - bhi, blo - p.aabb.hi[k], 0.0});
            g2 += e * e;
          }
          if (g2 > range2) continue;
          visit(static_cast<std::size_t>(bx) +
                    nbx_ * (static_cast<std::size_t>(by) + nby_ * static_cast<std::size_t>(bz)),
                std::sqrt(g2));
        }
  };

  const std::size_t blocks = nbx_ * nby_ * nbz_;
  std::vector<std::uint32_t> count(blocks + 1, 0);
  std::size_t total = 0;
  for (const Primitive& p : prims)
    forEachBlock(p, [&](std::size_t b, double) {
      ++count[b];
      ++total;
    });
  if (total > 0xFFFFFFF0u) throw std::invalid_argument("candidate lists too large (more than 2^32 entries)");
  offsets_.assign(blocks + 1, 0);
  for (std::size_t b = 0; b < blocks; ++b) offsets_[b + 1] = offsets_[b] + count[b];
  entries_.resize(total);
  std::vector<std::uint32_t> fill(offsets_.begin(), offsets_.end() - 1);
  for (std::size_t i = 0; i < prims.size(); ++i)
    forEachBlock(prims[i], [&](std::size_t b, double gap) {
      entries_[fill[b]++] = Candidate{static_cast<std::uint32_t>(i), floatBelow(gap)};
    });
  for (std::size_t b = 0; b < blocks; ++b)
    std::sort(entries_.begin() + offsets_[b], entries_.begin() + offsets_[b + 1],
              [](const Candidate& a, const Candidate& c) { return a.gap < c.gap || (a.gap == c.gap && a.id < c.id); });
}

void CandidateLists::computeBlockNearest(const GridInfo& grid,
                                         const std::function<long(const Eigen::Vector3d&)>& nearest) {
  const double bs = (1 << kBlockShift) * grid.resolution;
  nearest_.assign(nbx_ * nby_ * nbz_, kNone);
  for (std::size_t bz = 0; bz < nbz_; ++bz)
    for (std::size_t by = 0; by < nby_; ++by)
      for (std::size_t bx = 0; bx < nbx_; ++bx) {
        const Eigen::Vector3d c = grid.origin + bs * Eigen::Vector3d(bx + 0.5, by + 0.5, bz + 0.5);
        const long id = nearest(c);
        if (id >= 0) nearest_[bx + nbx_ * (by + nby_ * bz)] = static_cast<std::uint32_t>(id);
      }
}

}  // namespace ompl_kino_ro::collision::detail
