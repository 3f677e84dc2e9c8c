// VoxelMap::setRun marks exactly the voxels that single set() calls mark, for runs that start
// and end anywhere in a 64-bit word or span several words (the OctoMap loader fills pruned
// leaves with it).
#include <gtest/gtest.h>

#include <random>

#include "collision/voxel_map.h"

namespace {

using ompl_kino_ro::collision::VoxelMap;

TEST(VoxelMap, SetRunMarksTheSameVoxelsAsSingleSets) {
  constexpr long kNx = 203, kNy = 7, kNz = 5;  // rows not aligned to 64-bit words
  constexpr int kRuns = 200;
  std::mt19937 rng(42);
  VoxelMap runs(Eigen::Vector3d::Zero(), 0.1, kNx, kNy, kNz), single(Eigen::Vector3d::Zero(), 0.1, kNx, kNy, kNz);
  for (int r = 0; r < kRuns; ++r) {
    const long i = std::uniform_int_distribution<long>(0, kNx - 1)(rng);
    const long n = std::uniform_int_distribution<long>(1, kNx - i)(rng);
    const long j = std::uniform_int_distribution<long>(0, kNy - 1)(rng);
    const long k = std::uniform_int_distribution<long>(0, kNz - 1)(rng);
    runs.setRun(i, j, k, n);
    for (long x = i; x < i + n; ++x) single.set(x, j, k);
  }
  for (long k = 0; k < kNz; ++k)
    for (long j = 0; j < kNy; ++j)
      for (long i = 0; i < kNx; ++i) ASSERT_EQ(runs.get(i, j, k), single.get(i, j, k)) << i << " " << j << " " << k;
  EXPECT_EQ(runs.count(), single.count());
  EXPECT_GT(runs.count(), 0u);
}

}  // namespace
