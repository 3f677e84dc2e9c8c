// World: FCL ground truth plus the fast path (distance grid + per-block candidate lists).
//
// isFree(p): one grid lookup decides unless |D(x_c) - r| <= |p - x_c| + 1 quantum (the cell's
// error band, distance_grid.h); then the exact closed-form distances to the cell block's
// candidates decide, with FCL's touching-is-contact convention (d^2 <= r^2). Both paths compute
// the same numbers FCL computes, so the answers agree with isFreeExact() (tests compare them on
// millions of points).
#include "ompl_kino_ro/collision/world.h"

#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "candidate_lists.h"
#include "distance_grid.h"
#include "fcl_scene.h"
#include "primitive.h"
#include "primitive_bvh.h"

namespace ompl_kino_ro::collision {
namespace {

// Safety margin (m) on grid decisions: covers the rounding of D between our closed forms and
// FCL's (~1e-15 m); far below the quantum.
constexpr double kEps = 1e-9;
constexpr double kQ = detail::DistanceGrid::kQuantum;

void validate(const Bounds& b, const WorldOptions& o) {
  auto bad = [](const std::string& what) { throw std::invalid_argument(what); };
  for (int k = 0; k < 3; ++k) {
    if (!std::isfinite(b.min[k]) || !std::isfinite(b.max[k]) || std::abs(b.min[k]) > 1e6 || std::abs(b.max[k]) > 1e6)
      bad("bounds must be finite (|x| <= 1e6 m)");
    if (!(b.max[k] > b.min[k])) bad("bounds must satisfy min < max on every axis");
  }
  o.validate();
}

}  // namespace

void WorldOptions::validate() const {
  auto bad = [](const std::string& what) { throw std::invalid_argument(what); };
  if (!std::isfinite(robot_radius) || robot_radius < 0.0 || robot_radius > 1e3)
    bad("robot radius must be finite and in [0, 1000] m");
  if (!std::isfinite(resolution) || !(resolution >= 1e-3) || resolution > 1e3)
    bad("resolution must be finite and in [0.001, 1000] m");
  if (max_grid_cells < 1) bad("max_grid_cells must be >= 1");
  if (!std::isfinite(candidate_range) || candidate_range < 0.0) bad("candidate_range must be finite and >= 0");
}

struct World::Impl {
  Bounds bounds;
  std::vector<Obstacle> obstacles;
  WorldOptions options;
  double r = 0.0;
  std::vector<detail::Primitive> prims;
  detail::DistanceGrid grid;
  detail::CandidateLists lists;
  detail::PrimitiveBvh bvh;
  std::unique_ptr<detail::FclScene> fcl;

  // Exact sphere test against the block's candidates (sorted by gap).
  bool freeByCandidates(const Eigen::Vector3d& p, int ix, int iy, int iz) const {
    const double r2 = r * r;
    for (const detail::Candidate *c = lists.begin(ix, iy, iz), *e = lists.end(ix, iy, iz); c != e; ++c) {
      if (static_cast<double>(c->gap) > r) break;
      if (prims[c->id].squaredDistance(p) <= r2) return false;
    }
    return true;
  }

