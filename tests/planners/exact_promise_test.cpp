// What "exact" promises (docs/planner.md § Exact solutions): every solution the planner ever puts
// into the ProblemDefinition as exact — mid-solve, as a caller or callback sees it, and at the end
// — solves the PROBLEM, judged by the independent oracle (tests/oracle, no code shared with the
// planner) with the limits the problem was built with. Planner limits only tighten them.
#include <gtest/gtest.h>

#include <ompl/base/PlannerTerminationCondition.h>
#include <cstdio>
#include <set>

#include "../oracle/from_library.h"
#include "ompl_kino_ro/adapters/kino_setup.h"
#include "ompl_kino_ro/adapters/trajectory_path.h"
#include "ompl_kino_ro/planners/kino_rrt_star.h"
#include "ompl_kino_ro/scenes/scene_generators.h"
#include "ompl_kino_ro/scenes/scene_io.h"

namespace ob = ompl::base;
using namespace ompl_kino_ro;

namespace {

constexpr unsigned long kIterations = 1500;

struct SceneFile {
  scenes::Scene scene;
  std::string path;
  SceneFile(const std::string& type, unsigned long seed)
      : scene(scenes::makeScene(type, seed)),
        path(std::string(OKR_BINARY_DIR) + "/exact_promise_" + type + "_" + std::to_string(seed) + ".json") {
    scenes::saveSceneJson(scene, path);
  }
  ~SceneFile() { std::remove(path.c_str()); }
  SceneFile(const SceneFile&) = delete;
  SceneFile& operator=(const SceneFile&) = delete;
};

oracle::Report judge(const SceneFile& file, const adapters::KinoSetup& ss, const core::PiecewiseTrajectory& t,
                     const dynamics::DynamicLimits& limits) {
  return oracle::check(file.path, oracle::fromLibrary(t), oracle::fromLibrary(limits),
                       oracle::fromLibrary(ss.startState()), oracle::fromLibrary(ss.goalState()));
}

std::shared_ptr<planners::KinoRRTstar> planner(adapters::KinoSetup& ss, unsigned long seed) {
  auto p = std::make_shared<planners::KinoRRTstar>(ss.getSpaceInformation());
  p->setSeed(seed);
  p->setDeterministic(true);
  p->setMaxIterations(kIterations);
  ss.setPlanner(p);
  return p;
}

}  // namespace

// At every intermediate report (published improvement) and at the end, every exact solution in
// the ProblemDefinition passes the oracle.
TEST(ExactPromise, EveryExactPathInTheProblemDefinitionSolvesTheProblem) {
  const SceneFile file("forest", 21);
  adapters::SetupOptions options;
  options.limits = {5.0, 4.0, 12.0};  // below the planner's defaults: obeying the problem is visible
  auto ss = adapters::makeSetup(file.scene, options);
  auto p = planner(*ss, 21);
  p->setRefine(true);
  const auto pdef = ss->getProblemDefinition();
  int reports = 0, exact_seen = 0, exact_rejected = 0;
  std::string why;
  std::set<const ob::Path*> judged;  // each solution is judged once, when first seen
  const auto judgeAll = [&] {
    for (const ob::PlannerSolution& sol : pdef->getSolutions()) {
      if (sol.approximate_ || !judged.insert(sol.path_.get()).second) continue;
      ++exact_seen;
      const auto path = std::dynamic_pointer_cast<adapters::TrajectoryPath>(sol.path_);
      const oracle::Report r = judge(file, *ss, path->trajectory(), options.limits);
      if (!r.valid) {
        ++exact_rejected;
        why = r.message;
      }
    }
  };
  pdef->setIntermediateSolutionCallback([&](const ob::Planner*, const std::vector<const ob::State*>&, ob::Cost) {
    ++reports;
    judgeAll();
  });
  ASSERT_EQ(ss->solve(ob::plannerNonTerminatingCondition()), ob::PlannerStatus::EXACT_SOLUTION);
  judgeAll();
  EXPECT_GT(reports, 0);
  EXPECT_GE(exact_seen, reports);  // each report sees the one just published
  EXPECT_EQ(exact_rejected, 0) << why;
  EXPECT_EQ(p->statistics().checks_failed, 0u) << p->statistics().validation_message;
  EXPECT_EQ(p->statistics().improvements, static_cast<unsigned long>(reports));
}

// v_max = 7 on the planner, 3 m/s in the problem: the planner plans with 3 (clamped, a warning)
// and the exact trajectory keeps 3.
TEST(ExactPromise, APlannerLimitAboveTheProblemsIsClampedToIt) {
  const SceneFile file("walls", 5);
  adapters::SetupOptions options;
  options.limits = {3.0, 4.0, 12.0};
  auto ss = adapters::makeSetup(file.scene, options);
  auto p = planner(*ss, 5);
  p->setVMax(7.0);
  p->setJMax(30.0);
  const ob::PlannerStatus st = ss->solve(ob::plannerNonTerminatingCondition());
  EXPECT_EQ(p->planningLimits().v_max, 3.0);
  EXPECT_EQ(p->planningLimits().j_max, 12.0);
  EXPECT_EQ(p->problemLimits().v_max, 3.0);
  EXPECT_EQ(p->getVMax(), 7.0);  // the parameter keeps the value set; only its effect is clamped
  ASSERT_EQ(st, ob::PlannerStatus::EXACT_SOLUTION);
  const oracle::Report r = judge(file, *ss, ss->trajectoryPath()->trajectory(), options.limits);
  EXPECT_TRUE(r.valid) << r.message;
  EXPECT_LE(r.max_speed, 3.0 * (1 + 1e-9));
}

// A planner limit below the problem's tightens it: the exact trajectory keeps the planner's.
TEST(ExactPromise, APlannerLimitBelowTheProblemsTightensIt) {
  const SceneFile file("forest", 22);
  auto ss = adapters::makeSetup(file.scene);
  auto p = planner(*ss, 22);
  p->setVMax(3.0);
  ASSERT_EQ(ss->solve(ob::plannerNonTerminatingCondition()), ob::PlannerStatus::EXACT_SOLUTION);
  EXPECT_EQ(p->planningLimits().v_max, 3.0);
  EXPECT_EQ(p->problemLimits().v_max, ss->limits().v_max);
  const oracle::Report r = judge(file, *ss, ss->trajectoryPath()->trajectory(), p->planningLimits());
  EXPECT_TRUE(r.valid) << r.message;
}
