// kRRT*'s exact trajectories judged by the independent oracle (tests/oracle), which shares no
// code with the planner: the scene is re-read from the JSON file the problem was built from,
// limits are the PROBLEM's (SetupOptions), never the planner's parameters; maxima, bounds and
// collisions are the oracle's own certified computations.
#include <gtest/gtest.h>

#include <cstdio>

#include "../oracle/from_library.h"
#include "../support/test_budget.h"
#include "ompl_kino_ro/adapters/kino_setup.h"
#include "ompl_kino_ro/adapters/trajectory_path.h"
#include "ompl_kino_ro/planners/kino_rrt_star.h"
#include "ompl_kino_ro/scenes/scene_generators.h"
#include "ompl_kino_ro/scenes/scene_io.h"

namespace ob = ompl::base;
using namespace ompl_kino_ro;

namespace {

constexpr double kSolveTimeS = 1.0;
// The guide search stops at a wall-clock cap (0.25 s by default); on a loaded machine it can stop
// before it finds the corridor's guide, and the test is about what an exact answer satisfies, not
// about speed, so the cap is lifted to the whole solve time.
constexpr double kGuideTimeS = okr_test::budgetS(kSolveTimeS);

// Problem limits below the planner's defaults (7 / 5 / 15), so that obeying the problem is visible.
adapters::SetupOptions problemOptions() {
  adapters::SetupOptions o;
  o.limits.v_max = 5.0;
  o.limits.a_max = 4.0;
  o.limits.j_max = 12.0;
  return o;
}

// The scene written to a JSON file, as a user's problem would come.
struct SceneFile {
  scenes::Scene scene;
  std::string path;
  SceneFile(const std::string& type, unsigned long seed)
      : scene(scenes::makeScene(type, seed)),
        path(std::string(OKR_BINARY_DIR) + "/oracle_planned_" + type + "_" + std::to_string(seed) + ".json") {
    scenes::saveSceneJson(scene, path);
  }
  ~SceneFile() { std::remove(path.c_str()); }
  SceneFile(const SceneFile&) = delete;
  SceneFile& operator=(const SceneFile&) = delete;
};

struct Planned {
  ob::PlannerStatus status;
  core::PiecewiseTrajectory trajectory;
  dynamics::KinoState start, goal;
};

Planned plan(const SceneFile& file, const adapters::SetupOptions& options, unsigned long seed, bool ro, bool refine,
             double planner_v_max = 0.0) {
  auto ss = adapters::makeSetup(scenes::loadSceneJson(file.path), options);
  auto p = std::make_shared<planners::KinoRRTstar>(ss->getSpaceInformation());
  planners::KinoRRTstarOptions planner_options = p->options();
  planner_options.guide_path.max_time_s = kGuideTimeS;
  p->setOptions(planner_options);
  p->setSeed(seed);
  p->setRegionalOptimization(ro);
  p->setRefine(refine);
  if (planner_v_max > 0) p->setVMax(planner_v_max);
  ss->setPlanner(p);
  Planned out{ss->solve(okr_test::budgetS(kSolveTimeS)), {}, ss->startState(), ss->goalState()};
  if (auto path = ss->trajectoryPath()) out.trajectory = path->trajectory();
  return out;
}

struct Case {
  const char* scene;
  unsigned long seed;
  bool ro, refine;
};

std::string caseName(const ::testing::TestParamInfo<Case>& info) {
  return std::string(info.param.scene) + "_seed" + std::to_string(info.param.seed) + (info.param.ro ? "_ro" : "_noro") +
         (info.param.refine ? "_refined" : "");
}

}  // namespace

class OraclePlanned : public ::testing::TestWithParam<Case> {};

TEST_P(OraclePlanned, ExactTrajectorySolvesTheProblem) {
  const Case c = GetParam();
  const SceneFile file(c.scene, c.seed);
  const adapters::SetupOptions options = problemOptions();
  const Planned planned = plan(file, options, c.seed, c.ro, c.refine);
  ASSERT_EQ(planned.status, ob::PlannerStatus::EXACT_SOLUTION);
  const oracle::Report r =
      oracle::check(file.path, oracle::fromLibrary(planned.trajectory), oracle::fromLibrary(options.limits),
                    oracle::fromLibrary(planned.start), oracle::fromLibrary(planned.goal));
  EXPECT_TRUE(r.valid) << r.message;
  EXPECT_GT(r.min_clearance_m, 0.0);
  // The start and goal the oracle checked are the scene file's, at rest.
  EXPECT_EQ(oracle::fromLibrary(planned.start).p, oracle::fromLibrary(file.scene.start));
}

INSTANTIATE_TEST_SUITE_P(Scenes, OraclePlanned,
                         ::testing::Values(Case{"forest", 1, false, false}, Case{"forest", 2, true, false},
                                           Case{"forest", 3, true, true}, Case{"corridor", 1, false, false},
                                           Case{"corridor", 2, true, false}, Case{"corridor", 3, true, true},
                                           Case{"walls", 1, false, false}, Case{"walls", 2, true, false},
                                           Case{"walls", 3, true, true}),
                         caseName);

// A safety margin is kept from every obstacle for the scene's true robot radius: the oracle
// checks the sphere grown by the margin.
TEST(OraclePlannedMargin, ExactTrajectoryKeepsTheSafetyMargin) {
  const SceneFile file("forest", 4);
  adapters::SetupOptions options = problemOptions();
  options.safety_margin_m = 0.1;
  const Planned planned = plan(file, options, 4, true, false);
  ASSERT_EQ(planned.status, ob::PlannerStatus::EXACT_SOLUTION);
  oracle::Scene grown = oracle::loadScene(file.path);
  grown.robot_radius += options.safety_margin_m;
  const oracle::Report r =
      oracle::check(grown, oracle::fromLibrary(planned.trajectory), oracle::fromLibrary(options.limits),
                    oracle::fromLibrary(planned.start), oracle::fromLibrary(planned.goal));
  EXPECT_TRUE(r.valid) << r.message;
}

// Issue 12: a planner parameter above the problem's limit must not yield an exact trajectory that
// the problem rejects (the parameters may only tighten the problem's limits).
TEST(OraclePlannedLimits, PlannerVMaxAboveTheProblemsIsNotObeyedInstead) {
  const SceneFile file("walls", 5);
  adapters::SetupOptions options = problemOptions();
  options.limits.v_max = 3.0;
  const Planned planned = plan(file, options, 5, true, false, /*planner_v_max=*/7.0);
  if (planned.status != ob::PlannerStatus::EXACT_SOLUTION) {
    // Not exact is an honest answer; only an exact one must hold.
    EXPECT_NE(planned.status, ob::PlannerStatus::CRASH);
    return;
  }
  const oracle::Report r =
      oracle::check(file.path, oracle::fromLibrary(planned.trajectory), oracle::fromLibrary(options.limits),
                    oracle::fromLibrary(planned.start), oracle::fromLibrary(planned.goal));
  // The planner clamps its v_max = 7 to the problem's 3 m/s, so an exact answer keeps the problem's limit.
  EXPECT_TRUE(r.within_limits) << "max |v| = " << r.max_speed << " m/s (" << r.message << ")";
  EXPECT_TRUE(r.valid) << r.message;
}
