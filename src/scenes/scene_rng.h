#pragma once
// Internal: reproducible random draws for the scene generators. std::mt19937_64's output
// sequence is fixed by the C++ standard, but the std:: distributions are not, so the draws are
// our own. Independent streams (one per generator stage) come from a splitmix64 of the seed, so
// changing e.g. the pillar count does not move the rings.

#include <cstdint>
#include <random>

namespace ompl_kino_ro::scenes::detail {

class SceneRng {
 public:
  SceneRng(unsigned long seed, std::uint64_t stream)
      : g_(mix(static_cast<std::uint64_t>(seed) ^ (stream * 0x9E3779B97F4A7C15ull))) {}

  /// Uniform in [0, 1) with 53 random bits.
  double uniform() { return static_cast<double>(g_() >> 11) * 0x1.0p-53; }
  double uniform(double a, double b) { return a + (b - a) * uniform(); }
  /// Uniform integer in [0, n), n >= 1 (rejection sampling, no modulo bias).
  std::uint64_t below(std::uint64_t n) {
    const std::uint64_t limit = ~std::uint64_t{0} - (~std::uint64_t{0} % n);
    std::uint64_t x;
    do x = g_();
    while (x >= limit);
    return x % n;
  }

 private:
  static std::uint64_t mix(std::uint64_t z) {  // splitmix64 finaliser
    z += 0x9E3779B97F4A7C15ull;
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  std::mt19937_64 g_;
};

}  // namespace ompl_kino_ro::scenes::detail
