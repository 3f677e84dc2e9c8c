// Bad problems through the C++ API (docs/bad-problems.md lists every case and its outcome; the CLI
// half is tests/integration/cli_bad_problems_test.cpp): an invalid world, limit or ρ is an
// std::invalid_argument naming it; an invalid start or goal is the OMPL status INVALID_START /
// INVALID_GOAL with problemError() naming the cause; an unreachable goal is never exact; an empty
// scene is solved, and its exact trajectory passes the independent oracle. Nothing crashes.
#include <gtest/gtest.h>

#include <ompl/base/PlannerTerminationCondition.h>
#include <cmath>
#include <cstdio>
#include <limits>

#include "../oracle/from_library.h"
#include "ompl_kino_ro/adapters/kino_setup.h"
#include "ompl_kino_ro/adapters/trajectory_path.h"
#include "ompl_kino_ro/planners/kino_rrt_star.h"
#include "ompl_kino_ro/scenes/scene.h"
#include "ompl_kino_ro/scenes/scene_io.h"

namespace ob = ompl::base;
using namespace ompl_kino_ro;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr unsigned long kIterations = 1500;

// 20 x 10 x 4 m, start (2, 5, 2), goal (18, 5, 2), no obstacles unless added.
scenes::Scene box() {
  scenes::Scene s;
  s.name = "bad_problems";
  s.bounds.min = {0, 0, 0};
  s.bounds.max = {20, 10, 4};
  s.start = {2, 5, 2};
  s.goal = {18, 5, 2};
  return s;
}

ob::PlannerStatus plan(adapters::KinoSetup& ss, std::shared_ptr<planners::KinoRRTstar>* out = nullptr) {
  auto p = std::make_shared<planners::KinoRRTstar>(ss.getSpaceInformation());
  p->setSeed(3);
  p->setDeterministic(true);
  p->setMaxIterations(kIterations);
  ss.setPlanner(p);
  if (out) *out = p;
  return ss.solve(ob::plannerNonTerminatingCondition());
}

ob::PlannerStatus planStates(const dynamics::KinoState& start, const dynamics::KinoState& goal,
                             std::string* error = nullptr) {
  auto ss = adapters::makeSetup(box(), start, goal);
  if (error) *error = ss->problemError();
  return plan(*ss);
}

dynamics::KinoState at(double x, double y, double z) { return dynamics::KinoState::atRest({x, y, z}); }

// An exact status must come with a trajectory the oracle accepts against the problem's limits,
// in the scene as the oracle reads it from the JSON file.
void expectOracleAcceptsIfExact(const scenes::Scene& scene, adapters::KinoSetup& ss, ob::PlannerStatus status) {
  if (status != ob::PlannerStatus::EXACT_SOLUTION) return;
  ASSERT_TRUE(ss.trajectoryPath());
  const std::string path = std::string(OKR_BINARY_DIR) + "/bad_problems_" + scene.name + ".json";
  scenes::saveSceneJson(scene, path);
  const oracle::Report r =
      oracle::check(path, oracle::fromLibrary(ss.trajectoryPath()->trajectory()), oracle::fromLibrary(ss.limits()),
                    oracle::fromLibrary(ss.startState()), oracle::fromLibrary(ss.goalState()));
  std::remove(path.c_str());
  EXPECT_TRUE(r.valid) << r.message;
}

}  // namespace

TEST(BadProblems, StartOrGoalInCollision) {
  scenes::Scene s = box();
  s.obstacles = {collision::Obstacle::sphere({2, 5, 2}, 0.5), collision::Obstacle::sphere({18, 5, 2}, 0.5)};
  auto ss = adapters::makeSetup(s, at(2, 5, 2), at(10, 5, 2));
  EXPECT_NE(ss->problemError().find("in collision"), std::string::npos) << ss->problemError();
  EXPECT_EQ(plan(*ss), ob::PlannerStatus::INVALID_START);
  ss = adapters::makeSetup(s, at(10, 5, 2), at(18, 5, 2));
  EXPECT_EQ(plan(*ss), ob::PlannerStatus::INVALID_GOAL);
}

TEST(BadProblems, StartOrGoalOutsideTheBounds) {
  std::string why;
  EXPECT_EQ(planStates(at(-1, 5, 2), at(18, 5, 2), &why), ob::PlannerStatus::INVALID_START);
  EXPECT_NE(why.find("outside the scene bounds"), std::string::npos) << why;
  EXPECT_EQ(planStates(at(2, 5, 2), at(18, 5, 40), &why), ob::PlannerStatus::INVALID_GOAL);
}

TEST(BadProblems, StartOrGoalOverALimit) {
  dynamics::KinoState fast = at(2, 5, 2);
  fast.v = {8, 0, 0};  // v_max 7 m/s
  std::string why;
  EXPECT_EQ(planStates(fast, at(18, 5, 2), &why), ob::PlannerStatus::INVALID_START);
  EXPECT_NE(why.find("speed exceeds v_max"), std::string::npos) << why;
  dynamics::KinoState hard = at(18, 5, 2);
  hard.a = {0, 0, 6};  // a_max 5 m/s²
  EXPECT_EQ(planStates(at(2, 5, 2), hard, &why), ob::PlannerStatus::INVALID_GOAL);
  EXPECT_NE(why.find("acceleration exceeds a_max"), std::string::npos) << why;
}

