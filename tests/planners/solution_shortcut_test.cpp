// Kinodynamic shortcutting of the best solution (src/planners/solution_shortcut.h): edge pieces
// that reproduce the edge they come from, shortcuts that are feasible (checked by the independent
// validator) and cheaper than the stretch they replace, and the planner splicing them into a
// consistent tree whose returned solution still passes the independent check.
#include <gtest/gtest.h>

#include <ompl/base/PlannerTerminationCondition.h>

#include <algorithm>
#include <limits>
#include <random>

#include "../adapters/adapters_test_util.h"
#include "ompl_kino_ro/adapters/kino_setup.h"
#include "ompl_kino_ro/dynamics/trajectory_cost.h"
#include "ompl_kino_ro/evaluation/trajectory_validator.h"
#include "ompl_kino_ro/planners/kino_rrt_star.h"
#include "ompl_kino_ro/scenes/scene_generators.h"
#include "planners/edge_connector.h"
#include "planners/kino_tree.h"
#include "planners/solution_shortcut.h"

namespace ob = ompl::base;
using namespace ompl_kino_ro;

namespace {

constexpr double kRho = 50.0;

planners::EdgeOptions edgeOptions() {
  return {dynamics::DynamicLimits{}, kRho, true, optimization::RegionalOptimizerOptions{}};
}

planners::Edge edgeBetween(planners::EdgeConnector& c, const dynamics::KinoState& a, const dynamics::KinoState& b) {
  planners::Edge e;
  EXPECT_EQ(c.connect(a, b, e), planners::ConnectOutcome::kFeasible);
  return e;
}

}  // namespace

TEST(SolutionShortcut, EdgePiecesReproduceTheEdgeAndSplitItsCost) {
  planners::EdgeConnector c(okr_test::emptyWorld(), edgeOptions(), false);
  core::PiecewiseTrajectory t =
      edgeBetween(c, dynamics::KinoState::atRest({2, 0, 1}), {{6, 1, 1.5}, {2, 0.5, 0}, {0, 0, 0}}).trajectory;
  t.append(edgeBetween(c, {{6, 1, 1.5}, {2, 0.5, 0}, {0, 0, 0}}, dynamics::KinoState::atRest({12, -1, 2})).trajectory);
  const double D = t.duration(), a = 0.3 * D, b = 0.8 * D;  // one cut in each segment
  const core::PiecewiseTrajectory p0 = planners::subTrajectory(t, 0, a), p1 = planners::subTrajectory(t, a, b),
                                  p2 = planners::subTrajectory(t, b, D);
  EXPECT_NEAR(p0.duration() + p1.duration() + p2.duration(), D, 1e-12);
  EXPECT_EQ(p1.size(), 2u);  // the middle piece spans the junction
  EXPECT_NEAR(
      dynamics::trajectoryCost(p0, kRho) + dynamics::trajectoryCost(p1, kRho) + dynamics::trajectoryCost(p2, kRho),
      dynamics::trajectoryCost(t, kRho), 1e-8 * dynamics::trajectoryCost(t, kRho));
  for (double s = 0; s <= D; s += D / 97) {
    const core::PiecewiseTrajectory& piece = s < a ? p0 : s < b ? p1 : p2;
    const double local = s < a ? s : s < b ? s - a : s - b;
    EXPECT_LT((piece.position(local) - t.position(s)).norm(), 1e-9) << s;
    EXPECT_LT((piece.velocity(local) - t.velocity(s)).norm(), 1e-9) << s;
    EXPECT_LT((piece.acceleration(local) - t.acceleration(s)).norm(), 1e-9) << s;
  }
}

// A path that stops half-way (start -> rest at 10 m -> goal at 20 m): every shortcut found must be a
// feasible edge between the two chosen path states that is cheaper than the path between them, its
// interior ends at least 20 ms from their edge's ends, and some must be found.
TEST(SolutionShortcut, ProposalsAreFeasibleAndCheaperThanTheStretchTheyReplace) {
  auto world = okr_test::emptyWorld();
  planners::EdgeConnector c(world, edgeOptions(), false);
  planners::KinoTree tree;
  const dynamics::KinoState s0 = dynamics::KinoState::atRest({1, 0, 1}), s1 = dynamics::KinoState::atRest({10, 3, 1.5}),
                            s2 = dynamics::KinoState::atRest({19, 0, 2});
  planners::TreeNode* root = tree.addRoot(s0);
  planners::TreeNode* mid = tree.add(s1, root, edgeBetween(c, s0, s1));
  planners::TreeNode* goal = tree.add(s2, mid, edgeBetween(c, s1, s2), true);
  const evaluation::TrajectoryValidator validator(world, dynamics::DynamicLimits{});

  planners::SolutionShortcutter shortcutter(world, planners::SolutionShortcutOptions{});
  std::mt19937_64 rng(3);
  constexpr double kMinSplitPieceS = 0.02;  // solution_shortcut.cpp
  int found = 0, interior_ends = 0, near_checks = 0;
  for (int attempt = 0; attempt < 200; ++attempt) {
    planners::Shortcut s;
    if (!shortcutter.propose(goal, c, kRho, rng, s)) continue;
    ++found;
    interior_ends += (s.from.at_node ? 0 : 1) + (s.to.at_node ? 0 : 1);
    // An interior end leaves pieces of at least 20 ms on both sides (no µs edges in the tree).
    for (const planners::PathPoint* e : {&s.from, &s.to}) {
      if (e->at_node) continue;
      EXPECT_GE(e->t, kMinSplitPieceS);
      EXPECT_LE(e->t, e->child->edge.trajectory.duration() - kMinSplitPieceS);
      ++near_checks;
    }
    const auto report = validator.validate(s.edge.trajectory, s.from.x, s.to.x);
    EXPECT_TRUE(report.valid) << report.message;
    EXPECT_NEAR(s.edge.cost, dynamics::trajectoryCost(s.edge.trajectory, kRho), 1e-9 * s.edge.cost);
    EXPECT_LT(s.edge.cost, s.to.cost - s.from.cost);
    // The cost-to-come of an interior point is its parent's plus the edge's head.
    if (!s.to.at_node) {
      EXPECT_NEAR(s.to.cost,
                  s.to.child->parent->cost +
                      dynamics::trajectoryCost(planners::subTrajectory(s.to.child->edge.trajectory, 0, s.to.t), kRho),
                  1e-9 * s.to.cost);
    }
  }
  EXPECT_GT(found, 10);
  EXPECT_GT(interior_ends, 0);
  EXPECT_EQ(near_checks, interior_ends);
}