  double exactClearance(const Eigen::Vector3d& p) const { return fcl->distance(p) - r; }
};

World::World(const Bounds& bounds, std::vector<Obstacle> obstacles, const WorldOptions& options)
    : impl_(std::make_unique<Impl>()) {
  validate(bounds, options);
  Impl& m = *impl_;
  m.bounds = bounds;
  m.options = options;
  m.r = options.robot_radius;
  m.prims.reserve(obstacles.size());
  for (std::size_t i = 0; i < obstacles.size(); ++i) {
    detail::validateObstacle(obstacles[i], i);
    m.prims.push_back(detail::compilePrimitive(obstacles[i]));
  }
  m.obstacles = std::move(obstacles);
  m.grid.build(bounds, m.prims, m.r, options.resolution, options.max_grid_cells);
  // The lists must reach at least r (the isFree fallback needs every primitive within r).
  m.lists.build(m.grid.info(), m.prims, std::max(options.candidate_range, m.r) + 1e-6);
  m.bvh.build(m.prims);
  m.lists.computeBlockNearest(m.grid.info(), [&m](const Eigen::Vector3d& c) {
    long id = -1;
    m.bvh.nearest(m.prims, c, id);
    return id;
  });
  m.fcl = std::make_unique<detail::FclScene>(m.obstacles);
}

World::~World() = default;

const Bounds& World::bounds() const { return impl_->bounds; }
const std::vector<Obstacle>& World::obstacles() const { return impl_->obstacles; }
double World::robotRadius() const { return impl_->r; }
double World::resolution() const { return impl_->grid.resolution(); }
const GridInfo& World::grid() const { return impl_->grid.info(); }
std::size_t World::fastPathBytes() const { return impl_->grid.bytes() + impl_->lists.bytes() + impl_->bvh.bytes(); }

bool World::isFree(const Eigen::Vector3d& p) const {
  const Impl& m = *impl_;
  if (!m.bounds.contains(p)) return false;
  int ix, iy, iz;
  if (!m.grid.cellOf(p, ix, iy, iz)) return !m.fcl->collides(p, m.r);  // not reached: the grid covers the bounds
  if (m.grid.blockSurelyFree(ix, iy, iz)) return true;
  const double v = m.grid.value(m.grid.index(ix, iy, iz));
  const double dc2 = (p - m.grid.center(ix, iy, iz)).squaredNorm();
  // d(p) >= v q - |p - x_c| > r  =>  free.
  const double lo = v * kQ - m.r - kEps;
  if (lo > 0.0 && lo * lo > dc2) return true;
  // d(p) <= (v + 1) q + |p - x_c| < r  =>  colliding (band cells; never fires on far cells).
  const double hi = m.r - (v + 1.0) * kQ - kEps;
  if (hi > 0.0 && hi * hi > dc2) return false;
  return m.freeByCandidates(p, ix, iy, iz);
}

bool World::isFreeExact(const Eigen::Vector3d& p) const {
  return impl_->bounds.contains(p) && !impl_->fcl->collides(p, impl_->r);
}

double World::clearance(const Eigen::Vector3d& p) const { return clearance(p, nullptr); }

double World::clearance(const Eigen::Vector3d& p, Eigen::Vector3d* gradient) const {
  const Impl& m = *impl_;
  double best2 = std::numeric_limits<double>::infinity();
  long best = -1;
  int ix, iy, iz;
  if (m.grid.cellOf(p, ix, iy, iz)) {
    for (const detail::Candidate *c = m.lists.begin(ix, iy, iz), *e = m.lists.end(ix, iy, iz); c != e; ++c) {
      const double g = c->gap;
      if (g * g >= best2) break;
      const double d2 = m.prims[c->id].squaredDistance(p);
      if (d2 < best2) {
        best2 = d2;
        best = c->id;
      }
    }
  }
  // The lists are complete only within their range (candidate_lists.h); beyond it (or outside
  // the grid) search the whole scene, starting from what the lists found.
  if (!(best2 < m.lists.range() * m.lists.range())) {
    if (best < 0 && m.grid.cellOf(p, ix, iy, iz)) {  // seed with the primitive nearest to the block
      best = m.lists.blockNearest(ix, iy, iz);
      if (best >= 0) best2 = m.prims[static_cast<std::size_t>(best)].squaredDistance(p);
    }
    long far = -1;
    best2 = m.bvh.nearest(m.prims, p, far, best2);
    if (far >= 0) best = far;
  }
  if (best < 0) {
    if (gradient) gradient->setZero();
    return std::numeric_limits<double>::infinity();
  }
  const double d = std::sqrt(best2);
  if (gradient) {
    const auto& prim = m.prims[static_cast<std::size_t>(best)];
    *gradient = d > 0.0 ? Eigen::Vector3d((p - prim.nearestPoint(p)) / d) : Eigen::Vector3d::Zero();
  }
  return d - m.r;
}

double World::clearanceExact(const Eigen::Vector3d& p) const { return impl_->exactClearance(p); }

double World::halfSpaceRange() const { return impl_->lists.range(); }

bool World::obstacleHalfSpaces(const Eigen::Vector3d& p, double radius, std::vector<ObstacleHalfSpace>& out) const {
  // Covers the rounding of the closed forms (support value, nearest point), far below any margin that matters.
  constexpr double kOutward = 1e-9;
  const Impl& m = *impl_;
  out.clear();
  int ix, iy, iz;
  if (!(radius <= m.lists.range()) || !m.grid.cellOf(p, ix, iy, iz)) return false;
  // The block's list holds every primitive within range of any point of the block (sorted by gap).
  for (const detail::Candidate *c = m.lists.begin(ix, iy, iz), *e = m.lists.end(ix, iy, iz); c != e; ++c) {
    if (static_cast<double>(c->gap) > radius) break;
    const detail::Primitive& prim = m.prims[c->id];
    const Eigen::Vector3d away = p - prim.nearestPoint(p);
    const double d = away.norm();
    if (d > radius) continue;
    if (!(d > 0.0)) return false;  // inside the solid: no separating plane
    ObstacleHalfSpace h;
    h.normal = away / d;
    h.offset = prim.support(h.normal) + kOutward;
    out.push_back(h);
  }
  return true;
}

double World::clearanceLowerBound(const Eigen::Vector3d& p) const {
  const Impl& m = *impl_;
  int ix, iy, iz;
  if (!m.grid.cellOf(p, ix, iy, iz)) return clearance(p);
  // d(p) >= D(x_c) - |p - x_c| >= v q - |p - x_c|.
  return m.grid.value(m.grid.index(ix, iy, iz)) * kQ - (p - m.grid.center(ix, iy, iz)).norm() - m.r - kEps;
}

}  // namespace ompl_kino_ro::collision
