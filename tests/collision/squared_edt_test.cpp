// The separable squared EDT (internal, src/collision/squared_edt.h) against brute force, including
// sub-boxes and saturation.
#include "collision/squared_edt.h"

#include <gtest/gtest.h>

#include <random>

using ompl_kino_ro::collision::detail::kEdtInfinity;

namespace {

std::vector<std::uint16_t> bruteForce(const std::vector<std::uint16_t>& seeds, int nx, int ny, int x0, int y0, int z0,
                                      int mx, int my, int mz) {
  std::vector<std::uint16_t> out = seeds;
  for (int z = z0; z < z0 + mz; ++z)
    for (int y = y0; y < y0 + my; ++y)
      for (int x = x0; x < x0 + mx; ++x) {
        long best = kEdtInfinity;
        for (int c = z0; c < z0 + mz; ++c)
          for (int b = y0; b < y0 + my; ++b)
            for (int a = x0; a < x0 + mx; ++a)
              if (seeds[static_cast<std::size_t>(a + nx * (b + ny * c))] == 0)
                best = std::min<long>(best, (a - x) * (a - x) + (b - y) * (b - y) + (c - z) * (c - z));
        out[static_cast<std::size_t>(x + nx * (y + ny * z))] = static_cast<std::uint16_t>(best);
      }
  return out;
}

}  // namespace

TEST(SquaredEdt, MatchesBruteForce) {
  std::mt19937 rng(5);
  for (int trial = 0; trial < 30; ++trial) {
    const int nx = 3 + static_cast<int>(rng() % 14), ny = 3 + static_cast<int>(rng() % 14),
              nz = 1 + static_cast<int>(rng() % 9);
    const double density = (trial % 3 == 0) ? 0.002 : 0.05 * (1 + trial % 4);
    std::vector<std::uint16_t> g(static_cast<std::size_t>(nx * ny * nz), kEdtInfinity);
    std::bernoulli_distribution seed(density);
    for (auto& v : g)
      if (seed(rng)) v = 0;
    const int x0 = static_cast<int>(rng() % 2), y0 = static_cast<int>(rng() % 2),
              z0 = nz > 2 ? static_cast<int>(rng() % 2) : 0;
    const int mx = nx - x0 - static_cast<int>(rng() % 2), my = ny - y0 - static_cast<int>(rng() % 2), mz = nz - z0;
    const auto want = bruteForce(g, nx, ny, x0, y0, z0, mx, my, mz);
    std::vector<std::uint16_t> got = g;
    ompl_kino_ro::collision::detail::squaredEdt3dBox(got.data(), nx, ny, x0, y0, z0, mx, my, mz);
    EXPECT_EQ(got, want) << "trial " << trial;
    if (x0 == 0 && y0 == 0 && z0 == 0 && mx == nx && my == ny && mz == nz) {
      std::vector<std::uint16_t> whole = g;
      ompl_kino_ro::collision::detail::squaredEdt3d(whole, nx, ny, nz);
      EXPECT_EQ(whole, want);
    }
  }
}

TEST(SquaredEdt, SaturatesFarAway) {
  // One seed at the end of a 400-cell row: distances beyond 255 cells saturate.
  std::vector<std::uint16_t> g(400, kEdtInfinity);
  g[0] = 0;
  ompl_kino_ro::collision::detail::squaredEdt3d(g, 400, 1, 1);
  EXPECT_EQ(g[100], 10000);
  EXPECT_EQ(g[255], 65025);
  EXPECT_EQ(g[256], kEdtInfinity);
  EXPECT_EQ(g[399], kEdtInfinity);
  // No seed: all saturated.
  std::vector<std::uint16_t> e(64, kEdtInfinity);
  ompl_kino_ro::collision::detail::squaredEdt3d(e, 4, 4, 4);
  for (auto v : e) EXPECT_EQ(v, kEdtInfinity);
}
