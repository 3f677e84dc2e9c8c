// The fast path's distance field: exact band near obstacles, EDT-certified lower bound beyond.
//
// Definitions. d(x) = distance from x to the union of obstacles (0 inside). h = resolution,
// delta = h sqrt(3) / 2 (half cell diagonal), cap = robot radius + 2 h (the band cap), and the grid
// box G = bounds padded by cap on every side (rounded up to whole cells).
//
// 1. Band. Every primitive writes min(floor(d_O(x_c) / q)) into the cells whose centre lies in its
//    AABB grown by cap, where d_O(x_c) < cap. A cell is a band cell iff some write happened; then
//    its value is floor(D / q) with D = d(x_c) exactly (every primitive within cap of x_c wrote).
// 2. Far field, on the inner box I (the cells meeting the bounds, grown by one cell; it holds
//    every point of the bounds). For a non-band cell c in I (D >= cap), let y be the obstacle
//    point nearest to x_c. If y lies in G: the point z on [y, x_c] at distance cap - delta - eps
//    from y has d(z) <= cap - delta - eps, so the cell s holding z (z in G, G convex) has
//    D(x_s) <= d(z) + delta < cap: s is a band cell. If s is in I, |x_c - x_s| >= h e_c, where
//    e_c is the EDT distance (cells) from c to the band cells of I; if not, x_s lies outside I
//    while x_c is inside, so |x_c - x_s| >= b_c := distance from x_c to the boundary of I. Then
//    D = |x_c - z| + |z - y| >= |x_c - x_s| - delta + cap - delta >= min(h e_c, b_c) + cap - 2 delta.
//    If y lies outside G, the segment [x_c, y] leaves G, so D >= g_c := distance from x_c to the
//    boundary of G (needed only when some obstacle reaches outside G). Hence
//    D >= L_c := min(h e_c + cap - 2 delta, b_c + cap - 2 delta, g_c). Cells outside I store the
//    trivial bound 0 unless they are band cells (no point of the bounds lies in them).
// 3. Consequences used by World (for p in the bounds, |p - x_c| <= delta, and c in I with
//    b_c >= 1.5 h, g_c >= cap - h / 2): a far cell has L_c - delta >= r + 0.4 h, so it decides
//    "free" at once and never claims a collision; a band cell decides whenever |D - r| exceeds
//    |p - x_c| plus a quantum.
#include "distance_grid.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "squared_edt.h"

