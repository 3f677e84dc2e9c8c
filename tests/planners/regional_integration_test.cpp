// How kRRT* integrates the regional optimizer (RO): the goal edge gated by the collision shape
// only, candidates tried in order until the first success, consistent RO counters, the presets.
#include <gtest/gtest.h>

#include <ompl/base/PlannerData.h>
#include <ompl/base/PlannerTerminationCondition.h>
#include <vector>

#include "../adapters/adapters_test_util.h"
#include "../support/test_budget.h"
#include "ompl_kino_ro/adapters/kino_setup.h"
#include "ompl_kino_ro/adapters/trajectory_path.h"
#include "ompl_kino_ro/evaluation/trajectory_validator.h"
#include "ompl_kino_ro/planners/kino_rrt_star.h"
#include "ompl_kino_ro/scenes/scene_generators.h"
#include "planners/regional_attempts.h"
#include "planners/ro_budget.h"

namespace ob = ompl::base;
using namespace ompl_kino_ro;
using planners::RegionalAttempt;

namespace {

// 12 m from start to goal (both at rest) with a pillar that the straight edge clips by 0.1 m:
// one collision interval that re-emerges, far longer than ChooseParent's 2-5 m gate.
std::shared_ptr<collision::World> clippedPillarWorld() {
  collision::Bounds b;
  b.min = {0, -5, 0};
  b.max = {16, 5, 3};
  return std::make_shared<collision::World>(
      b, std::vector<collision::Obstacle>{collision::Obstacle::box({8, 0.7, 1.5}, {0.6, 1.0, 3})});
}

std::shared_ptr<adapters::KinoSetup> clippedPillarSetup() {
  return adapters::makeSetup(clippedPillarWorld(), dynamics::KinoState::atRest({2, 0, 1.5}),
                             dynamics::KinoState::atRest({14, 0, 1.5}));
}

std::shared_ptr<planners::KinoRRTstar> plannerFor(adapters::KinoSetup& ss, unsigned long seed) {
  auto p = std::make_shared<planners::KinoRRTstar>(ss.getSpaceInformation());
  p->setRegionalOptimization(true);
  p->setSeed(seed);
  ss.setPlanner(p);
  return p;
}

// Only the initialization runs: the direct start -> goal shot and the guide, no sample.
ob::PlannerStatus directShotOnly(adapters::KinoSetup& ss) {
  return ss.solve(ob::PlannerTerminationCondition([] { return true; }));
}

}  // namespace

// The direct shot is a 12 m goal edge: with the authors' goal rule (shape only) RO repairs it at
// once, and the solution is that RO edge (two pieces, two tree edges); with the ChooseParent gates
// on the goal edge (the rule before issue 10) RO is not even called.
TEST(RegionalIntegration, GoalEdgeIsGatedByTheCollisionShapeOnly) {
  {
    auto ss = clippedPillarSetup();
    auto p = plannerFor(*ss, 1);
    ASSERT_EQ(directShotOnly(*ss), ob::PlannerStatus::EXACT_SOLUTION);
    const auto& st = p->statistics();
    EXPECT_EQ(st.ro_goal_calls, 1u);
    EXPECT_EQ(st.ro_goal_successes, 1u);
    EXPECT_EQ(st.ro_path_edges, 2u);  // the junction node splits the RO edge in two tree edges
    EXPECT_EQ(ss->trajectoryPath()->segments().size(), 2u);
    const evaluation::TrajectoryValidator v(ss->world(), ss->limits());
    EXPECT_TRUE(v.validate(ss->trajectoryPath()->trajectory(), ss->startState(), ss->goalState()).valid);
    EXPECT_TRUE(p->treeIsConsistent());
  }
  {
    auto ss = clippedPillarSetup();
    auto p = plannerFor(*ss, 1);
    p->setParameter("ro_goal_gates", "1");
    EXPECT_NE(directShotOnly(*ss), ob::PlannerStatus::EXACT_SOLUTION);
    EXPECT_EQ(p->statistics().ro_goal_calls, 0u);
    EXPECT_EQ(p->statistics().ro_eligible, 0u);
  }
}

