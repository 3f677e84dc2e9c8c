// The planner-study harness: the grid's shards partition the seeds; a trial builds the problem,
// runs the configured planner once, records its improvements, and judges its solution with the
// independent check (a free straight line through the gap passes, one through the wall does not,
// one that stops 1 mm short passes the goal-region check but not the exact-ends one); an invalid
// problem runs nothing.
#include <gtest/gtest.h>

#include <algorithm>
#include <functional>
#include <set>

#include "adapters_test_util.h"
#include "ompl_kino_ro/adapters/planner_study.h"
#include "ompl_kino_ro/adapters/trajectory_path.h"
#include "ompl_kino_ro/dynamics/bvp_steer.h"

using namespace ompl_kino_ro;
namespace ob = ::ompl::base;
namespace oc = ::ompl::control;

namespace {

constexpr double kRho = dynamics::kDefaultRho;

// A planner that returns one given trajectory as an exact solution and reports it as an improvement.
class ScriptedPlanner : public ob::Planner {
 public:
  ScriptedPlanner(const oc::SpaceInformationPtr& si, core::PiecewiseTrajectory trajectory, int* solve_calls)
      : ob::Planner(si, "scripted"), csi_(si), trajectory_(std::move(trajectory)), solve_calls_(solve_calls) {}

  ob::PlannerStatus solve(const ob::PlannerTerminationCondition&) override {
    ++*solve_calls_;
    auto path = std::make_shared<adapters::TrajectoryPath>(csi_, trajectory_, kRho);
    if (const auto& report = pdef_->getIntermediateSolutionCallback())
      report(this, {}, ob::Cost(kRho * trajectory_.duration() + 0.5 * trajectory_.jerkIntegral()));
    pdef_->addSolutionPath(path, false, 0.0, getName());
    return ob::PlannerStatus::EXACT_SOLUTION;
  }

 private:
  oc::SpaceInformationPtr csi_;
  core::PiecewiseTrajectory trajectory_;
  int* solve_calls_;
};

adapters::StudyProblem wallProblem(const Eigen::Vector3d& start, const Eigen::Vector3d& goal) {
  adapters::StudyProblem p;
  p.scene_name = "wall with gap";
  p.seed = 7;
  p.scene.start = start;
  p.scene.goal = goal;
  p.world = okr_test::wallWithGap();
  return p;
}

core::PiecewiseTrajectory straight(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return core::PiecewiseTrajectory(
      {dynamics::steer(dynamics::KinoState::atRest(a), dynamics::KinoState::atRest(b), {}).segment});
}

adapters::PlannerConfig scripted(const core::PiecewiseTrajectory& t, int* calls, unsigned long* seen_seed) {
  return {"scripted", [t, calls, seen_seed](const oc::SpaceInformationPtr& si, unsigned long seed) {
            *seen_seed = seed;
            return std::make_shared<ScriptedPlanner>(si, t, calls);
          }};
}

// J/ρ by the midpoint rule on finite-difference jerk of the positions (no closed form).
double numericCostOverRho(const core::PiecewiseTrajectory& t) {
  const double h = 1e-3, T = t.duration();
  const int n = 4000;
  double integral = 0.0;
  for (int i = 0; i < n; ++i) {
    const double s = std::clamp((i + 0.5) * T / n, 2 * h, T - 2 * h);
    const Eigen::Vector3d j =
        (t.position(s + 2 * h) - 2 * t.position(s + h) + 2 * t.position(s - h) - t.position(s - 2 * h)) /
        (2 * h * h * h);
    integral += j.squaredNorm() * T / n;
  }
  return T + 0.5 * integral / kRho;
}

}  // namespace

TEST(PlannerStudy, ShardsPartitionTheSeeds) {
  adapters::StudyGrid grid;
  grid.first_seed = 5;
  grid.runs = 7;
  grid.shard_count = 3;
  std::multiset<unsigned long> all;
  for (long i = 1; i <= grid.shard_count; ++i) {
    grid.shard_index = i;
    const auto seeds = grid.seeds();
    EXPECT_TRUE(std::is_sorted(seeds.begin(), seeds.end()));
    all.insert(seeds.begin(), seeds.end());
  }
  EXPECT_EQ(all, (std::multiset<unsigned long>{5, 6, 7, 8, 9, 10, 11}));
  grid.shard_index = 2;
  EXPECT_EQ(grid.seeds(), (std::vector<unsigned long>{6, 9}));
  grid.shard_index = 4;  // beyond the shard count
  EXPECT_THROW(grid.seeds(), std::invalid_argument);
  grid.shard_count = 0;
  grid.shard_index = 0;
  EXPECT_THROW(grid.seeds(), std::invalid_argument);
}

