#pragma once
// 3-D gradient ("Perlin") noise, seeded, for the cave generator.
//
// K. Perlin, "Improving Noise", SIGGRAPH 2002: pseudo-random unit-lattice gradients picked by a
// seeded permutation hash among the 12 cube-edge directions; at a point, the 8 corner
// contributions g . (p - corner) are blended by the quintic fade 6t^5 - 15t^4 + 10t^3.
// Values lie in about [-1, 1], are 0 on lattice points and vary on a scale of 1 (lattice unit).

#include <array>
#include <cstdint>

namespace ompl_kino_ro::scenes {

class PerlinNoise {
 public:
  explicit PerlinNoise(unsigned long seed);

  double operator()(double x, double y, double z) const;

  /// Fractal sum over `octaves` (>= 1): sum_o persistence^o noise(2^o p), divided by
  /// sum_o persistence^o so it stays in about [-1, 1].
  double fractal(double x, double y, double z, int octaves, double persistence) const;

 private:
  std::array<std::uint8_t, 512> perm_{};
};

}  // namespace ompl_kino_ro::scenes