// The attempt order of ChooseParent: in the given order, ineligible candidates are free, the
// first success wins, the budget and the cost bound stop the search, max_attempts counts calls.
TEST(RegionalIntegration, CandidatesAreTriedInOrderUntilTheFirstSuccess) {
  using A = RegionalAttempt;
  const std::vector<A> outcomes = {A::kIneligible, A::kFailed, A::kIneligible, A::kFailed, A::kSuccess, A::kSuccess};
  std::vector<int> tried;
  const auto run = [&](const std::vector<A>& o, int max_attempts) {
    tried.clear();
    return planners::firstRegionalSuccess(static_cast<int>(o.size()), max_attempts, [&](int i) {
      tried.push_back(i);
      return o[static_cast<std::size_t>(i)];
    });
  };
  EXPECT_EQ(run(outcomes, 0), 4);
  EXPECT_EQ(tried, (std::vector<int>{0, 1, 2, 3, 4}));
  EXPECT_EQ(run(outcomes, 3), 4);  // two failed calls, the third call succeeds
  EXPECT_EQ(run(outcomes, 2), -1);
  EXPECT_EQ(tried, (std::vector<int>{0, 1, 2, 3}));
  EXPECT_EQ(run(outcomes, 1), -1);
  EXPECT_EQ(tried, (std::vector<int>{0, 1}));
  EXPECT_EQ(run({A::kFailed, A::kOverBudget, A::kSuccess}, 0), -1);
  EXPECT_EQ(tried, (std::vector<int>{0, 1}));
  EXPECT_EQ(run({A::kIneligible, A::kTooCostly, A::kSuccess}, 0), -1);
  EXPECT_EQ(run({A::kIneligible, A::kIneligible}, 1), -1);
  EXPECT_EQ(tried, (std::vector<int>{0, 1}));
}

// The RO counters of a forest run with RO unbudgeted: path edges <= RO edges in the tree <= RO
// edges attached <= pieces × successes, nodes <= edges, successes <= calls <= eligible; the tree
// stays consistent (every RO edge starts at its parent's state and ends at its node's); the
// counters reach the planner data and the progress properties.
TEST(RegionalIntegration, CountersAreConsistent) {
  auto ss = adapters::makeSetup(scenes::makeScene("forest", 3));
  auto p = plannerFor(*ss, 3);
  p->setParameter("ro_time_fraction", "1");
  p->setParameter("ro_max_attempts", "0");
  ss->solve(okr_test::budgetS(0.5));
  const auto& st = p->statistics();
  ASSERT_GT(st.ro_successes, 0u) << "no RO success: the counters were not exercised";
  const unsigned long in_tree = p->regionalEdgesInTree();
  EXPECT_LE(st.ro_path_edges, in_tree);
  EXPECT_LE(in_tree, st.ro_edges);
  EXPECT_LE(st.ro_nodes, st.ro_edges);
  EXPECT_LE(st.ro_edges, static_cast<unsigned long>(p->getRoPieces()) * st.ro_successes);
  EXPECT_LE(st.ro_successes, st.ro_calls);
  EXPECT_LE(st.ro_calls, st.ro_eligible);
  EXPECT_LE(st.ro_goal_successes, st.ro_goal_calls);
  EXPECT_LE(st.ro_goal_calls, st.ro_calls);
  EXPECT_EQ(st.ro_skipped_budget, 0u);
  EXPECT_TRUE(p->treeIsConsistent());
  ob::PlannerData data(ss->getSpaceInformation());
  p->getPlannerData(data);
  EXPECT_EQ(data.properties.at("ro calls INTEGER"), std::to_string(st.ro_calls));
  EXPECT_EQ(data.properties.at("ro nodes INTEGER"), std::to_string(st.ro_nodes));
  EXPECT_EQ(data.properties.at("ro path edges INTEGER"), std::to_string(st.ro_path_edges));
  const auto& progress = p->getPlannerProgressProperties();
  ASSERT_TRUE(progress.count("ro nodes INTEGER"));
  EXPECT_EQ(progress.at("ro nodes INTEGER")(), std::to_string(st.ro_nodes));
}

