// State space, propagator, objective and validity checker against independent properties.
#include <gtest/gtest.h>

#include <ompl/base/ScopedState.h>
#include <ompl/control/spaces/RealVectorControlSpace.h>
#include <cmath>
#include <limits>

#include "adapters_test_util.h"
#include "ompl_kino_ro/adapters/kino_setup.h"
#include "ompl_kino_ro/adapters/time_jerk_objective.h"
#include "ompl_kino_ro/adapters/triple_integrator_propagator.h"
#include "ompl_kino_ro/adapters/triple_integrator_state_space.h"
#include "ompl_kino_ro/adapters/world_validity_checker.h"
#include "ompl_kino_ro/dynamics/bvp_steer.h"

namespace ob = ompl::base;
namespace oc = ompl::control;
using namespace ompl_kino_ro;

TEST(TripleIntegratorStateSpace, SanityChecksPassAndMetricIsConsistent) {
  auto space = std::make_shared<adapters::TripleIntegratorStateSpace>();
  space->setBounds(okr_test::emptyWorld()->bounds(), dynamics::DynamicLimits{});
  space->setup();
  EXPECT_NO_THROW(space->sanityChecks());
  std::mt19937_64 rng(3);
  ob::ScopedState<> a(space), b(space);
  for (int i = 0; i < 200; ++i) {
    adapters::fromKinoState(okr_test::randomState(rng), a.get());
    adapters::fromKinoState(okr_test::randomState(rng), b.get());
    const double d = space->distance(a.get(), b.get());
    EXPECT_NEAR(d, space->distance(b.get(), a.get()), 1e-12);
    EXPECT_LE(d, space->getMaximumExtent());
    const dynamics::KinoState x = adapters::toKinoState(a.get()), y = adapters::toKinoState(b.get());
    const double w =
        std::sqrt((x.p - y.p).squaredNorm() + 0.25 * (x.v - y.v).squaredNorm() + 0.0625 * (x.a - y.a).squaredNorm());
    EXPECT_NEAR(d, w, 1e-12);
  }
}

TEST(TripleIntegratorStateSpace, DefaultProjectionIsThePosition) {
  auto space = std::make_shared<adapters::TripleIntegratorStateSpace>();
  space->setBounds(okr_test::emptyWorld()->bounds(), dynamics::DynamicLimits{});
  space->setup();
  auto proj = space->getDefaultProjection();
  ASSERT_EQ(proj->getDimension(), 3u);
  ob::ScopedState<> s(space);
  std::mt19937_64 rng(5);
  const dynamics::KinoState x = okr_test::randomState(rng);
  adapters::fromKinoState(x, s.get());
  Eigen::VectorXd out(3);
  proj->project(s.get(), out);
  EXPECT_NEAR((out - x.p).norm(), 0.0, 1e-12);
}

TEST(TripleIntegratorPropagator, ExactAliasingAndSteer) {
  auto ss = adapters::makeSetup(okr_test::emptyWorld(), dynamics::KinoState::atRest({1, 0, 1}),
                                dynamics::KinoState::atRest({15, 0, 1}));
  ss->setup();
  const oc::SpaceInformationPtr& si = ss->getSpaceInformation();
  const auto& prop = static_cast<const adapters::TripleIntegratorPropagator&>(*si->getStatePropagator());
  EXPECT_FALSE(prop.canSteer());
  std::mt19937_64 rng(7);
  oc::Control* c = si->allocControl();
  ob::State* s = si->allocState();
  ob::State* r = si->allocState();
  for (int i = 0; i < 50; ++i) {
    const dynamics::KinoState x = okr_test::randomState(rng);
    const Eigen::Vector3d j(3.0, -2.0, 1.0);
    for (int k = 0; k < 3; ++k) c->as<oc::RealVectorControlSpace::ControlType>()->values[k] = j[k];
    adapters::fromKinoState(x, s);
    prop.propagate(s, c, 0.37, r);
    const dynamics::KinoState e = dynamics::propagate(x, j, 0.37);
    const dynamics::KinoState got = adapters::toKinoState(r);
    EXPECT_NEAR((got.p - e.p).norm() + (got.v - e.v).norm() + (got.a - e.a).norm(), 0.0, 1e-12);
    prop.propagate(s, c, 0.37, s);  // aliasing
    EXPECT_NEAR(si->distance(s, r), 0.0, 1e-12);
    // Backward propagation inverts forward propagation.
    prop.propagate(r, c, -0.37, r);
    EXPECT_NEAR((adapters::toKinoState(r).p - x.p).norm(), 0.0, 1e-9);
    // analyticSteer = dynamics::steer with the propagator's rho, and the segment ends at the target.
    const dynamics::KinoState y = okr_test::randomState(rng);
    adapters::fromKinoState(x, s);
    adapters::fromKinoState(y, r);
    const dynamics::SteerResult st = prop.analyticSteer(s, r);
    ASSERT_TRUE(st.ok());
    const dynamics::KinoState end = dynamics::stateAt(st.segment, st.duration);
    EXPECT_NEAR((end.p - y.p).norm() + (end.v - y.v).norm() + (end.a - y.a).norm(), 0.0, 1e-6);
  }
  si->freeControl(c);
  si->freeState(s);
  si->freeState(r);
}

