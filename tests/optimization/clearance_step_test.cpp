// The refiner's clearance step (optimization/clearance_step.h): a grazing pass through a 0.75 m slot
// is moved to the slot's middle, a grazing pass by a lone sphere gets the full target, the step never
// returns a colliding or over-limit trajectory nor one with less clearance than its input, it keeps
// the robot inside the scene's bounds, and it is off by default. The clearances are checked
// with an analytic distance to the test's own boxes and sphere (no code shared with the world), the
// trajectories with the independent check (FCL at every millisecond, exact derivative maxima).
#include <gtest/gtest.h>

#include <functional>

#include <algorithm>
#include <cmath>
#include <memory>
#include <random>
#include <stdexcept>
#include <vector>

#include "independent_check.h"
#include "ompl_kino_ro/collision/world.h"
#include "ompl_kino_ro/dynamics/trajectory_cost.h"
#include "ompl_kino_ro/optimization/proposed_refiner.h"
#include "optimization/clearance_step.h"

namespace {

using namespace ompl_kino_ro;

constexpr double kRobotRadiusM = 0.3;
constexpr double kRho = 50.0;
constexpr double kSlotM = 0.75;  // gap width: 0.075 m of slack on each side of the middle
constexpr double kSlotSlackM = 0.5 * kSlotM - kRobotRadiusM;
constexpr double kWallHalfThicknessM = 0.1;
constexpr double kWallHalfLengthM = 5.0;

struct Box {
  Eigen::Vector3d lo, hi;
};

double distanceToBox(const Eigen::Vector3d& p, const Box& b) { return (p.cwiseMax(b.lo).cwiseMin(b.hi) - p).norm(); }

// The slot: a wall across y = 0 (x in [-5, 5], z in [-1, 3]) with a gap |x| < 0.375.
std::vector<Box> slotBoxes() {
  const double g = 0.5 * kSlotM, t = kWallHalfThicknessM, L = kWallHalfLengthM;
  return {{{-L, -t, -1.0}, {-g, t, 3.0}}, {{g, -t, -1.0}, {L, t, 3.0}}};
}

std::shared_ptr<const collision::World> worldOf(const std::vector<Box>& boxes,
                                                const std::vector<collision::Obstacle>& extra = {}) {
  std::vector<collision::Obstacle> obstacles = extra;
  for (const Box& b : boxes) obstacles.push_back(collision::Obstacle::box(0.5 * (b.lo + b.hi), b.hi - b.lo));
  collision::Bounds bounds{{-6.0, -6.0, -1.0}, {6.0, 6.0, 3.0}};
  collision::WorldOptions wo;
  wo.robot_radius = kRobotRadiusM;
  return std::make_shared<const collision::World>(bounds, obstacles, wo);
}

// A straight pass along +y at x = x0, height z, `speed` m/s, from y = -4 to 4, in `pieces` equal segments.
core::PiecewiseTrajectory straightPass(double x0, int pieces = 4, double speed = 2.0, double z = 1.0) {
  const double length = 8.0, T = length / speed / pieces;
  core::PiecewiseTrajectory t;
  for (int k = 0; k < pieces; ++k) {
    core::PolySegment s;
    s.duration = T;
    s.coeffs(0, 0) = x0;
    s.coeffs(1, 0) = -0.5 * length + k * T * speed;
    s.coeffs(1, 1) = speed;
    s.coeffs(2, 0) = z;
    t.append(s);
  }
  return t;
}

// Min over the trajectory (every millisecond) of the analytic clearance to `boxes` and `spheres`.
double analyticMinClearance(const core::PiecewiseTrajectory& t, const std::vector<Box>& boxes,
                            const std::vector<std::pair<Eigen::Vector3d, double>>& spheres = {}) {
  double best = INFINITY;
  for (double s = 0.0; s <= t.duration(); s += 1e-3) {
    const Eigen::Vector3d p = t.position(s);
    for (const Box& b : boxes) best = std::min(best, distanceToBox(p, b) - kRobotRadiusM);
    for (const auto& [c, r] : spheres) best = std::min(best, (p - c).norm() - r - kRobotRadiusM);
  }
  return best;
}

optimization::RefineResult refineWithTarget(const std::shared_ptr<const collision::World>& world,
                                            const core::PiecewiseTrajectory& input, double target_m) {
  optimization::ProposedRefinerOptions o;
  o.clearance.target_margin_m = target_m;
  const optimization::ProposedRefiner refiner(world, dynamics::DynamicLimits{}, kRho, o);
  return refiner.refine(input);
}

TEST(ClearanceStep, GrazingSlotPassMovesToTheMiddle) {
  const auto boxes = slotBoxes();
  const auto world = worldOf(boxes);
  const core::PiecewiseTrajectory input = straightPass(kSlotSlackM - 0.005);  // 5 mm from one side
  ASSERT_NEAR(analyticMinClearance(input, boxes), 0.005, 1e-6);
  const optimization::RefineResult r = refineWithTarget(world, input, 0.15);
  ASSERT_TRUE(r.success) << optimization::toString(r.status);
  EXPECT_TRUE(r.clearance.improved);
  EXPECT_TRUE(okr_test::independentCheck(*world, r.trajectory, dynamics::DynamicLimits{}).ok());
  // The full slack on each side, to the step's tolerance (5 mm) plus the ascent's resolution.
  EXPECT_GT(analyticMinClearance(r.trajectory, boxes), kSlotSlackM - 0.012);
  EXPECT_NEAR(r.clearance.min_local_target_m, kSlotSlackM, 0.003);
  // A cheap shift: a few per cent of J at most.
  EXPECT_LT(dynamics::trajectoryCost(r.trajectory, kRho), 1.05 * dynamics::trajectoryCost(input, kRho));
  EXPECT_NEAR(r.trajectory.duration(), input.duration(), 1e-9);  // no time enlargement needed
}

TEST(ClearanceStep, OpenSpaceGetsTheFullTarget) {
  // A lone sphere 0.05 m from the pass; nothing else within reach.
  const Eigen::Vector3d centre(0.85, 0.0, 1.0);
  const double radius = 0.5;
  const auto world = worldOf({}, {collision::Obstacle::sphere(centre, radius)});
  const core::PiecewiseTrajectory input = straightPass(0.0);
  ASSERT_NEAR(analyticMinClearance(input, {}, {{centre, radius}}), 0.05, 1e-6);
  const double target = 0.15;
  const optimization::RefineResult r = refineWithTarget(world, input, target);
  ASSERT_TRUE(r.success);
  EXPECT_TRUE(okr_test::independentCheck(*world, r.trajectory, dynamics::DynamicLimits{}).ok());
  EXPECT_GT(analyticMinClearance(r.trajectory, {}, {{centre, radius}}), target - 0.01);
  EXPECT_NEAR(r.clearance.min_local_target_m, target, 1e-9);
  EXPECT_LT(dynamics::trajectoryCost(r.trajectory, kRho), 1.05 * dynamics::trajectoryCost(input, kRho));
}

TEST(ClearanceStep, OffByDefaultAndNoOpWhereEverythingIsClear) {
  const auto boxes = slotBoxes();
  const auto world = worldOf(boxes);
  const core::PiecewiseTrajectory input = straightPass(kSlotSlackM - 0.005);
  const optimization::RefineResult plain = refineWithTarget(world, input, 0.0);
  EXPECT_FALSE(plain.clearance.attempted);
  EXPECT_EQ(plain.trajectory.size(), input.size());
  // A pass through the middle already has what the slot allows: nothing to do, input kept.
  const core::PiecewiseTrajectory middle = straightPass(0.0);
  const optimization::RefineResult r = refineWithTarget(world, middle, 0.15);
  ASSERT_TRUE(r.success);
  EXPECT_TRUE(r.clearance.attempted);
  EXPECT_FALSE(r.clearance.improved);
  EXPECT_EQ(r.clearance.rounds, 0);
  EXPECT_NEAR(analyticMinClearance(r.trajectory, boxes), kSlotSlackM, 1e-3);
}

TEST(ClearanceStep, FailedRefinementFallsBackToAFeasibleInput) {
  // applyClearanceStep on a result that holds its (feasible) input after a failed refinement.
  const auto boxes = slotBoxes();
  const auto world = worldOf(boxes);
  const collision::TrajectoryChecker checker(world);
  optimization::RefineResult result;
  result.trajectory = straightPass(kSlotSlackM - 0.005);
  result.status = optimization::RefineStatus::kMaxIterations;
  optimization::ClearanceOptions o;
  o.target_margin_m = 0.15;
  optimization::ClearanceStepInput in{&checker, dynamics::DynamicLimits{}, kRho, {}, 0.2, 0.02};
  optimization::applyClearanceStep(result, in, o);
  EXPECT_TRUE(result.success);
  EXPECT_EQ(result.status, optimization::RefineStatus::kSuccess);
  EXPECT_GT(analyticMinClearance(result.trajectory, boxes), kSlotSlackM - 0.012);
  // A colliding input is not a starting point: the result stays a failure, unchanged.
  optimization::RefineResult colliding;
  colliding.trajectory = straightPass(0.2);  // through the wall
  colliding.status = optimization::RefineStatus::kMaxIterations;
  optimization::applyClearanceStep(colliding, in, o);
  EXPECT_FALSE(colliding.success);
  EXPECT_FALSE(colliding.clearance.attempted);
}

// The caller's budget: a predicate that fires at once leaves the input as it is; one that fires
// after a few polls ends the step early with an iterate that keeps the input's clearance.
TEST(ClearanceStep, StopPredicateEndsTheStepWithTheBestIterateSoFar) {
  const auto boxes = slotBoxes();
  const auto world = worldOf(boxes);
  const collision::TrajectoryChecker checker(world);
  optimization::ClearanceOptions o;
  o.target_margin_m = 0.15;
  const core::PiecewiseTrajectory input = straightPass(kSlotSlackM - 0.005);
  const double input_clearance = analyticMinClearance(input, boxes);

  const std::function<bool()> now = [] { return true; };
  core::PiecewiseTrajectory at_once = input;
  const optimization::ClearanceReport none =
      optimization::improveClearance(at_once, {&checker, dynamics::DynamicLimits{}, kRho, {}, 0.2, 0.02, &now}, o);
  EXPECT_TRUE(none.stopped);
  EXPECT_FALSE(none.improved);
  EXPECT_EQ(none.solves, 0);
  EXPECT_EQ(at_once.size(), input.size());

  // A predicate that never fires changes nothing.
  const std::function<bool()> never = [] { return false; };
  core::PiecewiseTrajectory plain = input, polled = input;
  const optimization::ClearanceReport a =
      optimization::improveClearance(plain, {&checker, dynamics::DynamicLimits{}, kRho, {}, 0.2, 0.02}, o);
  const optimization::ClearanceReport b =
      optimization::improveClearance(polled, {&checker, dynamics::DynamicLimits{}, kRho, {}, 0.2, 0.02, &never}, o);
  EXPECT_TRUE(a.improved);
  EXPECT_FALSE(b.stopped);
  EXPECT_EQ(a.solves, b.solves);
  EXPECT_EQ(analyticMinClearance(plain, boxes), analyticMinClearance(polled, boxes));
  EXPECT_GT(analyticMinClearance(plain, boxes), input_clearance);
}

TEST(ClearanceStep, LocalTargetIsTheSlotMiddleOrTheTarget) {
  const auto world = worldOf(slotBoxes());
  const Eigen::Vector3d tangent(0.0, 1.0, 0.0);
  const optimization::ClearanceTarget in_slot =
      optimization::localClearanceTarget(*world, {0.06, 0.0, 1.0}, tangent, 0.15);
  EXPECT_NEAR(in_slot.position.x(), 0.0, 0.002);
  EXPECT_NEAR(in_slot.position.y(), 0.0, 1e-12);  // sideways only
  EXPECT_NEAR(in_slot.clearance_m, kSlotSlackM, 0.002);
  const auto open = worldOf({}, {collision::Obstacle::sphere({0.85, 0.0, 1.0}, 0.5)});
  const optimization::ClearanceTarget near_sphere =
      optimization::localClearanceTarget(*open, {0.0, 0.0, 1.0}, tangent, 0.15);
  EXPECT_NEAR(near_sphere.clearance_m, 0.15, 0.0011);
  EXPECT_LT(near_sphere.position.x(), -0.09);
}

// Vertical trees (cylinders) as (x, y, radius): the clearance of p is its horizontal distance to
// the axis minus both radii (the trees are taller than anything the tests fly near).
struct Tree {
  double x, y, radius;
};
constexpr double kTreeHeightM = 10.0;

double analyticTreeClearance(const core::PiecewiseTrajectory& t, const std::vector<Tree>& trees, double dt_s) {
  double best = INFINITY;
  for (double s = 0.0; s <= t.duration(); s += dt_s) {
    const Eigen::Vector3d p = t.position(s);
    for (const Tree& tr : trees)
      best = std::min(best, std::hypot(p.x() - tr.x, p.y() - tr.y) - tr.radius - kRobotRadiusM);
  }
  return best;
}

TEST(ClearanceStep, NeverReturnsLessClearanceThanItsInput) {
  // Fast straight passes (4-6.9 m/s; the clearance samples 8-14 cm apart) through seeded random
  // stands of thin trees, one of them grazed (0-10 mm): whatever the step makes of them, the returned trajectory's
  // least clearance (the analytic one, every 0.5 ms) is not below the input's, beyond the step's 0.1 mm resolution.
  constexpr double kDtS = 5e-4, kToleranceM = 2e-4;  // resolution + the sampling's overestimate
  // 32 cases of 5 thin trees: the step before its continuous acceptance test lost clearance on 2.
  constexpr int kTrials = 32, kTrees = 4;
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  int improved = 0, cases = 0, stopped_cases = 0;
  for (int trial = 0; trial < kTrials; ++trial) {
    const double speed = 4.0 + 2.9 * u01(rng);
    std::vector<Tree> trees;
    const double side = u01(rng) < 0.5 ? -1.0 : 1.0, r0 = 0.05 + 0.2 * u01(rng);
    trees.push_back({side * (kRobotRadiusM + r0 + 0.01 * u01(rng)), -2.0 + 4.0 * u01(rng), r0});
    for (int k = 0; k < kTrees; ++k) {
      const double r = 0.05 + 0.2 * u01(rng), gap = 0.002 + 0.3 * u01(rng);
      trees.push_back({(u01(rng) < 0.5 ? -1.0 : 1.0) * (kRobotRadiusM + r + gap), -3.0 + 6.0 * u01(rng), r});
    }
    std::vector<collision::Obstacle> obstacles;
    for (const Tree& tr : trees)
      obstacles.push_back(collision::Obstacle::cylinder({tr.x, tr.y, 1.0}, tr.radius, kTreeHeightM));
    const auto world = worldOf({}, obstacles);
    const core::PiecewiseTrajectory input = straightPass(0.0, 4, speed);
    const double before = analyticTreeClearance(input, trees, kDtS);
    ASSERT_GT(before, 0.0);
    const collision::TrajectoryChecker checker(world);
    optimization::ClearanceOptions o;
    o.target_margin_m = 0.15;
    optimization::ClearanceStepInput in{&checker, dynamics::DynamicLimits{}, kRho, {}, 0.2, 0.02};
    core::PiecewiseTrajectory out = input;
    const optimization::ClearanceReport report = optimization::improveClearance(out, in, o);
    ++cases;
    improved += report.improved ? 1 : 0;
    EXPECT_GE(analyticTreeClearance(out, trees, kDtS), before - kToleranceM)
        << "trial " << trial << " at " << speed << " m/s";
    EXPECT_GE(report.min_clearance_after_m, report.min_clearance_before_m) << "trial " << trial;
    EXPECT_TRUE(okr_test::independentCheck(*world, out, dynamics::DynamicLimits{}).ok()) << "trial " << trial;
    // The same, stopped half-way by the caller's budget (its predicate fires at the middle poll).
    int polls = 0;
    const std::function<bool()> count = [&polls] { return ++polls < 0; };
    core::PiecewiseTrajectory counted = input;
    optimization::ClearanceStepInput counting = in;
    counting.should_stop = &count;
    optimization::improveClearance(counted, counting, o);
    if (polls < 2) continue;
    const int stop_at = polls / 2 + 1;
    polls = 0;
    const std::function<bool()> half_way = [&polls, stop_at] { return ++polls >= stop_at; };
    optimization::ClearanceStepInput stopping = in;
    stopping.should_stop = &half_way;
    core::PiecewiseTrajectory early = input;
    const optimization::ClearanceReport partial = optimization::improveClearance(early, stopping, o);
    ++stopped_cases;
    EXPECT_TRUE(partial.stopped) << "trial " << trial;
    EXPECT_LE(partial.solves, report.solves) << "trial " << trial;
    EXPECT_GE(analyticTreeClearance(early, trees, kDtS), before - kToleranceM) << "trial " << trial << " (stopped)";
    EXPECT_TRUE(okr_test::independentCheck(*world, early, dynamics::DynamicLimits{}).ok())
        << "trial " << trial << " (stopped)";
  }
  EXPECT_GT(improved, cases / 2);  // the step does something on most of them
  EXPECT_GT(stopped_cases, 0);
}

TEST(ClearanceStep, AlongABoundsFaceTheShiftSlidesOnIt) {
  // A pass 1 mm below the ceiling (bounds z <= 3) past a sphere below and beside it: the way out is
  // up and sideways, but the robot's centre must stay inside the bounds, so the shift slides along
  // the ceiling. The step must neither leave the bounds nor give up.
  const double z = 3.0 - 0.001;
  const Eigen::Vector3d centre(0.4, 0.0, z - std::sqrt(0.6 * 0.6 - 0.4 * 0.4));  // 0.6 m from the pass
  const double radius = 0.6 - kRobotRadiusM - 0.01;                              // 10 mm of clearance
  const auto world = worldOf({}, {collision::Obstacle::sphere(centre, radius)});
  const core::PiecewiseTrajectory input = straightPass(0.0, 4, 4.0, z);
  ASSERT_NEAR(analyticMinClearance(input, {}, {{centre, radius}}), 0.01, 1e-6);
  const optimization::RefineResult r = refineWithTarget(world, input, 0.15);
  ASSERT_TRUE(r.success);
  EXPECT_TRUE(r.clearance.improved);
  EXPECT_TRUE(okr_test::independentCheck(*world, r.trajectory, dynamics::DynamicLimits{}).ok());
  for (double s = 0.0; s <= r.trajectory.duration(); s += 1e-3) ASSERT_LE(r.trajectory.position(s).z(), 3.0);
  EXPECT_GT(analyticMinClearance(r.trajectory, {}, {{centre, radius}}), 0.1);
}

TEST(ClearanceStep, SubdividedKeepsTheCurve) {
  const core::PiecewiseTrajectory t = straightPass(0.1, 2);
  const core::PiecewiseTrajectory s = optimization::subdivided(t, 0.25);
  EXPECT_EQ(s.size(), 16u);  // 2 s pieces -> 8 parts each
  EXPECT_NEAR(s.duration(), t.duration(), 1e-12);
  for (double u = 0.0; u <= t.duration(); u += 0.037) EXPECT_LT((s.position(u) - t.position(u)).norm(), 1e-9);
}

TEST(ClearanceStep, OptionsAreValidated) {
  optimization::ClearanceOptions o;
  EXPECT_NO_THROW(o.validate());
  EXPECT_FALSE(o.enabled());
  o.target_margin_m = -0.1;
  EXPECT_THROW(o.validate(), std::invalid_argument);
  o.target_margin_m = NAN;
  EXPECT_THROW(o.validate(), std::invalid_argument);
  o = {};
  o.max_piece_s = 0.0;
  EXPECT_THROW(o.validate(), std::invalid_argument);
  o = {};
  o.weights.collision = 0.0;
  EXPECT_THROW(o.validate(), std::invalid_argument);
  o = {};
  o.enlarge_factor = 1.0;
  EXPECT_THROW(o.validate(), std::invalid_argument);
  o = {};
  o.max_enlargements = -1;
  EXPECT_THROW(o.validate(), std::invalid_argument);
  o = {};
  o.max_cost_increase = INFINITY;
  EXPECT_THROW(o.validate(), std::invalid_argument);
  o = {};
  o.target_margin_m = 0.15;
  optimization::ProposedRefinerOptions r;
  r.clearance.taper_s = -1.0;
  EXPECT_THROW(r.validate(), std::invalid_argument);
}

}  // namespace
