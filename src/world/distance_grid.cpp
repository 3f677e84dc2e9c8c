// The fast path's distance field: exact band near obstacles, EDT-certified lower bound beyond.
//
// Definitions. d(x) = distance from x to the union of obstacles (0 inside). h = resolution,
// delta = h sqrt(3) / 2 (half cell diagonal), cap = robot radius + 2 h (the band cap), and the grid
// box G = bounds padded by cap on every side.
//
// 1. Band. Every primitive writes min(floor(d_O(x_c) / q)) into the cells whose centre lies in its
//    AABB grown by cap, where d_O(x_c) < cap. A cell is a band cell iff some write happened; then
//    its value is floor(D / q) with D = d(x_c) exactly (every primitive within cap of x_c wrote).
// 2. Far field. For a non-band cell c (D >= cap), let y be the obstacle point nearest to x_c.
//    If y lies in G: the point z on [y, x_c] at distance cap - delta - eps from y has
//    d(z) <= cap - delta - eps, so the cell s holding z (z in G, G convex) has
//    D(x_s) <= d(z) + delta < cap: s is a band cell. Then
//    D = |x_c - z| + |z - y| >= |x_c - x_s| - delta + cap - delta >= e_c + cap - 2 delta,
//    where e_c is the distance from x_c to the nearest band-cell centre (the EDT of the band).
//    If y lies outside G, the segment [x_c, y] leaves G, so D >= b_c := distance from x_c to the
//    boundary of G. Hence D >= L_c := min(e_c + cap - 2 delta, b_c) (b_c only matters when some
//    obstacle reaches outside G). For a cell centre inside the bounds b_c >= cap - h/2.
// 3. Consequences used by World (for p in the bounds, |p - x_c| <= delta): a far cell always has
//    L_c - delta > r + 0.3 h, so it decides "free" at once and never claims a collision; a band
//    cell decides whenever |D - r| exceeds |p - x_c| plus a quantum.
#include "distance_grid.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "squared_edt.h"