TEST(BadProblems, NonFiniteStartOrGoal) {
  for (const double bad : {kNaN, kInf, -kInf}) {
    dynamics::KinoState x = at(2, 5, 2);
    x.p.x() = bad;
    std::string why;
    EXPECT_EQ(planStates(x, at(18, 5, 2), &why), ob::PlannerStatus::INVALID_START) << bad;
    EXPECT_NE(why.find("non-finite"), std::string::npos) << why;
    dynamics::KinoState g = at(18, 5, 2);
    g.v.y() = bad;
    EXPECT_EQ(planStates(at(2, 5, 2), g, &why), ob::PlannerStatus::INVALID_GOAL) << bad;
    g = at(18, 5, 2);
    g.a.z() = bad;
    EXPECT_EQ(planStates(at(2, 5, 2), g, &why), ob::PlannerStatus::INVALID_GOAL) << bad;
  }
}

TEST(BadProblems, NonPositiveOrNonFiniteLimitsAndRhoAreRejectedBySetup) {
  for (const double bad : {0.0, -1.0, kNaN, kInf}) {
    for (int which = 0; which < 4; ++which) {
      adapters::SetupOptions o;
      double* field[] = {&o.limits.v_max, &o.limits.a_max, &o.limits.j_max, &o.rho};
      *field[which] = bad;
      EXPECT_THROW(adapters::makeSetup(box(), o), std::invalid_argument) << "field " << which << " = " << bad;
    }
  }
}

TEST(BadProblems, PlannerParametersOutsideTheirRangeAreRejected) {
  auto ss = adapters::makeSetup(box());
  planners::KinoRRTstar p(ss->getSpaceInformation());
  EXPECT_THROW(p.setRho(-1.0), std::invalid_argument);
  EXPECT_THROW(p.setRho(kNaN), std::invalid_argument);
  EXPECT_THROW(p.setVMax(-1.0), std::invalid_argument);
  EXPECT_THROW(p.setAMax(kInf), std::invalid_argument);
  EXPECT_THROW(p.setJMax(kNaN), std::invalid_argument);
  EXPECT_THROW(p.setParameter("v_max", "nan"), std::invalid_argument);
  EXPECT_FALSE(p.params().setParam("v_max", "-1"));  // OMPL's interface: false, message logged
  EXPECT_EQ(p.getVMax(), 0.0);                       // unchanged
}

TEST(BadProblems, NegativeOrNonFiniteRadiusAndBadBoundsAreRejectedByTheWorld) {
  scenes::Scene s = box();
  s.robot_radius = -0.1;
  EXPECT_THROW(adapters::makeSetup(s), std::invalid_argument);
  s.robot_radius = kNaN;
  EXPECT_THROW(adapters::makeSetup(s), std::invalid_argument);
  s = box();
  s.bounds.max = s.bounds.min;  // zero-size bounds
  EXPECT_THROW(adapters::makeSetup(s, at(0, 0, 0), at(0, 0, 0)), std::invalid_argument);
  s = box();
  s.bounds.max.z() = s.bounds.min.z();  // flat bounds
  EXPECT_THROW(adapters::makeSetup(s, at(2, 5, 0), at(18, 5, 0)), std::invalid_argument);
  s = box();
  s.bounds.min.x() = kNaN;
  EXPECT_THROW(adapters::makeSetup(s), std::invalid_argument);
  s = box();
  s.obstacles = {collision::Obstacle::sphere({10, 5, 2}, kNaN)};
  EXPECT_THROW(adapters::makeSetup(s), std::invalid_argument);
}

TEST(BadProblems, ZeroRadiusIsAPointRobot) {
  scenes::Scene s = box();
  s.name = "point_robot";
  s.robot_radius = 0.0;
  auto ss = adapters::makeSetup(s);
  const ob::PlannerStatus st = plan(*ss);
  EXPECT_EQ(st, ob::PlannerStatus::EXACT_SOLUTION);
  expectOracleAcceptsIfExact(s, *ss, st);
}

TEST(BadProblems, EmptySceneIsSolvedAndTheOracleAgrees) {
  const scenes::Scene s = box();
  auto ss = adapters::makeSetup(s);
  const ob::PlannerStatus st = plan(*ss);
  EXPECT_EQ(st, ob::PlannerStatus::EXACT_SOLUTION);
  expectOracleAcceptsIfExact(s, *ss, st);
}

TEST(BadProblems, UnreachableGoalBehindASealedWallIsNeverExact) {
  scenes::Scene s = box();
  s.obstacles = {collision::Obstacle::box({10, 5, 2}, {0.5, 12, 6})};  // wider and taller than the bounds
  auto ss = adapters::makeSetup(s);
  std::shared_ptr<planners::KinoRRTstar> p;
  const ob::PlannerStatus st = plan(*ss, &p);
  EXPECT_TRUE(st == ob::PlannerStatus::APPROXIMATE_SOLUTION || st == ob::PlannerStatus::TIMEOUT) << st.asString();
  EXPECT_EQ(p->statistics().iterations, kIterations);
  EXPECT_EQ(p->statistics().checks, 0u);  // no tree solution to check
}

TEST(BadProblems, NoFreeSpaceMakesTheStartInvalid) {
  scenes::Scene s = box();
  s.obstacles = {collision::Obstacle::box({10, 5, 2}, {30, 30, 30})};
  auto ss = adapters::makeSetup(s);
  EXPECT_NE(ss->problemError().find("start"), std::string::npos);
  EXPECT_EQ(plan(*ss), ob::PlannerStatus::INVALID_START);
}
