// KinoFMTstar (kFMT*-w/ and -w/o): exact trajectories on the seeded scenes judged by the independent
// oracle (tests/oracle, which shares no code with the planner: the scene is re-read from the JSON
// file, the limits are the problem's); honest statuses where it fails; determinism under a sample
// budget; OMPL conventions (parameters, progress properties, planner data).
#include <gtest/gtest.h>

#include <ompl/base/PlannerData.h>

#include <cstdio>
#include <stdexcept>
#include <string>

#include "../oracle/from_library.h"
#include "../support/test_budget.h"
#include "ompl_kino_ro/adapters/kino_setup.h"
#include "ompl_kino_ro/adapters/trajectory_path.h"
#include "ompl_kino_ro/planners/kino_fmt_star.h"
#include "ompl_kino_ro/scenes/scene_generators.h"
#include "ompl_kino_ro/scenes/scene_io.h"

namespace ob = ompl::base;
using namespace ompl_kino_ro;

namespace {

// Count-based budget (deterministic mode): a solve is the same on a loaded machine as on a quiet one.
constexpr unsigned long kMaxSamples = 2000;
constexpr double kWallCapS = 20.0;  // a safety cap only; the sample budget ends the search first

struct SceneFile {
  scenes::Scene scene;
  std::string path;
  SceneFile(const std::string& type, unsigned long seed)
      : scene(scenes::makeScene(type, seed)),
        path(std::string(OKR_BINARY_DIR) + "/kfmt_" + type + "_" + std::to_string(seed) + ".json") {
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
  planners::KinoFMTstar::Statistics stats;
  double cost = 0.0;
};

Planned plan(const std::string& scene_path, unsigned long seed, bool ro, unsigned long max_samples = kMaxSamples,
             const adapters::SetupOptions& problem = {}) {
  auto ss = adapters::makeSetup(scenes::loadSceneJson(scene_path), problem);
  auto p = std::make_shared<planners::KinoFMTstar>(ss->getSpaceInformation());
  p->setSeed(seed);
  p->setRegionalOptimization(ro);
  p->setDeterministic(true);
  p->setMaxSamples(max_samples);
  ss->setPlanner(p);
  Planned out{ss->solve(okr_test::budgetS(kWallCapS)), {}, ss->startState(), ss->goalState(), {}, 0.0};
  out.stats = p->statistics();
  if (auto path = ss->trajectoryPath()) out.trajectory = path->trajectory();
  if (ss->getProblemDefinition()->hasSolution())
    out.cost = ss->getProblemDefinition()
                   ->getSolutionPath()
                   ->cost(ss->getProblemDefinition()->getOptimizationObjective())
                   .value();
  return out;
}

struct Case {
  const char* scene;
  unsigned long seed;
  bool ro;
  bool must_solve;  ///< the budget suffices on this scene and seed
};

std::string caseName(const ::testing::TestParamInfo<Case>& info) {
  return std::string(info.param.scene) + "_seed" + std::to_string(info.param.seed) + (info.param.ro ? "_ro" : "_noro");
}

}  // namespace

class KinoFMTstarOracle : public ::testing::TestWithParam<Case> {};

// An exact answer solves the problem by the oracle's account. Anything else must be reported
// honestly: an approximate answer is not marked validated and starts at the start. On forest and
// walls the sample budget suffices (`must_solve`); on cave and corridor (narrow holes through thick
// walls) kFMT* may run out of it, which the benchmark measures (docs/baselines.md).
TEST_P(KinoFMTstarOracle, ExactTrajectorySolvesTheProblemOrFailsHonestly) {
  const Case c = GetParam();
  const SceneFile file(c.scene, c.seed);
  const Planned planned = plan(file.path, c.seed, c.ro);
  EXPECT_GE(planned.stats.batches, 1u);
  if (!c.ro) {
    EXPECT_EQ(planned.stats.ro_calls, 0u);
  }
  if (c.must_solve) {
    EXPECT_EQ(planned.status, ob::PlannerStatus::EXACT_SOLUTION)
        << "batches " << planned.stats.batches << ", samples " << planned.stats.samples;
  }
  if (planned.status != ob::PlannerStatus::EXACT_SOLUTION) {
    EXPECT_FALSE(planned.stats.validated);
    EXPECT_TRUE(planned.stats.stopped_by_samples);
    if (planned.status == ob::PlannerStatus::APPROXIMATE_SOLUTION) {
      ASSERT_FALSE(planned.trajectory.empty());
      EXPECT_LT((planned.trajectory.segments().front().position(0.0) - planned.start.p).norm(), 1e-9);
    }
    return;
  }
  EXPECT_TRUE(planned.stats.validated);
  const oracle::Report r = oracle::check(file.path, oracle::fromLibrary(planned.trajectory),
                                         oracle::fromLibrary(adapters::SetupOptions{}.limits),
                                         oracle::fromLibrary(planned.start), oracle::fromLibrary(planned.goal));
  EXPECT_TRUE(r.valid) << r.message;
  EXPECT_GT(r.min_clearance_m, 0.0);
}

INSTANTIATE_TEST_SUITE_P(Scenes, KinoFMTstarOracle,
                         ::testing::Values(Case{"forest", 1, true, true}, Case{"forest", 2, false, true},
                                           Case{"cave", 1, true, false}, Case{"cave", 2, false, false},
                                           Case{"corridor", 1, true, false}, Case{"corridor", 2, false, false},
                                           Case{"walls", 1, true, true}, Case{"walls", 2, false, true}),
                         caseName);

// Too few samples to reach the goal: no exact claim, and the approximate answer (if any) starts at
// the start and is not marked validated.
TEST(KinoFMTstar, TooSmallABudgetIsReportedHonestly) {
  const SceneFile file("walls", 3);
  const Planned planned = plan(file.path, 3, true, /*max_samples=*/10);
  EXPECT_NE(planned.status, ob::PlannerStatus::EXACT_SOLUTION);
  EXPECT_FALSE(planned.stats.validated);
  EXPECT_TRUE(planned.stats.stopped_by_samples);
  if (!planned.trajectory.empty()) {
    const auto& s = planned.trajectory.segments().front();
    EXPECT_LT((s.position(0.0) - planned.start.p).norm(), 1e-9);
  }
}

// Exact means exact for the problem: with problem limits below the planner's defaults (and a planner
// v_max above them, which may only tighten), the oracle checks the problem's limits.
TEST(KinoFMTstar, ExactSolutionsKeepTheProblemsLimits) {
  const SceneFile file("forest", 4);
  adapters::SetupOptions problem;
  problem.limits.v_max = 5.0;
  problem.limits.a_max = 4.0;
  problem.limits.j_max = 12.0;
  auto ss = adapters::makeSetup(scenes::loadSceneJson(file.path), problem);
  auto p = std::make_shared<planners::KinoFMTstar>(ss->getSpaceInformation());
  p->setSeed(4);
  p->setDeterministic(true);
  p->setMaxSamples(kMaxSamples);
  p->setParameter("v_max", "7");  // above the problem's 5 m/s: clamped to it
  ss->setPlanner(p);
  ASSERT_EQ(ss->solve(okr_test::budgetS(kWallCapS)), ob::PlannerStatus::EXACT_SOLUTION);
  EXPECT_EQ(p->planningLimits().v_max, 5.0);
  EXPECT_EQ(p->problemLimits().j_max, 12.0);
  const oracle::Report r = oracle::check(file.path, oracle::fromLibrary(ss->trajectoryPath()->trajectory()),
                                         oracle::fromLibrary(problem.limits), oracle::fromLibrary(ss->startState()),
                                         oracle::fromLibrary(ss->goalState()));
  EXPECT_TRUE(r.within_limits) << "max |v| = " << r.max_speed << " m/s (" << r.message << ")";
  EXPECT_TRUE(r.valid) << r.message;
}

// A seed and a sample budget give the same trajectory twice.
TEST(KinoFMTstar, DeterministicWithASeedAndASampleBudget) {
  const SceneFile file("forest", 5);
  const Planned a = plan(file.path, 7, true, 3000), b = plan(file.path, 7, true, 3000);
  ASSERT_EQ(ob::PlannerStatus::StatusType(a.status), ob::PlannerStatus::StatusType(b.status));
  ASSERT_EQ(a.trajectory.size(), b.trajectory.size());
  for (std::size_t i = 0; i < a.trajectory.size(); ++i) {
    EXPECT_EQ(a.trajectory.segments()[i].duration, b.trajectory.segments()[i].duration);
    EXPECT_EQ(a.trajectory.segments()[i].coeffs, b.trajectory.segments()[i].coeffs);
  }
  EXPECT_EQ(a.stats.samples, b.stats.samples);
  EXPECT_EQ(a.stats.edge_checks, b.stats.edge_checks);
}

// The parameters are declared from the table, range-checked, and RO on/off is one parameter.
TEST(KinoFMTstar, ParametersAndProgressProperties) {
  auto ss = adapters::makeSetup(scenes::makeScene("forest", 1));
  auto p = std::make_shared<planners::KinoFMTstar>(ss->getSpaceInformation());
  for (const auto& row : planners::kinoFMTstarParameters().parameters())
    EXPECT_TRUE(p->params().hasParam(row.name)) << row.name;
  EXPECT_TRUE(p->params().setParam("regional_optimization", "0"));
  EXPECT_FALSE(p->getRegionalOptimization());
  EXPECT_FALSE(p->params().setParam("near_cost_bound", "100"));  // outside its range
  EXPECT_THROW(p->setParameter("batch_size", "-5"), std::invalid_argument);
  EXPECT_THROW(p->setParameter("no_such_parameter", "1"), std::invalid_argument);
  for (const char* name : {"best cost REAL", "samples INTEGER", "batches INTEGER", "ro calls INTEGER"})
    EXPECT_EQ(p->getPlannerProgressProperties().count(name), 1u) << name;
  // A solve's planner data: a tree from the start, with the goal as a goal vertex.
  p->setSeed(3);
  p->setDeterministic(true);
  p->setMaxSamples(3000);
  ss->setPlanner(p);
  ASSERT_EQ(ss->solve(okr_test::budgetS(kWallCapS)), ob::PlannerStatus::EXACT_SOLUTION);
  ob::PlannerData data(ss->getSpaceInformation());
  p->getPlannerData(data);
  EXPECT_EQ(data.numStartVertices(), 1u);
  EXPECT_EQ(data.numGoalVertices(), 1u);
  EXPECT_EQ(data.numEdges() + 1, data.numVertices());
  EXPECT_EQ(data.properties.at("validated BOOLEAN"), "1");
}
