// Step 1 of the distance field (distance_grid.cpp): every primitive writes floor(d / q) into the
// cells within the band cap of it, keeping the minimum. Specialised loops per primitive type: the
// x range of each row is clipped to where the cap can be reached, and the square root is taken
// only when the cell's value improves (d < v q  <=>  d^2 < (v q)^2).
#include <algorithm>
#include <cmath>

#include "distance_grid.h"

namespace ompl_kino_ro::collision::detail {
namespace {

struct Raster {
  const GridInfo& g;
  double cap, cap2, q, inv_q;
  std::uint16_t* v;

  std::uint16_t* row(int iy, int iz) const {
    return v + static_cast<std::size_t>(g.nx) *
                   (static_cast<std::size_t>(iy) + static_cast<std::size_t>(g.ny) * static_cast<std::size_t>(iz));
  }
  double cx(int i) const { return g.origin.x() + (i + 0.5) * g.resolution; }
  double cy(int i) const { return g.origin.y() + (i + 0.5) * g.resolution; }
  double cz(int i) const { return g.origin.z() + (i + 0.5) * g.resolution; }
  // Cell indices with centre in [a, b] along axis k, clipped to the grid (lo > hi if none).
  void range(int k, double a, double b, int& lo, int& hi) const {
    const int n = k == 0 ? g.nx : (k == 1 ? g.ny : g.nz);
    const double fa = (a - g.origin[k]) / g.resolution - 0.5, fb = (b - g.origin[k]) / g.resolution - 0.5;
    lo = fa <= 0.0 ? 0 : static_cast<int>(std::min<double>(n, std::ceil(fa)));
    hi = fb >= n - 1 ? n - 1 : static_cast<int>(std::max(-1.0, std::floor(fb)));
  }
  // Writes the squared distance d2 (< cap2) if it improves the cell.
  void put(std::uint16_t& cell, double d2) const {
    const double t = cell * q;
    if (d2 < t * t) cell = static_cast<std::uint16_t>(std::sqrt(d2) * inv_q);
  }

  void axisAlignedBox(const Eigen::Vector3d& c, const Eigen::Vector3d& half, std::vector<double>& ex2) const {
    int x0, x1, y0, y1, z0, z1;
    range(0, c.x() - half.x() - cap, c.x() + half.x() + cap, x0, x1);
    range(1, c.y() - half.y() - cap, c.y() + half.y() + cap, y0, y1);
    range(2, c.z() - half.z() - cap, c.z() + half.z() + cap, z0, z1);
    if (x0 > x1 || y0 > y1 || z0 > z1) return;
    ex2.resize(static_cast<std::size_t>(x1 - x0 + 1));
    for (int i = x0; i <= x1; ++i) {
      const double e = std::max(std::abs(cx(i) - c.x()) - half.x(), 0.0);
      ex2[static_cast<std::size_t>(i - x0)] = e * e;
    }
    for (int iz = z0; iz <= z1; ++iz) {
      const double ez = std::max(std::abs(cz(iz) - c.z()) - half.z(), 0.0);
      for (int iy = y0; iy <= y1; ++iy) {
        const double ey = std::max(std::abs(cy(iy) - c.y()) - half.y(), 0.0);
        const double s = ey * ey + ez * ez;
        if (s >= cap2) continue;
        std::uint16_t* r = row(iy, iz);
        for (int i = x0; i <= x1; ++i) {
          const double d2 = ex2[static_cast<std::size_t>(i - x0)] + s;
          if (d2 < cap2) put(r[i], d2);
        }
      }
    }
  }

