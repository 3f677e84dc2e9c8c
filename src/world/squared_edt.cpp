// Separable exact squared EDT (Felzenszwalb & Huttenlocher 2012), saturating uint16 storage.
#include "squared_edt.h"

#include <algorithm>
#include <cstddef>
#include <limits>

namespace ompl_kino_ro::world::detail {
namespace {

constexpr std::int64_t kInf = kEdtInfinity;

// First pass along a contiguous row of binary seeds: the 1-D distance to the nearest seed,
// by a forward and a backward sweep, stored squared.
void rowPass(std::uint16_t* row, int n) {
  int last = -1;
  for (int i = 0; i < n; ++i) {
    if (row[i] == 0) {
      last = i;
    } else if (last >= 0) {
      const std::int64_t d = i - last;
      row[i] = static_cast<std::uint16_t>(std::min(d * d, kInf));
    }
  }
  last = -1;
  for (int i = n - 1; i >= 0; --i) {
    if (row[i] == 0) {
      last = i;
    } else if (last >= 0) {
      const std::int64_t d = last - i;
      row[i] = static_cast<std::uint16_t>(std::min<std::int64_t>(row[i], std::min(d * d, kInf)));
    }
  }
}

// Lower envelope of parabolas f(q) + (p - q)^2 over the sites with f(q) < kInf; a site with a
// saturated value is dropped, which keeps every result below saturation exact (its parabola is
// >= kInf everywhere) and the saturated ones saturated.
class EnvelopePass {
 public:
  explicit EnvelopePass(int n)
      : f_(static_cast<std::size_t>(n)), v_(static_cast<std::size_t>(n)), z_(static_cast<std::size_t>(n) + 1) {}

  // d[i * stride] for i in [0, n).
  void run(std::uint16_t* d, int n, std::size_t stride) {
    int k = -1;
    for (int q = 0; q < n; ++q) {
      const std::int64_t fq = d[static_cast<std::size_t>(q) * stride];
      f_[static_cast<std::size_t>(q)] = fq;
      if (fq >= kInf) continue;
      if (k < 0) {
        k = 0;
        v_[0] = q;
        z_[0] = -std::numeric_limits<double>::infinity();
        z_[1] = std::numeric_limits<double>::infinity();
        continue;
      }
      double s = 0.0;
      for (;;) {
        const int p = v_[static_cast<std::size_t>(k)];
        const std::int64_t fp = f_[static_cast<std::size_t>(p)];
        s = static_cast<double>((fq + std::int64_t{q} * q) - (fp + std::int64_t{p} * p)) / (2.0 * (q - p));
        if (s <= z_[static_cast<std::size_t>(k)]) {
          --k;  // z_[0] = -inf, so k stays >= 0
        } else {
          break;
        }
      }
      ++k;
      v_[static_cast<std::size_t>(k)] = q;
      z_[static_cast<std::size_t>(k)] = s;
      z_[static_cast<std::size_t>(k) + 1] = std::numeric_limits<double>::infinity();
    }
    if (k < 0) return;  // no site: everything stays saturated
    k = 0;
    for (int q = 0; q < n; ++q) {
      while (z_[static_cast<std::size_t>(k) + 1] < q) ++k;
      const int p = v_[static_cast<std::size_t>(k)];
      const std::int64_t e = std::int64_t{q - p} * (q - p) + f_[static_cast<std::size_t>(p)];
      d[static_cast<std::size_t>(q) * stride] = static_cast<std::uint16_t>(std::min(e, kInf));
    }
  }

 private:
  std::vector<std::int64_t> f_;
  std::vector<int> v_;
  std::vector<double> z_;
};

}  // namespace

void squaredEdt3d(std::vector<std::uint16_t>& grid, int nx, int ny, int nz) {
  const std::size_t sx = static_cast<std::size_t>(nx), sy = static_cast<std::size_t>(ny);
  for (std::size_t r = 0; r < sy * static_cast<std::size_t>(nz); ++r) rowPass(grid.data() + r * sx, nx);
  EnvelopePass pass(std::max({nx, ny, nz}));
  for (int z = 0; z < nz; ++z)
    for (int x = 0; x < nx; ++x) pass.run(grid.data() + static_cast<std::size_t>(z) * sx * sy + x, ny, sx);
  for (int y = 0; y < ny; ++y)
    for (int x = 0; x < nx; ++x) pass.run(grid.data() + static_cast<std::size_t>(y) * sx + x, nz, sx * sy);
}

}  // namespace ompl_kino_ro::world::detail
