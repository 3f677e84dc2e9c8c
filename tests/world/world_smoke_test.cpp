#include <gtest/gtest.h>

#include "ompl_kino_ro/world/world.h"

using namespace ompl_kino_ro::world;

TEST(WorldSmoke, Builds) {
  Bounds b{{-5, -5, 0}, {5, 5, 3}};
  World w(b, {Obstacle::box({0, 0, 1}, {1, 1, 2}, 0.3)});
  EXPECT_FALSE(w.isFree({0, 0, 1}));
  EXPECT_TRUE(w.isFree({3, 3, 1}));
}
