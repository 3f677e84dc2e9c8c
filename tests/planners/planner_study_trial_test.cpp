// A planner-study harness trial with kRRT* in deterministic mode (seed + sample budget): the same
// problem and seed give the same record twice, and the trajectory the harness validated also passes
// the independent oracle (tests/oracle, which shares no code with the planner or the harness; the
// scene is re-read from a JSON file).
#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "../oracle/from_library.h"
#include "ompl_kino_ro/adapters/planner_study.h"
#include "ompl_kino_ro/planners/kino_rrt_star.h"
#include "ompl_kino_ro/scenes/scene_io.h"

using namespace ompl_kino_ro;

namespace {

// Samples per trial: enough for a first solution on forest seed 1 and walls seed 1 with either mode.
constexpr unsigned long kSamples = 400;

adapters::PlannerConfig deterministicKrrt(bool ro) {
  return {ro ? "kRRTstar_RO" : "kRRTstar_noRO", [ro](const ompl::control::SpaceInformationPtr& si, unsigned long seed) {
            auto p = std::make_shared<planners::KinoRRTstar>(si);
            p->setRegionalOptimization(ro);
            p->setSeed(seed);
            p->setDeterministic(true);
            p->setMaxIterations(kSamples);
            return p;
          }};
}

struct Case {
  const char* scene;
  bool ro;
};

}  // namespace

class PlannerStudyTrial : public ::testing::TestWithParam<Case> {};

TEST_P(PlannerStudyTrial, SameSeedSameRecordAndTheOracleAgrees) {
  const Case c = GetParam();
  const adapters::StudyProblem problem = adapters::makeStudyProblem(c.scene, 1);
  // The budget is the sample count; the time limit only guards against a hang.
  const adapters::RunBudget budget{60.0};
  const adapters::TrialRun a =
      adapters::runTrial(problem, deterministicKrrt(c.ro), budget, adapters::GoalCheck::exact_ends);
  const adapters::TrialRun b =
      adapters::runTrial(problem, deterministicKrrt(c.ro), budget, adapters::GoalCheck::exact_ends);
  ASSERT_TRUE(a.record.exact);
  EXPECT_TRUE(a.record.validated) << a.record.message;
  EXPECT_EQ(ompl::base::PlannerStatus::StatusType(a.record.status),
            ompl::base::PlannerStatus::StatusType(b.record.status));
  EXPECT_EQ(a.record.validated, b.record.validated);
  EXPECT_EQ(a.record.cost_over_rho, b.record.cost_over_rho);  // bit for bit
  ASSERT_EQ(a.record.improvements.size(), b.record.improvements.size());
  for (std::size_t i = 0; i < a.record.improvements.size(); ++i)
    EXPECT_EQ(a.record.improvements[i].second, b.record.improvements[i].second) << i;
  ASSERT_FALSE(a.record.improvements.empty());
  EXPECT_LE(a.record.cost_over_rho, a.record.improvements.front().second * (1 + 1e-9));

  // One file per test case: ctest runs the cases of a scene in parallel processes.
  const std::string path =
      std::string(OKR_BINARY_DIR) + "/planner_study_trial_" + c.scene + (c.ro ? "_ro" : "_noro") + ".json";
  scenes::saveSceneJson(problem.scene, path);
  const oracle::Report r =
      oracle::check(path, oracle::fromLibrary(a.score.trajectory), oracle::fromLibrary(a.setup->limits()),
                    oracle::fromLibrary(a.setup->startState()), oracle::fromLibrary(a.setup->goalState()));
  std::remove(path.c_str());
  EXPECT_TRUE(r.valid) << r.message;
}

INSTANTIATE_TEST_SUITE_P(Scenes, PlannerStudyTrial,
                         ::testing::Values(Case{"forest", true}, Case{"forest", false}, Case{"walls", true}),
                         [](const ::testing::TestParamInfo<Case>& info) {
                           return std::string(info.param.scene) + (info.param.ro ? "_ro" : "_noro");
                         });
