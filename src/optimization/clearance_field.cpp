#include "optimization/clearance_field.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <mutex>
#include <stdexcept>
#include <tuple>

#include "collision/squared_edt.h"

namespace ompl_kino_ro::optimization::detail {

ClearanceField::ClearanceField(const collision::World& world, double resolution_m, std::size_t max_vertices) {
  if (!(resolution_m > 0.0) || !std::isfinite(resolution_m))
    throw std::invalid_argument("ClearanceField: resolution must be finite and > 0");
  if (max_vertices < 8) throw std::invalid_argument("ClearanceField: max_vertices must be >= 8");
  const auto t0 = std::chrono::steady_clock::now();
  const collision::Bounds& b = world.bounds();
  const collision::GridInfo& g = world.grid();
  // Lattice: anchored at the world grid's cell centres (where its stored distances make isFree a
  // single lookup), one vertex beyond every bounds face.
  h_ = resolution_m;
  Eigen::Vector3i first, count;
  for (;;) {
    const Eigen::Vector3d anchor = g.resolution > 0.0 ? Eigen::Vector3d(g.origin.array() + 0.5 * h_) : b.min;
    for (int a = 0; a < 3; ++a) {
      first(a) = static_cast<int>(std::floor((b.min(a) - h_ - anchor(a)) / h_));
      const double lo = anchor(a) + first(a) * h_;
      count(a) = static_cast<int>(std::ceil((b.max(a) + h_ - lo) / h_)) + 1;
    }
    origin_ = anchor + h_ * first.cast<double>();
    if (double(count(0)) * count(1) * count(2) <= double(max_vertices)) break;
    h_ *= std::max(1.01, std::cbrt(double(count(0)) * count(1) * count(2) / double(max_vertices)));
  }
  inv_h_ = 1.0 / h_;
  nx_ = count(0);
  ny_ = count(1);
  nz_ = count(2);
  const std::size_t n = static_cast<std::size_t>(nx_) * ny_ * nz_;

  std::vector<std::uint8_t> free(n);
  std::size_t i = 0;
  for (int iz = 0; iz < nz_; ++iz)
    for (int iy = 0; iy < ny_; ++iy)
      for (int ix = 0; ix < nx_; ++ix, ++i) free[i] = world.isFree(vertex(ix, iy, iz).cwiseMax(b.min).cwiseMin(b.max));
  // One transform serves both signs. Seeds: the colliding vertices with a free 6-neighbour. The
  // colliding vertex nearest to a free vertex is always such a seed (its neighbour one step
  // towards the free vertex is nearer, hence free), so free vertices get D+ exactly; a colliding
  // vertex gets a distance within one cell below its D- (each seed has a free neighbour).
  const std::size_t sx = 1, sy = static_cast<std::size_t>(nx_), sz = sy * static_cast<std::size_t>(ny_);
  std::vector<std::uint16_t> d(n, collision::detail::kEdtInfinity);
  i = 0;
  for (int iz = 0; iz < nz_; ++iz)
    for (int iy = 0; iy < ny_; ++iy)
      for (int ix = 0; ix < nx_; ++ix, ++i) {
        if (free[i]) continue;
        const bool seed = (ix > 0 && free[i - sx]) || (ix + 1 < nx_ && free[i + sx]) || (iy > 0 && free[i - sy]) ||
                          (iy + 1 < ny_ && free[i + sy]) || (iz > 0 && free[i - sz]) || (iz + 1 < nz_ && free[i + sz]);
        if (seed) d[i] = 0;
      }
  collision::detail::squaredEdt3d(d, nx_, ny_, nz_);
  // The boundary is taken midway between a seed and its free neighbour: free vertices at
  // h (D+ - 1/2), colliding ones at -h (D + 1/2) (a seed at -h / 2).
  v_.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    const double cells = std::sqrt(double(d[k]));
    v_[k] = static_cast<float>(free[k] ? h_ * (cells - 0.5) : -h_ * (cells + 0.5));
  }
  build_time_s_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

std::shared_ptr<const ClearanceField> ClearanceField::shared(const std::shared_ptr<const collision::World>& world,
                                                             double resolution_m, std::size_t max_vertices) {
  if (!world) throw std::invalid_argument("ClearanceField::shared: null world");
  using Key = std::tuple<const collision::World*, double, std::size_t>;
  struct Entry {
    std::weak_ptr<const collision::World> world;
    std::weak_ptr<const ClearanceField> field;
  };
  static std::mutex mutex;
  static std::map<Key, Entry> cache;
  const std::lock_guard<std::mutex> lock(mutex);
  for (auto it = cache.begin(); it != cache.end();)  // drop entries whose field or world is gone
    it = it->second.field.expired() || it->second.world.expired() ? cache.erase(it) : std::next(it);
  const Key key{world.get(), resolution_m, max_vertices};
  if (auto it = cache.find(key); it != cache.end() && it->second.world.lock() == world)
    if (auto f = it->second.field.lock()) return f;
  auto field = std::make_shared<const ClearanceField>(*world, resolution_m, max_vertices);
  cache[key] = Entry{world, field};
  return field;
}

double ClearanceField::value(const Eigen::Vector3d& p, Eigen::Vector3d* gradient) const {
  const Eigen::Vector3d f = (p - origin_) * inv_h_;
  if (!(f.x() >= 0.0 && f.y() >= 0.0 && f.z() >= 0.0 && f.x() <= nx_ - 1 && f.y() <= ny_ - 1 && f.z() <= nz_ - 1)) {
    if (gradient) gradient->setZero();
    return std::numeric_limits<double>::infinity();
  }
  // Lower corner of the cell, kept inside so the far face belongs to the last cell.
  const int ix = std::min(static_cast<int>(f.x()), nx_ - 2);
  const int iy = std::min(static_cast<int>(f.y()), ny_ - 2);
  const int iz = std::min(static_cast<int>(f.z()), nz_ - 2);
  const double u = f.x() - ix, v = f.y() - iy, w = f.z() - iz;
  const double c000 = at(ix, iy, iz), c100 = at(ix + 1, iy, iz), c010 = at(ix, iy + 1, iz),
               c110 = at(ix + 1, iy + 1, iz), c001 = at(ix, iy, iz + 1), c101 = at(ix + 1, iy, iz + 1),
               c011 = at(ix, iy + 1, iz + 1), c111 = at(ix + 1, iy + 1, iz + 1);
  // Along x first, then y, then z.
  const double c00 = c000 + u * (c100 - c000), c10 = c010 + u * (c110 - c010);
  const double c01 = c001 + u * (c101 - c001), c11 = c011 + u * (c111 - c011);
  const double c0 = c00 + v * (c10 - c00), c1 = c01 + v * (c11 - c01);
  if (gradient) {
    const double dx0 = (1.0 - v) * (c100 - c000) + v * (c110 - c010);
    const double dx1 = (1.0 - v) * (c101 - c001) + v * (c111 - c011);
    (*gradient)(0) = ((1.0 - w) * dx0 + w * dx1) * inv_h_;
    (*gradient)(1) = ((1.0 - w) * (c10 - c00) + w * (c11 - c01)) * inv_h_;
    (*gradient)(2) = (c1 - c0) * inv_h_;
  }
  return c0 + w * (c1 - c0);
}

}  // namespace ompl_kino_ro::optimization::detail
