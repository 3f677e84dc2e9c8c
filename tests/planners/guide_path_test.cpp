// The sampler's geometric guide (src/planners/guide_path.h): where no cell centre fits a gap, the strict
// pass fails and the relaxed pass must still get expansions to find the guide. Corridor seeds 7 and 18
// are such scenes: before the strict pass was limited to its share, it spent the whole budget and the
// tree searched without a guide (no exact plan in 10 s).
#include <gtest/gtest.h>

#include <limits>

#include "ompl_kino_ro/scenes/scene_io.h"
#include "planners/guide_path.h"

namespace {

using namespace ompl_kino_ro;

planners::GuideResult guideFor(const std::string& scene_name, unsigned long seed) {
  const scenes::Scene scene = scenes::loadOrGenerateScene(scene_name, seed);
  const auto world = scenes::buildWorld(scene);
  planners::GuideOptions options;  // the planner's defaults, without the wall-clock cap (load-independent)
  options.max_time_s = std::numeric_limits<double>::infinity();
  return planners::findGuidePath(*world, scene.start, scene.goal, options);
}

TEST(GuidePath, TheRelaxedPassFindsTheCorridorGuideWhenTheStrictPassCannot) {
  for (unsigned long seed : {7UL, 18UL}) {
    const planners::GuideResult g = guideFor("corridor", seed);
    ASSERT_TRUE(g.found) << "corridor seed " << seed << ", " << g.expansions << " expansions";
    EXPECT_TRUE(g.relaxed) << seed;
    EXPECT_LE(g.expansions, static_cast<std::size_t>(planners::GuideOptions{}.max_expansions)) << seed;
    // The guide runs from start to goal across the three walls (at y = -16.75, 0, 16.75).
    EXPECT_LT(g.waypoints.front().y(), -20.0);
    EXPECT_GT(g.waypoints.back().y(), 20.0);
  }
}

TEST(GuidePath, AStrictGuideIsKeptWhereTheRobotFitsTheCells) {
  const planners::GuideResult g = guideFor("forest", 1);
  ASSERT_TRUE(g.found);
  EXPECT_FALSE(g.relaxed);
}

}  // namespace
