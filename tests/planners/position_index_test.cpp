// PositionIndex: the box query returns a superset of the ball around the centre, also after items
// are erased, checked against a brute-force scan of the items still inserted.
#include <gtest/gtest.h>

#include <random>
#include <set>
#include <vector>

#include "planners/position_index.h"

using namespace ompl_kino_ro;

TEST(PositionIndex, QueriesAfterErasureMatchABruteForceScan) {
  collision::Bounds bounds;
  bounds.min = Eigen::Vector3d(-10, -20, 0);
  bounds.max = Eigen::Vector3d(10, 20, 3);
  planners::PositionIndex index(bounds, 1.5);
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> ux(-12, 12), uy(-22, 22), uz(-1, 4);  // some outside: clamped
  std::vector<Eigen::Vector3d> points;
  for (std::uint32_t id = 0; id < 2000; ++id) {
    points.emplace_back(ux(rng), uy(rng), uz(rng));
    index.insert(points.back(), id);
  }
  std::vector<bool> present(points.size(), true);
  for (std::uint32_t id = 0; id < points.size(); id += 3) {
    EXPECT_TRUE(index.erase(points[id], id));
    present[id] = false;
  }
  EXPECT_FALSE(index.erase(points[0], 0));  // already gone
  EXPECT_FALSE(index.erase(points[1], 7));  // not in that cell (or not that id)
  EXPECT_EQ(index.size(), static_cast<std::size_t>(std::count(present.begin(), present.end(), true)));
  for (int q = 0; q < 50; ++q) {
    const Eigen::Vector3d c(ux(rng), uy(rng), uz(rng));
    const double radius = 0.5 + q * 0.2;
    std::set<std::uint32_t> found;
    index.forEachNear(c, radius, [&](std::uint32_t id) { EXPECT_TRUE(found.insert(id).second) << "twice: " << id; });
    for (std::uint32_t id = 0; id < points.size(); ++id) {
      if (!present[id]) {
        EXPECT_EQ(found.count(id), 0u) << "erased id " << id << " returned";
      } else if ((points[id] - c).norm() <= radius && bounds.contains(points[id])) {
        EXPECT_EQ(found.count(id), 1u) << "id " << id << " within the radius missed";
      }
    }
  }
}