namespace ompl_kino_ro::collision::detail {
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

void DistanceGrid::fillFarField(const Bounds& bounds, bool obstacles_leave_grid) {
  // The EDT runs in place, on the inner box only: the band values move aside (in cell order) and
  // the band cells become the seeds (0); after the transform, a cell is a band cell iff it is 0.
  static_assert(kUnset == kEdtInfinity, "non-band cells are the EDT's unreached cells");
  const double h = info_.resolution;
  const int n[3] = {info_.nx, info_.ny, info_.nz};
  int lo[3], hi[3];
  for (int k = 0; k < 3; ++k) {
    lo[k] = std::max(0, static_cast<int>(std::floor((bounds.min[k] - info_.origin[k]) / h)) - 1);
    hi[k] = std::min(n[k] - 1, static_cast<int>(std::floor((bounds.max[k] - info_.origin[k]) / h)) + 1);
  }
  std::size_t band_cells = 0;
  for (const std::uint16_t c : v_) band_cells += c != kUnset;
  std::vector<std::uint16_t, HugePageAllocator<std::uint16_t>> band;
  band.reserve(band_cells);
  for (std::uint16_t& c : v_)
    if (c != kUnset) {
      band.push_back(c);
      c = 0;
    }
  squaredEdt3dBox(v_.data(), info_.nx, info_.ny, lo[0], lo[1], lo[2], hi[0] - lo[0] + 1, hi[1] - lo[1] + 1,
                  hi[2] - lo[2] + 1);

  // Quantised lower bounds, rounded down and kept below kUnset (step 2 of the file comment):
  // L(e) = h sqrt(e) + cap - 2 delta (a saturated e is itself a lower bound, so the same formula
  // holds), b_in + cap - 2 delta per axis, and b_grid per axis when obstacles leave the grid.
  const double inv_q = 1.0 / kQuantum;
  auto quantise = [&](double m) {
    return static_cast<std::uint16_t>(std::min(65534.0, std::floor(std::max(0.0, m) * inv_q)));
  };
  const double offset = cap_ - 2.0 * half_diag_;
  std::vector<std::uint16_t> lut(65536);
  for (std::size_t k = 0; k < lut.size(); ++k) lut[k] = quantise(h * std::sqrt(static_cast<double>(k)) + offset);
  std::vector<std::uint16_t> axis_bound[3];
  for (int k = 0; k < 3; ++k) {
    axis_bound[k].assign(static_cast<std::size_t>(n[k]), 0);
    for (int i = lo[k]; i <= hi[k]; ++i) {
      double b = std::min(i - lo[k] + 0.5, hi[k] - i + 0.5) * h + offset;
      if (obstacles_leave_grid) b = std::min(b, std::min(i + 0.5, n[k] - i - 0.5) * h);
      axis_bound[k][static_cast<std::size_t>(i)] = quantise(b);
    }
  }
  std::size_t next = 0;
  for (int iz = 0; iz < info_.nz; ++iz)
    for (int iy = 0; iy < info_.ny; ++iy) {
      const bool inner = iz >= lo[2] && iz <= hi[2] && iy >= lo[1] && iy <= hi[1];
      const std::uint16_t byz =
          std::min(axis_bound[1][static_cast<std::size_t>(iy)], axis_bound[2][static_cast<std::size_t>(iz)]);
      std::uint16_t* row = v_.data() + index(0, iy, iz);
      for (int ix = 0; ix < info_.nx; ++ix) {
        std::uint16_t& c = row[ix];
        if (c == 0)
          c = band[next++];
        else if (inner && ix >= lo[0] && ix <= hi[0])
          c = std::min({lut[c], byz, axis_bound[0][static_cast<std::size_t>(ix)]});
        else
          c = 0;  // outer padding (never holds a point of the bounds): the trivial bound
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
  fillFarField(bounds, leave);
  markFreeBlocks(robot_radius);
}

void DistanceGrid::markFreeBlocks(double robot_radius) {
  // A cell is free for all its points if v q - r > delta (plus World's rounding margin).
  const double need = (robot_radius + half_diag_ + 1e-9) / kQuantum;
  const auto need_v =
      static_cast<std::uint32_t>(std::min(65535.0, std::floor(need) + 1.0));  // v >= need_v  =>  v > need
  fbx_ = static_cast<std::size_t>((info_.nx + 3) / 4);
  fby_ = static_cast<std::size_t>((info_.ny + 3) / 4);
  const std::size_t fbz = static_cast<std::size_t>((info_.nz + 3) / 4);
  std::vector<std::uint8_t> ok(fbx_ * fby_ * fbz, 1);
  for (int iz = 0; iz < info_.nz; ++iz)
    for (int iy = 0; iy < info_.ny; ++iy) {
      const std::uint16_t* row = v_.data() + index(0, iy, iz);
      std::uint8_t* brow =
          ok.data() + fbx_ * (static_cast<std::size_t>(iy >> 2) + fby_ * static_cast<std::size_t>(iz >> 2));
      for (int ix = 0; ix < info_.nx; ++ix)
        if (row[ix] < need_v) brow[ix >> 2] = 0;
    }
  free_blocks_.assign((ok.size() + 63) / 64, 0);
  for (std::size_t b = 0; b < ok.size(); ++b)
    if (ok[b]) free_blocks_[b >> 6] |= std::uint64_t{1} << (b & 63);
}

}  // namespace ompl_kino_ro::collision::detail