TEST(TimeJerkObjective, MotionCostIsTheSteerCostAndIsNotSymmetric) {
  auto ss = adapters::makeSetup(okr_test::emptyWorld(), dynamics::KinoState::atRest({1, 0, 1}),
                                dynamics::KinoState::atRest({15, 0, 1}));
  ss->setup();
  auto opt = ss->timeJerkObjective();
  ASSERT_TRUE(opt);
  EXPECT_EQ(ss->getProblemDefinition()->getOptimizationObjective(), opt);
  EXPECT_FALSE(opt->isSymmetric());
  std::mt19937_64 rng(11);
  ob::ScopedState<> a(ss->getStateSpace()), b(ss->getStateSpace());
  int asymmetric = 0;
  for (int i = 0; i < 100; ++i) {
    const dynamics::KinoState x = okr_test::randomState(rng), y = okr_test::randomState(rng);
    adapters::fromKinoState(x, a.get());
    adapters::fromKinoState(y, b.get());
    const dynamics::SteerResult r = dynamics::steer(x, y, {});
    ASSERT_TRUE(r.ok());
    EXPECT_NEAR(opt->motionCost(a.get(), b.get()).value(), r.cost, 1e-9 * r.cost);
    // The cost of the exact segment equals the steer cost.
    EXPECT_NEAR(opt->trajectoryCost(core::PiecewiseTrajectory({r.segment})), r.cost, 1e-6 * r.cost);
    if (std::abs(opt->motionCost(b.get(), a.get()).value() - r.cost) > 1e-6 * r.cost) ++asymmetric;
  }
  EXPECT_GT(asymmetric, 90);
  EXPECT_EQ(opt->motionCost(a.get(), a.get()).value(), 0.0);
}

TEST(WorldValidityChecker, BoundsLimitsCollisionAndExactClearance) {
  auto world = okr_test::wallWithGap();
  auto ss = adapters::makeSetup(world, dynamics::KinoState::atRest({1, 0, 1}), dynamics::KinoState::atRest({19, 0, 1}));
  ss->setup();
  const auto& si = ss->getSpaceInformation();
  ob::ScopedState<> s(ss->getStateSpace());
  const auto check = [&](const dynamics::KinoState& x) {
    adapters::fromKinoState(x, s.get());
    return si->isValid(s.get());
  };
  EXPECT_TRUE(check(dynamics::KinoState::atRest({2, 0, 1})));
  EXPECT_FALSE(check(dynamics::KinoState::atRest({10, 3, 1})));   // inside the wall
  EXPECT_FALSE(check(dynamics::KinoState::atRest({2, 0, 3.5})));  // out of bounds
  EXPECT_FALSE(check({{2, 0, 1}, {5, 5, 0}, {0, 0, 0}}));         // |v| = 7.07 > 7, each axis within the box
  EXPECT_TRUE(check({{2, 0, 1}, {4.9, 4.9, 0}, {0, 0, 0}}));
  EXPECT_FALSE(check({{2, 0, 1}, {0, 0, 0}, {4, 4, 0}}));  // |a| = 5.66 > 5
  std::mt19937_64 rng(13);
  for (int i = 0; i < 100; ++i) {
    const dynamics::KinoState x = okr_test::randomState(rng);
    adapters::fromKinoState(x, s.get());
    EXPECT_EQ(si->isValid(s.get()), world->isFreeExact(x.p) && x.v.norm() <= 7 && x.a.norm() <= 5);
    EXPECT_DOUBLE_EQ(si->getStateValidityChecker()->clearance(s.get()), world->clearanceExact(x.p));
  }
}

TEST(KinoSetup, ProblemErrorsNameTheCause) {
  auto world = okr_test::wallWithGap();
  auto ok = adapters::makeSetup(world, dynamics::KinoState::atRest({1, 0, 1}), dynamics::KinoState::atRest({19, 0, 1}));
  EXPECT_EQ(ok->problemError(), "");
  auto bad_start =
      adapters::makeSetup(world, dynamics::KinoState::atRest({10, 3, 1}), dynamics::KinoState::atRest({19, 0, 1}));
  EXPECT_NE(bad_start->problemError().find("start"), std::string::npos);
  EXPECT_NE(bad_start->problemError().find("collision"), std::string::npos);
  auto bad_goal =
      adapters::makeSetup(world, dynamics::KinoState::atRest({1, 0, 1}), dynamics::KinoState::atRest({25, 0, 1}));
  EXPECT_NE(bad_goal->problemError().find("goal"), std::string::npos);
  EXPECT_NE(bad_goal->problemError().find("outside"), std::string::npos);
  adapters::SetupOptions o;
  o.rho = -1;
  EXPECT_THROW(adapters::KinoSetup(world, o), std::invalid_argument);
  EXPECT_THROW(adapters::KinoSetup(nullptr), std::invalid_argument);
}

