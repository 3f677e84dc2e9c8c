// Seeded 3-D gradient noise (see perlin_noise.h).
#include "perlin_noise.h"

#include <cmath>
#include <numeric>
#include <utility>

#include "scene_rng.h"

namespace ompl_kino_ro::scenes {
namespace {

// The 12 directions to the edge midpoints of a cube.
constexpr double kGrad[12][3] = {{1, 1, 0},  {-1, 1, 0},  {1, -1, 0}, {-1, -1, 0}, {1, 0, 1},  {-1, 0, 1},
                                 {1, 0, -1}, {-1, 0, -1}, {0, 1, 1},  {0, -1, 1},  {0, 1, -1}, {0, -1, -1}};

inline double fade(double t) { return t * t * t * (t * (t * 6.0 - 15.0) + 10.0); }
inline double lerp(double t, double a, double b) { return a + t * (b - a); }
inline double dotGrad(int hash, double x, double y, double z) {
  const double* g = kGrad[hash % 12];
  return g[0] * x + g[1] * y + g[2] * z;
}

}  // namespace

PerlinNoise::PerlinNoise(unsigned long seed) {
  std::array<std::uint8_t, 256> p{};
  std::iota(p.begin(), p.end(), std::uint8_t{0});
  detail::SceneRng rng(seed, 0x5e41);
  for (std::size_t i = 255; i > 0; --i) std::swap(p[i], p[rng.below(i + 1)]);  // Fisher-Yates
  for (std::size_t i = 0; i < 512; ++i) perm_[i] = p[i & 255];
}

double PerlinNoise::operator()(double x, double y, double z) const {
  const double fx = std::floor(x), fy = std::floor(y), fz = std::floor(z);
  const int X = static_cast<int>(static_cast<long long>(fx) & 255),
            Y = static_cast<int>(static_cast<long long>(fy) & 255),
            Z = static_cast<int>(static_cast<long long>(fz) & 255);
  x -= fx;
  y -= fy;
  z -= fz;
  const double u = fade(x), v = fade(y), w = fade(z);
  auto h = [&](int i, int j, int k) { return perm_[perm_[perm_[X + i] + Y + j] + Z + k]; };
  const double x00 = lerp(u, dotGrad(h(0, 0, 0), x, y, z), dotGrad(h(1, 0, 0), x - 1, y, z));
  const double x10 = lerp(u, dotGrad(h(0, 1, 0), x, y - 1, z), dotGrad(h(1, 1, 0), x - 1, y - 1, z));
  const double x01 = lerp(u, dotGrad(h(0, 0, 1), x, y, z - 1), dotGrad(h(1, 0, 1), x - 1, y, z - 1));
  const double x11 = lerp(u, dotGrad(h(0, 1, 1), x, y - 1, z - 1), dotGrad(h(1, 1, 1), x - 1, y - 1, z - 1));
  return lerp(w, lerp(v, x00, x10), lerp(v, x01, x11));
}

double PerlinNoise::fractal(double x, double y, double z, int octaves, double persistence) const {
  double sum = 0.0, norm = 0.0, amp = 1.0, freq = 1.0;
  for (int o = 0; o < octaves; ++o) {
    sum += amp * (*this)(x * freq, y * freq, z * freq);
    norm += amp;
    amp *= persistence;
    freq *= 2.0;
  }
  return norm > 0.0 ? sum / norm : 0.0;
}

}  // namespace ompl_kino_ro::scenes
