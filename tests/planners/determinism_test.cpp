// Determinism and repeated use of KinoRRTstar (docs/planner.md § Budgets and determinism): with a
// seed and an iteration budget (deterministic mode, no budget reads a clock) the trajectory is
// bit-identical across planner objects and across solve/clear cycles of one object, RO on and off,
// refined or not; clear() resets the statistics. The cross-process half is in
// tests/integration/cli_determinism_test.cpp; the 1,000-cycle memory study in
// benchmarks/eval/planners_repeated_use.cpp.
#include <gtest/gtest.h>

#include <ompl/base/PlannerTerminationCondition.h>

#include "ompl_kino_ro/adapters/kino_setup.h"
#include "ompl_kino_ro/adapters/trajectory_path.h"
#include "ompl_kino_ro/planners/kino_rrt_star.h"
#include "ompl_kino_ro/scenes/scene_generators.h"

namespace ob = ompl::base;
using namespace ompl_kino_ro;

namespace {

constexpr unsigned long kIterations = 600;  // forest: a first solution after ~150-400 samples

struct Mode {
  bool ro, refine;
};

std::shared_ptr<planners::KinoRRTstar> deterministicPlanner(adapters::KinoSetup& ss, Mode m, unsigned long seed) {
  auto p = std::make_shared<planners::KinoRRTstar>(ss.getSpaceInformation());
  p->setRegionalOptimization(m.ro);
  p->setRefine(m.refine);
  p->setSeed(seed);
  p->setDeterministic(true);
  p->setMaxIterations(kIterations);
  ss.setPlanner(p);
  return p;
}

// Every duration and coefficient compared with ==: bit-identical, not close.
bool bitIdentical(const core::PiecewiseTrajectory& a, const core::PiecewiseTrajectory& b) {
  if (a.segments().size() != b.segments().size()) return false;
  for (std::size_t i = 0; i < a.segments().size(); ++i) {
    const core::PolySegment &s = a.segments()[i], &t = b.segments()[i];
    if (s.duration != t.duration) return false;
    for (int k = 0; k < 3; ++k)
      for (int c = 0; c < 6; ++c)
        if (s.coeffs(k, c) != t.coeffs(k, c)) return false;
  }
  return true;
}

struct Outcome {
  ob::PlannerStatus status;
  core::PiecewiseTrajectory trajectory;
  unsigned long iterations = 0;
};

Outcome solveOnce(adapters::KinoSetup& ss, planners::KinoRRTstar& p) {
  Outcome o{ss.solve(ob::plannerNonTerminatingCondition()), p.solutionTrajectory(), p.statistics().iterations};
  return o;
}

Outcome planFresh(const scenes::Scene& scene, Mode m, unsigned long seed) {
  auto ss = adapters::makeSetup(scene);
  auto p = deterministicPlanner(*ss, m, seed);
  return solveOnce(*ss, *p);
}

std::string modeName(const ::testing::TestParamInfo<Mode>& info) {
  return std::string(info.param.ro ? "ro" : "noro") + (info.param.refine ? "_refined" : "");
}

}  // namespace

class Deterministic : public ::testing::TestWithParam<Mode> {};

TEST_P(Deterministic, SameSeedGivesTheSameTrajectoryBitForBit) {
  const scenes::Scene scene = scenes::makeScene("forest", 11);
  const Outcome a = planFresh(scene, GetParam(), 5), b = planFresh(scene, GetParam(), 5);
  ASSERT_EQ(a.status, ob::PlannerStatus::EXACT_SOLUTION);
  EXPECT_EQ(a.iterations, kIterations);
  EXPECT_EQ(ob::PlannerStatus::StatusType(b.status), ob::PlannerStatus::StatusType(a.status));
  EXPECT_TRUE(bitIdentical(a.trajectory, b.trajectory));
}

TEST_P(Deterministic, SolveClearCyclesOnOnePlannerRepeatTheFirstSolve) {
  const scenes::Scene scene = scenes::makeScene("forest", 12);
  auto ss = adapters::makeSetup(scene);
  auto p = deterministicPlanner(*ss, GetParam(), 7);
  const Outcome first = solveOnce(*ss, *p);
  ASSERT_EQ(first.status, ob::PlannerStatus::EXACT_SOLUTION);
  constexpr int kCycles = 3;  // 1,000 cycles and the memory growth: eval_planners_repeated_use
  for (int k = 0; k < kCycles; ++k) {
    ss->clear();
    const auto& st = p->statistics();
    EXPECT_EQ(st.iterations, 0u);
    EXPECT_EQ(st.checks, 0u);
    EXPECT_EQ(st.improvements, 0u);
    EXPECT_EQ(st.ro_calls, 0u);
    EXPECT_LT(st.first_solution_time_s, 0.0);
    EXPECT_TRUE(p->solutionTrajectory().empty());
    const Outcome again = solveOnce(*ss, *p);
    EXPECT_EQ(ob::PlannerStatus::StatusType(again.status), ob::PlannerStatus::StatusType(first.status));
    EXPECT_TRUE(bitIdentical(again.trajectory, first.trajectory)) << "cycle " << k;
  }
}

INSTANTIATE_TEST_SUITE_P(Modes, Deterministic,
                         ::testing::Values(Mode{false, false}, Mode{true, false}, Mode{true, true}), modeName);

// The comparison above can fail: another seed gives another trajectory.
TEST(Deterministic, AnotherSeedGivesAnotherTrajectory) {
  const scenes::Scene scene = scenes::makeScene("forest", 11);
  const Outcome a = planFresh(scene, {true, false}, 5), b = planFresh(scene, {true, false}, 6);
  ASSERT_EQ(a.status, ob::PlannerStatus::EXACT_SOLUTION);
  ASSERT_EQ(b.status, ob::PlannerStatus::EXACT_SOLUTION);
  EXPECT_FALSE(bitIdentical(a.trajectory, b.trajectory));
}

// A seed set on a planner that has already solved takes effect at the next solve (after clear()).
TEST(Deterministic, ASeedChangeTakesEffect) {
  const scenes::Scene scene = scenes::makeScene("forest", 11);
  auto ss = adapters::makeSetup(scene);
  auto p = deterministicPlanner(*ss, {true, false}, 6);
  solveOnce(*ss, *p);
  ss->clear();
  p->setSeed(5);
  const Outcome reseeded = solveOnce(*ss, *p);
  EXPECT_TRUE(bitIdentical(reseeded.trajectory, planFresh(scene, {true, false}, 5).trajectory));
}
