// Separable exact squared EDT (Felzenszwalb & Huttenlocher 2012), saturating uint16 storage.
// The y and z passes work on tiles of kTile neighbouring columns copied into contiguous buffers,
// so every pass streams through memory.
#include "squared_edt.h"

#include <algorithm>
#include <cstddef>

namespace ompl_kino_ro::collision::detail {
namespace {

constexpr std::int32_t kInf = kEdtInfinity;
constexpr int kTile = 16;

// First pass along a contiguous row of binary seeds: the 1-D distance to the nearest seed,
// by a forward and a backward sweep, stored squared.
void rowPass(std::uint16_t* row, int n) {
  int last = -1;
  for (int i = 0; i < n; ++i) {
    if (row[i] == 0) {
      last = i;
    } else if (last >= 0) {
      const std::int32_t d = i - last;
      row[i] = static_cast<std::uint16_t>(std::min(d * d, kInf));
    }
  }
  last = -1;
  for (int i = n - 1; i >= 0; --i) {
    if (row[i] == 0) {
      last = i;
    } else if (last >= 0) {
      const std::int32_t d = last - i;
      row[i] = static_cast<std::uint16_t>(std::min<std::int32_t>(row[i], std::min(d * d, kInf)));
    }
  }
}

// Lower envelope of the parabolas f(q) + (p - q)^2 over the sites with f(q) < kInf. A site
// with a saturated value is dropped: that keeps every result below saturation exact (its
// parabola is >= kInf everywhere) and the saturated ones saturated. The breakpoints
// z = num / den (den > 0) are kept as exact integer fractions, so no division is needed.
class Envelope {
 public:
  explicit Envelope(int n)
      : v_(static_cast<std::size_t>(n)),
        h_(static_cast<std::size_t>(n)),
        zn_(static_cast<std::size_t>(n)),
        zd_(static_cast<std::size_t>(n)) {}

  // In place on a contiguous column d[0..n).
  void run(std::uint16_t* d, int n) {
    int k = -1;
    for (int q = 0; q < n; ++q) {
      const std::int64_t fq = d[q];
      if (fq >= kInf) continue;
      const std::int64_t hq = fq + static_cast<std::int64_t>(q) * q;  // f(q) + q^2
      std::int64_t num = 0, den = 1;
      // Pop the sites whose parabola is hidden: intersection s = num / den <= z_k (z_0 = -inf).
      while (k >= 0) {
        const std::size_t kk = static_cast<std::size_t>(k);
        num = hq - h_[kk];
        den = 2 * static_cast<std::int64_t>(q - v_[kk]);
        if (k > 0 && num * zd_[kk] <= zn_[kk] * den) {
          --k;
          continue;
        }
        break;
      }
      ++k;
      const std::size_t kk = static_cast<std::size_t>(k);
      v_[kk] = q;
      h_[kk] = hq;
      zn_[kk] = num;
      zd_[kk] = den;
    }
    if (k < 0) return;  // no site: everything stays saturated
    const int last = k;
    k = 0;
    for (int q = 0; q < n; ++q) {
      // Advance while z_{k+1} = zn / zd < q.
      while (k < last && zn_[static_cast<std::size_t>(k) + 1] < q * zd_[static_cast<std::size_t>(k) + 1]) ++k;
      const std::size_t kk = static_cast<std::size_t>(k);
      // f(p) + (q - p)^2 = (f(p) + p^2) + q^2 - 2 p q
      const std::int64_t e = h_[kk] + static_cast<std::int64_t>(q) * (q - 2 * static_cast<std::int64_t>(v_[kk]));
      d[q] = static_cast<std::uint16_t>(std::min<std::int64_t>(e, kInf));
    }
  }

 private:
  std::vector<int> v_;
  std::vector<std::int64_t> h_, zn_, zd_;
};

// Runs the envelope along a strided axis: columns start at base + c (c = 0..count-1, unit
// spacing), elements are `stride` apart, `n` long. Copies kTile columns at a time.
void stridedPass(std::uint16_t* base, std::size_t count, std::size_t stride, int n, Envelope& env,
                 std::vector<std::uint16_t>& tile) {
  tile.resize(static_cast<std::size_t>(kTile) * static_cast<std::size_t>(n));
  for (std::size_t c0 = 0; c0 < count; c0 += kTile) {
    const std::size_t w = std::min<std::size_t>(kTile, count - c0);
    // A column of only seeds (0) or only unreached cells (kInf) is its own transform.
    std::uint32_t some_nonzero = 0, some_finite = 0;
    for (int q = 0; q < n; ++q) {
      const std::uint16_t* src = base + c0 + static_cast<std::size_t>(q) * stride;
      for (std::size_t c = 0; c < w; ++c) {
        const std::uint16_t v = src[c];
        tile[c * static_cast<std::size_t>(n) + static_cast<std::size_t>(q)] = v;
        some_nonzero |= static_cast<std::uint32_t>(v != 0) << c;
        some_finite |= static_cast<std::uint32_t>(v != kInf) << c;
      }
    }
    const std::uint32_t work = some_nonzero & some_finite;
    if (work == 0) continue;
    for (std::size_t c = 0; c < w; ++c)
      if ((work >> c) & 1u) env.run(tile.data() + c * static_cast<std::size_t>(n), n);
    for (int q = 0; q < n; ++q) {
      std::uint16_t* dst = base + c0 + static_cast<std::size_t>(q) * stride;
      for (std::size_t c = 0; c < w; ++c) dst[c] = tile[c * static_cast<std::size_t>(n) + static_cast<std::size_t>(q)];
    }
  }
}

}  // namespace

void squaredEdt3dBox(std::uint16_t* grid, int nx, int ny, int x0, int y0, int z0, int mx, int my, int mz) {
  if (mx <= 0 || my <= 0 || mz <= 0) return;
  const std::size_t sx = static_cast<std::size_t>(nx), sxy = sx * static_cast<std::size_t>(ny);
  std::uint16_t* origin =
      grid + static_cast<std::size_t>(x0) + sx * static_cast<std::size_t>(y0) + sxy * static_cast<std::size_t>(z0);
  for (int z = 0; z < mz; ++z)
    for (int y = 0; y < my; ++y)
      rowPass(origin + sxy * static_cast<std::size_t>(z) + sx * static_cast<std::size_t>(y), mx);
  Envelope env(std::max({mx, my, mz}));
  std::vector<std::uint16_t> tile;
  // y: per z slice, columns x = 0..mx-1, stride nx.
  for (int z = 0; z < mz; ++z)
    stridedPass(origin + sxy * static_cast<std::size_t>(z), static_cast<std::size_t>(mx), sx, my, env, tile);
  // z: per y row, columns x = 0..mx-1, stride nx*ny.
  for (int y = 0; y < my; ++y)
    stridedPass(origin + sx * static_cast<std::size_t>(y), static_cast<std::size_t>(mx), sxy, mz, env, tile);
}

void squaredEdt3d(std::vector<std::uint16_t>& grid, int nx, int ny, int nz) {
  squaredEdt3dBox(grid.data(), nx, ny, 0, 0, 0, nx, ny, nz);
}

}  // namespace ompl_kino_ro::collision::detail
