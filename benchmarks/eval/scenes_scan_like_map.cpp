// Writes a 100 x 100 x 10 m OctoMap at 0.1 m that looks like a laser scan (surfaces only, noisy
// foliage): the hard case for the viewer page (docs/cli.md "view"), whose size and opening time
// grow with the number of merged voxel boxes. benchmarks/viewer/README.md uses it.
//
//   eval_scenes_scan_like_map --out scan_like.bt [--seed 1] [--trees 400] [--foliage 0.3]
//
// Content: a hilly ground surface 2 voxels thick (fractal noise, heights 0..3 m), 400 trees
// (a 0.2 m trunk up to 4..7 m, then a crown: a 1.2..2 m sphere shell of which a random share
// `--foliage` of the voxels is occupied, like leaves hit by a scanner), and 20 buildings (hollow
// boxes: 4 walls and a roof, 0.2 m thick).
#include <octomap/OcTree.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>

#include "scenes/perlin_noise.h"

namespace {

constexpr double kRes = 0.1, kHalfSide = 50.0, kHeight = 10.0;
constexpr double kGroundMean = 1.5, kGroundAmplitude = 1.5, kGroundScale = 15.0;  // m
constexpr int kBuildings = 20;

const char* option(int argc, char** argv, const char* name, const char* fallback) {
  for (int i = 1; i + 1 < argc; ++i)
    if (std::string(argv[i]) == name) return argv[i + 1];
  return fallback;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string out = option(argc, argv, "--out", "");
  if (out.empty()) {
    std::fprintf(stderr, "usage: eval_scenes_scan_like_map --out FILE.bt [--seed N] [--trees N] [--foliage F]\n");
    return 2;
  }
  const unsigned long seed = std::strtoul(option(argc, argv, "--seed", "1"), nullptr, 10);
  const int trees = std::atoi(option(argc, argv, "--trees", "400"));
  const double foliage = std::atof(option(argc, argv, "--foliage", "0.3"));
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const ompl_kino_ro::scenes::PerlinNoise noise(seed);

  octomap::OcTree tree(kRes);
  long marked = 0;
  auto mark = [&](double x, double y, double z) {
    if (std::fabs(x) < kHalfSide && std::fabs(y) < kHalfSide && z > 0 && z < kHeight) {
      tree.updateNode(octomap::point3d(static_cast<float>(x), static_cast<float>(y), static_cast<float>(z)), true,
                      true);
      ++marked;
    }
  };
  auto ground = [&](double x, double y) {
    return kGroundMean + kGroundAmplitude * noise.fractal(x / kGroundScale, y / kGroundScale, 0.5, 4, 0.5);
  };
  for (double x = -kHalfSide + kRes / 2; x < kHalfSide; x += kRes)
    for (double y = -kHalfSide + kRes / 2; y < kHalfSide; y += kRes) {
      const double z = ground(x, y);
      mark(x, y, z);
      mark(x, y, z - kRes);
    }
  for (int t = 0; t < trees; ++t) {
    const double x = (2 * u(rng) - 1) * (kHalfSide - 3), y = (2 * u(rng) - 1) * (kHalfSide - 3);
    const double z0 = ground(x, y), top = z0 + 4 + 3 * u(rng), crown = 1.2 + 0.8 * u(rng);
    for (double z = z0; z < top; z += kRes) {
      mark(x, y, z);
      mark(x + kRes, y, z);
    }
    for (double dx = -crown; dx <= crown; dx += kRes)
      for (double dy = -crown; dy <= crown; dy += kRes)
        for (double dz = -crown; dz <= crown; dz += kRes) {
          const double r = std::sqrt(dx * dx + dy * dy + dz * dz);
          if (r <= crown && r > crown - 2 * kRes && u(rng) < foliage) mark(x + dx, y + dy, top + dz);
        }
  }
  for (int b = 0; b < kBuildings; ++b) {
    const double cx = (2 * u(rng) - 1) * 40, cy = (2 * u(rng) - 1) * 40;
    const double sx = 4 + 6 * u(rng), sy = 4 + 6 * u(rng), z0 = ground(cx, cy) - 0.5, h = 3 + 4 * u(rng);
    for (double x = cx - sx / 2; x <= cx + sx / 2; x += kRes)
      for (double y = cy - sy / 2; y <= cy + sy / 2; y += kRes) {
        const bool wall = std::fabs(x - cx) > sx / 2 - 2 * kRes || std::fabs(y - cy) > sy / 2 - 2 * kRes;
        for (double z = wall ? z0 : z0 + h - 2 * kRes; z <= z0 + h; z += kRes) mark(x, y, z);
      }
  }
  tree.updateInnerOccupancy();
  tree.prune();
  if (!tree.writeBinary(out)) {
    std::fprintf(stderr, "eval_scenes_scan_like_map: %s: cannot write\n", out.c_str());
    return 1;
  }
  std::printf("wrote %s: %ld voxel marks, %zu leaves\n", out.c_str(), marked, tree.getNumLeafNodes());
  return 0;
}