// SetupOptions::validate() is what the KinoSetup constructor checks: each bad field throws alone,
// and the constructor's message names it.
TEST(KinoSetup, OptionsValidateEachField) {
  EXPECT_NO_THROW(adapters::SetupOptions{}.validate());
  using O = adapters::SetupOptions;
  const auto with = [](auto edit) {
    O o;
    edit(o);
    return o;
  };
  const auto world =
      std::make_shared<collision::World>(collision::Bounds{{0, 0, 0}, {5, 5, 5}}, std::vector<collision::Obstacle>{});
  for (const O& o : {with([](O& s) { s.limits.a_max = 0; }), with([](O& s) { s.limits.j_max = std::nan(""); }),
                     with([](O& s) { s.rho = INFINITY; }), with([](O& s) { s.propagation_step_s = 0; }),
                     with([](O& s) { s.min_control_steps = 0; }), with([](O& s) { s.max_control_steps = 0; }),
                     with([](O& s) { s.goal_threshold = -1; }), with([](O& s) { s.safety_margin_m = 11; })}) {
    EXPECT_THROW(o.validate(), std::invalid_argument);
    try {
      adapters::KinoSetup setup(world, o);
      ADD_FAILURE() << "KinoSetup accepted bad options";
    } catch (const std::invalid_argument& e) {
      EXPECT_EQ(std::string(e.what()).rfind("KinoSetup: ", 0), 0u) << e.what();
    }
  }
}

// SetupOptions::safety_margin_m: the scene overloads plan in a world whose robot radius is
// inflated by the margin, so a clearance there + the margin is the true-radius clearance.
TEST(KinoSetup, SafetyMarginInflatesTheRobotRadius) {
  scenes::Scene scene;
  scene.bounds.min = {0, -5, 0};
  scene.bounds.max = {20, 5, 3};
  scene.robot_radius = 0.3;
  scene.obstacles = {collision::Obstacle::sphere({10, 0, 1.5}, 1.0)};
  scene.start = {1, 0, 1.5};
  scene.goal = {19, 0, 1.5};
  scene.has_start_goal = true;
  const auto truth = scenes::buildWorld(scene);

  adapters::SetupOptions o;
  o.safety_margin_m = 0.25;
  auto ss = adapters::makeSetup(scene, o);
  EXPECT_DOUBLE_EQ(ss->safetyMargin(), 0.25);
  EXPECT_DOUBLE_EQ(ss->world()->robotRadius(), 0.55);
  EXPECT_EQ(ss->problemError(), "");
  for (const Eigen::Vector3d& p :
       {Eigen::Vector3d(8.0, 0, 1.5), Eigen::Vector3d(10, 1.6, 1.5), Eigen::Vector3d(3, 2, 1)})
    EXPECT_NEAR(ss->world()->clearanceExact(p) + o.safety_margin_m, truth->clearanceExact(p), 1e-9);

  // Free for the true radius (clearance 0.1 m) but within the margin: the message names the margin.
  auto near = adapters::makeSetup(scene, dynamics::KinoState::atRest({8.6, 0, 1.5}),
                                  dynamics::KinoState::atRest(scene.goal), o);
  EXPECT_TRUE(truth->isFreeExact({8.6, 0, 1.5}));
  EXPECT_FALSE(near->startValid());
  EXPECT_NE(near->problemError().find("start"), std::string::npos) << near->problemError();
  EXPECT_NE(near->problemError().find("safety margin"), std::string::npos) << near->problemError();
  // Without the margin the same start is valid.
  EXPECT_TRUE(
      adapters::makeSetup(scene, dynamics::KinoState::atRest({8.6, 0, 1.5}), dynamics::KinoState::atRest(scene.goal))
          ->startValid());

  for (const double bad : {-0.1, std::nan(""), std::numeric_limits<double>::infinity(), 1e6}) {
    o.safety_margin_m = bad;
    EXPECT_THROW(adapters::makeSetup(scene, o), std::invalid_argument) << bad;
    EXPECT_THROW(adapters::KinoSetup(truth, o), std::invalid_argument) << bad;
  }
  // A user's World cannot be inflated: a non-zero margin is rejected, not silently ignored.
  o.safety_margin_m = 0.1;
  EXPECT_THROW(
      adapters::makeSetup(truth, dynamics::KinoState::atRest(scene.start), dynamics::KinoState::atRest(scene.goal), o),
      std::invalid_argument);
}