// preset=paper sets the authors' front end and nothing else; later settings override it;
// preset=default restores the defaults it covers; an unknown preset is rejected with the names.
TEST(RegionalIntegration, PaperPresetSetsWhatItSays) {
  auto ss = clippedPillarSetup();
  auto p = plannerFor(*ss, 5);
  p->setRegionalOptimization(false);
  p->setRho(80);
  ASSERT_TRUE(p->params().setParam("preset", "paper"));
  const planners::KinoRRTstarOptions& o = p->options();
  EXPECT_EQ(o.preset, "paper");
  EXPECT_DOUBLE_EQ(o.sampler.lateral_sigma, 4.5);
  EXPECT_DOUBLE_EQ(o.sampler.vertical_sigma, 1.0);
  EXPECT_DOUBLE_EQ(o.sampler.speed_mean, 4.0);
  EXPECT_DOUBLE_EQ(o.sampler.speed_sigma, 1.5);
  EXPECT_DOUBLE_EQ(o.sampler.heading_sigma, 0.3);
  EXPECT_DOUBLE_EQ(o.sampler.uniform_fraction, 0.0);
  EXPECT_DOUBLE_EQ(o.sampler.frontier_fraction, 0.0);
  EXPECT_DOUBLE_EQ(o.near_cost_bound_s, 4.0);
  EXPECT_DOUBLE_EQ(o.near_ball_radius_m, 29.9);
  EXPECT_FALSE(o.time_enlargement);
  EXPECT_EQ(o.regional.max_attempts, 0);
  EXPECT_DOUBLE_EQ(o.regional.time_fraction, 1.0);
  EXPECT_FALSE(o.regional.budget_adapts);
  EXPECT_DOUBLE_EQ(o.regional.gates.min_distance_m, 2.0);
  EXPECT_DOUBLE_EQ(o.regional.gates.max_distance_m, 5.0);
  EXPECT_DOUBLE_EQ(o.regional.gates.max_collision_duration_s, 0.5);
  EXPECT_DOUBLE_EQ(o.regional.gates.min_progress_m, 3.0);
  EXPECT_FALSE(o.regional.goal_uses_gates);
  EXPECT_EQ(o.regional.method, "paper");
  EXPECT_EQ(o.regional.optimizer.loop.max_iterations, 29);
  // Not covered: RO on/off, ρ, seed.
  EXPECT_FALSE(o.regional.enabled);
  EXPECT_DOUBLE_EQ(o.rho, 80.0);
  EXPECT_EQ(o.seed, 5u);
  EXPECT_EQ(p->params()["preset"].getValue(), "paper");
  // Applied when set: a later parameter wins.
  p->setParameter("sample_speed_mean", "6");
  EXPECT_DOUBLE_EQ(o.sampler.speed_mean, 6.0);
  p->setParameter("preset", "default");
  const planners::KinoRRTstarOptions d;
  EXPECT_DOUBLE_EQ(o.sampler.speed_mean, d.sampler.speed_mean);
  EXPECT_DOUBLE_EQ(o.sampler.lateral_sigma, d.sampler.lateral_sigma);
  EXPECT_DOUBLE_EQ(o.near_ball_radius_m, 0.0);
  EXPECT_EQ(o.regional.max_attempts, d.regional.max_attempts);
  EXPECT_TRUE(o.time_enlargement);
  EXPECT_FALSE(o.regional.enabled);
  try {
    p->setParameter("preset", "authors");
    FAIL() << "unknown preset accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("default,paper"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(p->params().setParam("preset", "authors"));
  EXPECT_EQ(o.preset, "default");
}

// The paper preset plans: fixed balls, no caps, exact and independently valid solutions.
TEST(RegionalIntegration, PaperPresetSolvesAWindowProblem) {
  auto ss = adapters::makeSetup(okr_test::wallWithGap(1.2), dynamics::KinoState::atRest({2, -3, 1.5}),
                                dynamics::KinoState::atRest({18, 3, 1.5}));
  auto p = plannerFor(*ss, 2);
  p->setParameter("preset", "paper");
  ASSERT_EQ(ss->solve(okr_test::budgetS(0.5)), ob::PlannerStatus::EXACT_SOLUTION);
  const evaluation::TrajectoryValidator v(ss->world(), ss->limits());
  EXPECT_TRUE(v.validate(ss->trajectoryPath()->trajectory(), ss->startState(), ss->goalState()).valid);
  EXPECT_TRUE(p->treeIsConsistent());
  EXPECT_GT(p->statistics().steerCallsPerSample(), 0.0);
}

// The work clock prices an RO call at ro_call_cost samples: with a quarter share and a price of
// 10, the first call is free, a second after 30 samples is over the budget (20 > 0.25 · 50), a
// second after 60 samples is within it (20 <= 0.25 · 80); the wall clock reads the times instead.
TEST(RegionalIntegration, WorkClockBudgetPricesCallsInSamples) {
  planners::RegionalEdgeOptions o;
  o.time_fraction = 0.25;
  o.budget_adapts = false;
  o.call_cost_samples = 10;
  ASSERT_EQ(o.budget_clock, "work");
  EXPECT_TRUE(planners::roBudgetAllows(o, {1e9, 0.0, 0, 0, 0}));
  EXPECT_TRUE(planners::roBudgetAllows(o, {1e9, 0.0, 1, 0, 30}));
  EXPECT_FALSE(planners::roBudgetAllows(o, {0.0, 1e9, 2, 0, 30}));
  EXPECT_TRUE(planners::roBudgetAllows(o, {1e9, 0.0, 2, 0, 60}));
  o.budget_adapts = true;  // 2 calls, 0 successes: scale 1 / 1.2
  EXPECT_FALSE(planners::roBudgetAllows(o, {0.0, 0.0, 2, 0, 60}));
  EXPECT_TRUE(planners::roBudgetAllows(o, {0.0, 0.0, 2, 2, 60}));
  o.budget_clock = "wall";
  o.budget_adapts = false;
  EXPECT_TRUE(planners::roBudgetAllows(o, {0.25, 1.0, 1000, 0, 0}));
  EXPECT_FALSE(planners::roBudgetAllows(o, {0.26, 1.0, 0, 0, 1000000}));
  o.time_fraction = 1.0;  // no budget
  EXPECT_TRUE(planners::roBudgetAllows(o, {1e9, 1.0, 1000, 0, 0}));
}

// On the work clock a seeded run with an iteration budget is deterministic, RO budget included:
// two runs agree on every counter and on the cost (the budget is small enough to skip calls).
TEST(RegionalIntegration, WorkClockRunsAreDeterministic) {
  constexpr unsigned long kSamples = 1500;
  struct Outcome {
    planners::KinoRRTstar::Statistics st;
    double cost;
  };
  const auto run = [] {
    auto ss = adapters::makeSetup(scenes::makeScene("forest", 3));
    auto p = plannerFor(*ss, 3);
    p->setParameter("ro_time_fraction", "0.05");
    ss->solve(ob::PlannerTerminationCondition([&p] { return p->statistics().iterations >= kSamples; }));
    return Outcome{p->statistics(), p->statistics().front_end_cost};
  };
  const Outcome a = run(), b = run();
  ASSERT_EQ(a.st.iterations, kSamples);
  EXPECT_GT(a.st.ro_calls, 0u);
  EXPECT_GT(a.st.ro_skipped_budget, 0u) << "the budget was not exercised";
  EXPECT_EQ(a.st.ro_calls, b.st.ro_calls);
  EXPECT_EQ(a.st.ro_successes, b.st.ro_successes);
  EXPECT_EQ(a.st.ro_skipped_budget, b.st.ro_skipped_budget);
  EXPECT_EQ(a.st.ro_nodes, b.st.ro_nodes);
  EXPECT_EQ(a.st.steer_calls, b.st.steer_calls);
  EXPECT_EQ(a.cost, b.cost);
}