TEST(PlannerStudy, BadConfigurationsAreClearErrors) {
  const adapters::StudyProblem problem = wallProblem({3, 0, 1.5}, {17, 0, 1.5});
  EXPECT_THROW(adapters::runTrial(problem, {"no factory", {}}, {1.0}), std::invalid_argument);
  const adapters::PlannerConfig null_planner{
      "null", [](const oc::SpaceInformationPtr&, unsigned long) { return ob::PlannerPtr(); }};
  EXPECT_THROW(adapters::runTrial(problem, null_planner, {1.0}), std::invalid_argument);
  int calls = 0;
  unsigned long seed = 0;
  EXPECT_THROW(adapters::runTrial(problem, scripted(straight({3, 0, 1.5}, {17, 0, 1.5}), &calls, &seed), {0.0}),
               std::invalid_argument);
  EXPECT_EQ(calls, 0);
}

TEST(PlannerStudy, ForEachProblemGeneratesEverySceneAndSeed) {
  adapters::StudyGrid grid;
  grid.scenes = {"walls", "forest"};
  grid.first_seed = 3;
  grid.runs = 2;
  std::vector<std::pair<std::string, unsigned long>> seen;
  adapters::forEachProblem(grid, [&](const adapters::StudyProblem& p) {
    seen.emplace_back(p.scene_name, p.seed);
    EXPECT_TRUE(p.world != nullptr);
    EXPECT_TRUE(p.scene.has_start_goal);
  });
  EXPECT_EQ(seen, (std::vector<std::pair<std::string, unsigned long>>{
                      {"walls", 3}, {"walls", 4}, {"forest", 3}, {"forest", 4}}));
}

TEST(PlannerStudy, AFreeSolutionIsValidatedAndScored) {
  const Eigen::Vector3d a(3, 0, 1.5), b(17, 0, 1.5);  // through the gap
  int calls = 0;
  unsigned long seed = 0;
  const adapters::StudyProblem problem = wallProblem(a, b);
  const core::PiecewiseTrajectory line = straight(a, b);
  for (const auto check : {adapters::GoalCheck::goal_region, adapters::GoalCheck::exact_ends}) {
    const adapters::TrialRun run = adapters::runTrial(problem, scripted(line, &calls, &seed), {1.0}, check);
    const adapters::TrialRecord& r = run.record;
    EXPECT_EQ(seed, 7u);  // the problem's trial seed
    EXPECT_TRUE(r.problem_error.empty()) << r.problem_error;
    EXPECT_TRUE(r.exact);
    EXPECT_TRUE(r.validated) << r.message;
    EXPECT_EQ(r.scene, "wall with gap");
    EXPECT_EQ(r.label, "scripted");
    EXPECT_NEAR(r.cost_over_rho, numericCostOverRho(line), 1e-4 * r.cost_over_rho);
    ASSERT_EQ(r.improvements.size(), 1u);
    EXPECT_NEAR(r.improvements[0].second, r.cost_over_rho, 1e-9 * r.cost_over_rho);
    EXPECT_GE(r.improvements[0].first, 0.0);
    EXPECT_GE(r.solve_wall_s, r.improvements[0].first);
  }
  EXPECT_EQ(calls, 2);
}

TEST(PlannerStudy, ASolutionThroughTheWallFailsTheCheck) {
  const Eigen::Vector3d a(3, 3, 1.5), b(17, 3, 1.5);  // y = 3: the wall, not the gap
  int calls = 0;
  unsigned long seed = 0;
  const adapters::TrialRun run = adapters::runTrial(wallProblem(a, b), scripted(straight(a, b), &calls, &seed), {1.0});
  EXPECT_TRUE(run.record.exact);
  EXPECT_FALSE(run.record.validated);
  EXPECT_FALSE(run.record.message.empty());
}

TEST(PlannerStudy, TheTwoGoalChecksDifferOnASolutionThatStopsShort) {
  const Eigen::Vector3d a(3, 0, 1.5), b(17, 0, 1.5), short_of_b(16.999, 0, 1.5);  // 1 mm short
  int calls = 0;
  unsigned long seed = 0;
  const auto config = scripted(straight(a, short_of_b), &calls, &seed);
  const adapters::TrialRun region = adapters::runTrial(wallProblem(a, b), config, {1.0});
  EXPECT_TRUE(region.record.validated) << region.record.message;  // inside the goal region
  const adapters::TrialRun exact =
      adapters::runTrial(wallProblem(a, b), config, {1.0}, adapters::GoalCheck::exact_ends);
  EXPECT_FALSE(exact.record.validated);
  EXPECT_FALSE(exact.record.message.empty());
}

TEST(PlannerStudy, AnInvalidProblemRunsNothing) {
  const Eigen::Vector3d in_wall(10, 4, 1.5), b(17, 0, 1.5);
  int calls = 0;
  unsigned long seed = 0;
  const adapters::TrialRun run =
      adapters::runTrial(wallProblem(in_wall, b), scripted(straight(in_wall, b), &calls, &seed), {1.0, true});
  EXPECT_FALSE(run.record.problem_error.empty());
  EXPECT_EQ(calls, 0);
  EXPECT_FALSE(run.record.exact);
  EXPECT_TRUE(run.record.improvements.empty());
}