  void sphere(const Eigen::Vector3d& c, double R) const {
    const double reach = R + cap, reach2 = reach * reach, R2 = R * R;
    int y0, y1, z0, z1;
    range(1, c.y() - reach, c.y() + reach, y0, y1);
    range(2, c.z() - reach, c.z() + reach, z0, z1);
    for (int iz = z0; iz <= z1; ++iz) {
      const double dz = cz(iz) - c.z();
      for (int iy = y0; iy <= y1; ++iy) {
        const double dy = cy(iy) - c.y(), s = dy * dy + dz * dz;
        if (s >= reach2) continue;
        const double w = std::sqrt(reach2 - s);
        int x0, x1;
        range(0, c.x() - w, c.x() + w, x0, x1);
        std::uint16_t* r = row(iy, iz);
        double dx = cx(x0) - c.x();
        for (int i = x0; i <= x1; ++i, dx += g.resolution) {
          const double c2 = dx * dx + s;
          if (c2 >= reach2) continue;
          if (c2 <= R2) {
            r[i] = 0;
            continue;
          }
          const double t = r[i] * q + R;  // improves iff |x - c| - R < v q
          if (c2 < t * t) r[i] = static_cast<std::uint16_t>((std::sqrt(c2) - R) * inv_q);
        }
      }
    }
  }

  void cylinder(const Eigen::Vector3d& c, double R, double hh) const {
    const double reach = R + cap;
    int y0, y1, z0, z1;
    range(1, c.y() - reach, c.y() + reach, y0, y1);
    range(2, c.z() - hh - cap, c.z() + hh + cap, z0, z1);
    for (int iz = z0; iz <= z1; ++iz) {
      const double ez = std::max(std::abs(cz(iz) - c.z()) - hh, 0.0), ez2 = ez * ez;
      if (ez2 >= cap2) continue;
      const double rr = R + std::sqrt(cap2 - ez2), rr2 = rr * rr;  // radial reach in this layer
      for (int iy = y0; iy <= y1; ++iy) {
        const double dy = cy(iy) - c.y(), dy2 = dy * dy;
        if (dy2 >= rr2) continue;
        const double w = std::sqrt(rr2 - dy2);
        int x0, x1;
        range(0, c.x() - w, c.x() + w, x0, x1);
        std::uint16_t* r = row(iy, iz);
        for (int i = x0; i <= x1; ++i) {
          const double dx = cx(i) - c.x(), rho2 = dx * dx + dy2;
          const double er = rho2 > R * R ? std::sqrt(rho2) - R : 0.0;
          const double d2 = er * er + ez2;
          if (d2 < cap2) put(r[i], d2);
        }
      }
    }
  }

  void general(const Primitive& p) const {
    int x0, x1, y0, y1, z0, z1;
    range(0, p.aabb.lo.x() - cap, p.aabb.hi.x() + cap, x0, x1);
    range(1, p.aabb.lo.y() - cap, p.aabb.hi.y() + cap, y0, y1);
    range(2, p.aabb.lo.z() - cap, p.aabb.hi.z() + cap, z0, z1);
    Eigen::Vector3d x;
    for (int iz = z0; iz <= z1; ++iz) {
      x.z() = cz(iz);
      for (int iy = y0; iy <= y1; ++iy) {
        x.y() = cy(iy);
        std::uint16_t* r = row(iy, iz);
        for (int i = x0; i <= x1; ++i) {
          x.x() = cx(i);
          const double d2 = p.squaredDistance(x);
          if (d2 < cap2) put(r[i], d2);
        }
      }
    }
  }
};

}  // namespace

void DistanceGrid::rasterizeBand(const std::vector<Primitive>& prims) {
  const Raster ras{info_, cap_, cap_ * cap_, kQuantum, 1.0 / kQuantum, v_.data()};
  std::vector<double> scratch;
  for (const Primitive& p : prims) {
    switch (p.type) {
      case Obstacle::Type::kBox:
        // Yaw 0 (or a quarter turn) up to 1e-12: the separable axis-aligned form, whose
        // distances differ from the rotated formula by < 1e-10 m, far inside World's margin.
        if (std::abs(p.sin_yaw) < 1e-12)
          ras.axisAlignedBox(p.center, p.half, scratch);
        else if (std::abs(p.cos_yaw) < 1e-12)
          ras.axisAlignedBox(p.center, Eigen::Vector3d(p.half.y(), p.half.x(), p.half.z()), scratch);
        else
          ras.general(p);
        break;
      case Obstacle::Type::kSphere:
        ras.sphere(p.center, p.radius);
        break;
      case Obstacle::Type::kCylinder:
        ras.cylinder(p.center, p.radius, p.half_height);
        break;
    }
  }
}

}  // namespace ompl_kino_ro::collision::detail
