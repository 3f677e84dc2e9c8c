// Dense voxel bitmap and its greedy exact box decomposition.
#include "collision/voxel_map.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace ompl_kino_ro::collision {
namespace {

// Word-wise tests and clears of bit ranges [b, b + n).
bool allSet(const std::vector<std::uint64_t>& w, std::uint64_t b, std::uint64_t n) {
  while (n > 0) {
    const std::uint64_t off = b & 63, take = std::min<std::uint64_t>(n, 64 - off);
    const std::uint64_t mask = (take == 64 ? ~std::uint64_t{0} : ((std::uint64_t{1} << take) - 1)) << off;
    if ((w[b >> 6] & mask) != mask) return false;
    b += take;
    n -= take;
  }
  return true;
}

// Applies op(word, mask) to the words covering the bit range [b, b + n).
template <typename Op>
void forRange(std::vector<std::uint64_t>& w, std::uint64_t b, std::uint64_t n, Op op) {
  while (n > 0) {
    const std::uint64_t off = b & 63, take = std::min<std::uint64_t>(n, 64 - off);
    const std::uint64_t mask = (take == 64 ? ~std::uint64_t{0} : ((std::uint64_t{1} << take) - 1)) << off;
    op(w[b >> 6], mask);
    b += take;
    n -= take;
  }
}

void clearRange(std::vector<std::uint64_t>& w, std::uint64_t b, std::uint64_t n) {
  forRange(w, b, n, [](std::uint64_t& word, std::uint64_t mask) { word &= ~mask; });
}

}  // namespace

VoxelMap::VoxelMap(const Eigen::Vector3d& origin, double voxel_size, long nx, long ny, long nz)
    : origin_(origin), size_(voxel_size), nx_(nx), ny_(ny), nz_(nz) {
  if (!origin.allFinite()) throw std::invalid_argument("voxel map origin must be finite");
  if (!std::isfinite(voxel_size) || !(voxel_size > 0.0) || voxel_size > 1000.0) {
    std::ostringstream s;
    s << "voxel size " << voxel_size << " m is not in (0, 1000]";
    throw std::invalid_argument(s.str());
  }
  const double total = static_cast<double>(nx) * static_cast<double>(ny) * static_cast<double>(nz);
  if (nx < 1 || ny < 1 || nz < 1 || total > kMaxVoxels) {
    std::ostringstream s;
    s << "voxel grid of " << nx << " x " << ny << " x " << nz << " = " << total << " voxels (limit " << kMaxVoxels
      << ")";
    throw std::invalid_argument(s.str());
  }
  bits_.assign((static_cast<std::uint64_t>(total) + 63) / 64, 0);
}

void VoxelMap::setRun(long i, long j, long k, long n) {
  forRange(bits_, bit(i, j, k), static_cast<std::uint64_t>(n),
           [](std::uint64_t& word, std::uint64_t mask) { word |= mask; });
}

void VoxelMap::setPoint(const Eigen::Vector3d& p) {
  const Eigen::Vector3d f = (p - origin_) / size_;
  if (!(f.x() >= 0 && f.y() >= 0 && f.z() >= 0 && f.x() < nx_ && f.y() < ny_ && f.z() < nz_)) return;
  set(static_cast<long>(f.x()), static_cast<long>(f.y()), static_cast<long>(f.z()));
}

std::uint64_t VoxelMap::count() const {
  std::uint64_t c = 0;
  for (const std::uint64_t w : bits_) c += static_cast<std::uint64_t>(__builtin_popcountll(w));
  return c;
}

std::vector<Obstacle> VoxelMap::toBoxes() const {
  std::vector<std::uint64_t> work = bits_;
  std::vector<Obstacle> out;
  const std::uint64_t sx = static_cast<std::uint64_t>(nx_), sxy = sx * static_cast<std::uint64_t>(ny_);
  for (std::size_t wi = 0; wi < work.size(); ++wi) {
    while (work[wi] != 0) {
      const std::uint64_t b = wi * 64 + static_cast<std::uint64_t>(__builtin_ctzll(work[wi]));
      const long i = static_cast<long>(b % sx), j = static_cast<long>((b / sx) % static_cast<std::uint64_t>(ny_)),
                 k = static_cast<long>(b / sxy);
      // Grow along x, then whole rows along y, then whole rectangles along z.
      long len = 1;
      while (i + len < nx_ && allSet(work, b + static_cast<std::uint64_t>(len), 1)) ++len;
      const auto ulen = static_cast<std::uint64_t>(len);
      long rows = 1;
      while (j + rows < ny_ && allSet(work, b + static_cast<std::uint64_t>(rows) * sx, ulen)) ++rows;
      long slabs = 1;
      for (bool ok = true; ok && k + slabs < nz_;) {
        for (long r = 0; ok && r < rows; ++r)
          ok = allSet(work, b + static_cast<std::uint64_t>(slabs) * sxy + static_cast<std::uint64_t>(r) * sx, ulen);
        if (ok) ++slabs;
      }
      for (long s = 0; s < slabs; ++s)
        for (long r = 0; r < rows; ++r)
          clearRange(work, b + static_cast<std::uint64_t>(s) * sxy + static_cast<std::uint64_t>(r) * sx, ulen);
      const Eigen::Vector3d lo = origin_ + size_ * Eigen::Vector3d(i, j, k);
      const Eigen::Vector3d ext = size_ * Eigen::Vector3d(len, rows, slabs);
      out.push_back(Obstacle::box(lo + 0.5 * ext, ext));
    }
  }
  return out;
}

}  // namespace ompl_kino_ro::collision