namespace ompl_kino_ro::world::detail {
namespace {

constexpr std::uint16_t kUnset = 65535;

std::array<long long, 3> dimsFor(const Eigen::Vector3d& size, double h, double pad) {
  std::array<long long, 3> n{};
  for (int k = 0; k < 3; ++k)
    n[static_cast<std::size_t>(k)] = std::max(1LL, static_cast<long long>(std::ceil((size[k] + 2 * pad) / h - 1e-9)));
  return n;
}

double cellCount(const std::array<long long, 3>& n) {
  return static_cast<double>(n[0]) * static_cast<double>(n[1]) * static_cast<double>(n[2]);
}

}  // namespace

void DistanceGrid::chooseGeometry(const Bounds& bounds, double robot_radius, double resolution, std::size_t max_cells) {
  const Eigen::Vector3d size = bounds.size();
  double h = resolution;
  auto padFor = [&](double hh) { return robot_radius + 2.0 * hh; };
  std::array<long long, 3> n = dimsFor(size, h, padFor(h));
  const double requested = cellCount(n);
  if (requested > 1000.0 * static_cast<double>(max_cells) || requested > 1e12) {
    std::ostringstream s;
    s << "absurd grid: " << requested << " cells at resolution " << resolution << " m for bounds of size " << size.x()
      << " x " << size.y() << " x " << size.z() << " m (limit " << 1000.0 * static_cast<double>(max_cells) << ")";
    throw std::invalid_argument(s.str());
  }
  // Coarsen until the grid fits the budget (each step grows h by 2 %).
  while (cellCount(n) > static_cast<double>(max_cells)) {
    h *= 1.02;
    n = dimsFor(size, h, padFor(h));
  }
  const double pad = padFor(h);
  info_.resolution = h;
  info_.padding = pad;
  info_.origin = bounds.min - Eigen::Vector3d::Constant(pad);
  info_.nx = static_cast<int>(n[0]);
  info_.ny = static_cast<int>(n[1]);
  info_.nz = static_cast<int>(n[2]);
  inv_h_ = 1.0 / h;
  cap_ = pad;
  half_diag_ = 0.5 * std::sqrt(3.0) * h;
}

void DistanceGrid::rasterizeBand(const std::vector<Primitive>& prims) {
  const double h = info_.resolution;
  const double cap2 = cap_ * cap_;
  const double inv_q = 1.0 / kQuantum;
  const int n[3] = {info_.nx, info_.ny, info_.nz};
  for (const Primitive& prim : prims) {
    int lo[3], hi[3];
    bool empty = false;
    for (int k = 0; k < 3; ++k) {
      // Cells whose centre lies in [aabb.lo - cap, aabb.hi + cap].
      const double a = (prim.aabb.lo[k] - cap_ - info_.origin[k]) * inv_h_ - 0.5;
      const double b = (prim.aabb.hi[k] + cap_ - info_.origin[k]) * inv_h_ - 0.5;
      lo[k] = static_cast<int>(std::max(0.0, std::ceil(a)));
      hi[k] = static_cast<int>(std::min(static_cast<double>(n[k] - 1), std::floor(b)));
      if (lo[k] > hi[k] || b < 0.0) empty = true;
    }
    if (empty) continue;
    Eigen::Vector3d x;
    for (int iz = lo[2]; iz <= hi[2]; ++iz) {
      x.z() = info_.origin.z() + (iz + 0.5) * h;
      for (int iy = lo[1]; iy <= hi[1]; ++iy) {
        x.y() = info_.origin.y() + (iy + 0.5) * h;
        std::uint16_t* row = v_.data() + index(0, iy, iz);
        for (int ix = lo[0]; ix <= hi[0]; ++ix) {
          x.x() = info_.origin.x() + (ix + 0.5) * h;
          const double d2 = prim.squaredDistance(x);
          if (d2 >= cap2) continue;
          const auto val = static_cast<std::uint16_t>(std::sqrt(d2) * inv_q);  // floor, < cap / q
          if (val < row[ix]) row[ix] = val;
        }
      }
    }
  }
}

void DistanceGrid::fillFarField(bool obstacles_leave_grid) {
  std::vector<std::uint16_t> e(v_.size());
  for (std::size_t i = 0; i < v_.size(); ++i) e[i] = v_[i] == kUnset ? kEdtInfinity : 0;
  squaredEdt3d(e, info_.nx, info_.ny, info_.nz);
  const double h = info_.resolution;
  const double inv_q = 1.0 / kQuantum;
  const double offset = cap_ - 2.0 * half_diag_;
  const double gx = info_.nx * h, gy = info_.ny * h, gz = info_.nz * h;
  for (int iz = 0; iz < info_.nz; ++iz) {
    const double cz = (iz + 0.5) * h;
    const double bz = std::min(cz, gz - cz);
    for (int iy = 0; iy < info_.ny; ++iy) {
      const double cy = (iy + 0.5) * h;
      const double byz = std::min(bz, std::min(cy, gy - cy));
      const std::size_t base = index(0, iy, iz);
      for (int ix = 0; ix < info_.nx; ++ix) {
        const std::size_t i = base + static_cast<std::size_t>(ix);
        if (v_[i] != kUnset) continue;  // band cell: exact
        // A saturated e[i] is itself a lower bound, so the same formula holds.
        double lb = h * std::sqrt(static_cast<double>(e[i])) + offset;
        if (obstacles_leave_grid) {
          const double cx = (ix + 0.5) * h;
          lb = std::min(lb, std::min(byz, std::min(cx, gx - cx)));
        }
        // Rounded down, and below kUnset so a stored value never reads as "unset".
        v_[i] = static_cast<std::uint16_t>(std::min(65534.0, std::floor(std::max(0.0, lb) * inv_q)));
      }
    }
  }
}

void DistanceGrid::build(const Bounds& bounds, const std::vector<Primitive>& prims, double robot_radius,
                         double resolution, std::size_t max_cells) {
  chooseGeometry(bounds, robot_radius, resolution, max_cells);
  v_.assign(
      static_cast<std::size_t>(info_.nx) * static_cast<std::size_t>(info_.ny) * static_cast<std::size_t>(info_.nz),
      kUnset);
  rasterizeBand(prims);
  const Eigen::Vector3d glo = info_.origin;
  const Eigen::Vector3d ghi = glo + info_.resolution * Eigen::Vector3d(info_.nx, info_.ny, info_.nz);
  bool leave = false;
  for (const Primitive& p : prims)
    leave = leave || (p.aabb.lo.array() < glo.array()).any() || (p.aabb.hi.array() > ghi.array()).any();
  fillFarField(leave);
}

}  // namespace ompl_kino_ro::world::detail