// A path through a 2 m gap (start -> rest in the gap -> goal): shortcuts pull it towards the gap's
// edges. With shortcut clearance c every proposal keeps at least c from the walls, judged by FCL
// distances (World::clearanceExact) at 1 ms steps, not by the checker the shortcutter uses; a
// smaller c accepts shortcuts that pass closer (the draws do not depend on c, so the larger c's
// proposals are a subset of the smaller's).
TEST(SolutionShortcut, ProposalsKeepTheirClearance) {
  auto world = okr_test::wallWithGap(2.0);
  planners::EdgeConnector c(world, edgeOptions(), false);
  planners::KinoTree tree;
  const dynamics::KinoState s0 = dynamics::KinoState::atRest({2, 3, 1.5}),
                            s1 = dynamics::KinoState::atRest({10, 0, 1.5}),
                            s2 = dynamics::KinoState::atRest({18, 3, 1.5});
  planners::TreeNode* root = tree.addRoot(s0);
  planners::TreeNode* mid = tree.add(s1, root, edgeBetween(c, s0, s1));
  planners::TreeNode* goal = tree.add(s2, mid, edgeBetween(c, s1, s2), true);
  const auto trueClearance = [&](const core::PiecewiseTrajectory& t) {
    double m = std::numeric_limits<double>::infinity();
    for (double s = 0; s <= t.duration(); s += 1e-3) m = std::min(m, world->clearanceExact(t.position(s)));
    return std::min(m, world->clearanceExact(t.position(t.duration())));
  };
  constexpr double kWide = 0.3, kTight = 0.002;
  int found_wide = 0, found_tight = 0, tight_below_wide = 0;
  for (const double clearance : {kWide, kTight}) {
    planners::SolutionShortcutOptions o;
    o.min_clearance_m = clearance;
    planners::SolutionShortcutter shortcutter(world, o);
    std::mt19937_64 rng(5);
    for (int attempt = 0; attempt < 300; ++attempt) {
      planners::Shortcut s;
      if (!shortcutter.propose(goal, c, kRho, rng, s)) continue;
      const double m = trueClearance(s.edge.trajectory);
      EXPECT_GE(m, clearance) << attempt;
      if (clearance == kWide) {
        ++found_wide;
      } else {
        ++found_tight;
        tight_below_wide += m < kWide ? 1 : 0;
      }
    }
  }
  EXPECT_GT(found_wide, 0);
  EXPECT_GT(tight_below_wide, 0);
  EXPECT_LT(found_wide, found_tight);
}

// In the planner: a share of the iterations shortcuts, some succeed, the tree stays consistent, the
// returned solution passes the independent check, and a second planner with the same seed and
// iteration budget returns the same trajectory bit for bit (the share is count-based).
TEST(SolutionShortcut, PlannerSplicesShortcutsIntoAConsistentTree) {
  const scenes::Scene scene = scenes::makeScene("walls", 1);
  std::vector<core::PiecewiseTrajectory> results;
  for (int run = 0; run < 2; ++run) {
    auto ss = adapters::makeSetup(scene);
    auto p = std::make_shared<planners::KinoRRTstar>(ss->getSpaceInformation());
    p->setSeed(1);
    p->setDeterministic(true);
    p->setMaxIterations(3000);
    p->setParameter("shortcut_fraction", "0.25");
    ss->setPlanner(p);
    ASSERT_EQ(ss->solve(ob::plannerNonTerminatingCondition()), ob::PlannerStatus::EXACT_SOLUTION);
    const planners::KinoRRTstar::Statistics& st = p->statistics();
    EXPECT_GT(st.shortcut_attempts, 0u);
    EXPECT_LE(st.shortcut_attempts, static_cast<unsigned long>(0.25 * static_cast<double>(st.iterations)) + 1);
    EXPECT_GT(st.shortcut_successes, 0u);
    EXPECT_TRUE(p->treeIsConsistent());
    const evaluation::TrajectoryValidator v(ss->world(), ss->limits());
    const auto report = v.validate(p->solutionTrajectory(), ss->startState(), ss->goalState());
    EXPECT_TRUE(report.valid) << report.message;
    EXPECT_LE(dynamics::trajectoryCost(p->solutionTrajectory(), 50.0), st.first_solution_cost * (1 + 1e-9));
    results.push_back(p->solutionTrajectory());
  }
  const auto& a = results[0].segments();
  const auto& b = results[1].segments();
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].duration, b[i].duration) << i;
    EXPECT_TRUE(a[i].coeffs == b[i].coeffs) << i;
  }
}
