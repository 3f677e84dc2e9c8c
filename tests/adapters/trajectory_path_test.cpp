// TrajectoryPath: PathControl::check() passes, the re-propagated states track the exact trajectory,
// cost() and length() come from the exact segments; toTrajectory() inverts a PathControl.
#include <gtest/gtest.h>

#include <ompl/control/spaces/RealVectorControlSpace.h>

#include "adapters_test_util.h"
#include "ompl_kino_ro/adapters/kino_setup.h"
#include "ompl_kino_ro/adapters/time_jerk_objective.h"
#include "ompl_kino_ro/adapters/trajectory_path.h"
#include "ompl_kino_ro/adapters/triple_integrator_state_space.h"
#include "ompl_kino_ro/dynamics/bvp_steer.h"
#include "ompl_kino_ro/dynamics/derivative_limits.h"

namespace oc = ompl::control;
using namespace ompl_kino_ro;

namespace {

// A rest-to-rest trajectory of `n` steer segments through random via states (inside limits).
core::PiecewiseTrajectory randomTrajectory(std::mt19937_64& rng, int n) {
  core::PiecewiseTrajectory t;
  dynamics::KinoState x = dynamics::KinoState::atRest({2, 0, 1.5});
  for (int i = 0; i < n; ++i) {
    dynamics::KinoState y = okr_test::randomState(rng, 2.0, 1.0);
    y.p.y() *= 0.5;
    if (i == n - 1) y = dynamics::KinoState::atRest(y.p);
    const dynamics::SteerResult r = dynamics::steer(x, y, {});
    t.append(r.segment);
    x = y;
  }
  return t;
}

}  // namespace

TEST(TrajectoryPath, CheckPassesAndStatesTrackTheExactTrajectory) {
  auto ss = adapters::makeSetup(okr_test::emptyWorld(), dynamics::KinoState::atRest({2, 0, 1.5}),
                                dynamics::KinoState::atRest({15, 0, 1}));
  ss->setup();
  std::mt19937_64 rng(17);
  int checked = 0;
  for (int trial = 0; trial < 20; ++trial) {
    const core::PiecewiseTrajectory t = randomTrajectory(rng, 1 + trial % 4);
    if (dynamics::trajectoryMaxima(t).max_speed > 6.5 || dynamics::trajectoryMaxima(t).max_acc > 4.5) continue;
    bool inside = true;
    for (const auto& p : t.samplePositions(0.01)) inside = inside && ss->world()->isFree(p);
    if (!inside) continue;
    ++checked;
    const adapters::TrajectoryPath path(ss->getSpaceInformation(), t, 50.0);
    EXPECT_TRUE(path.check()) << "trial " << trial;
    const double dt = ss->getSpaceInformation()->getPropagationStepSize();
    EXPECT_EQ(path.getControlCount(), static_cast<std::size_t>(std::ceil(t.duration() / dt - 1e-9)));
    double worst = 0.0;
    for (std::size_t k = 0; k < path.getStateCount(); ++k) {
      const double tk = std::min(static_cast<double>(k) * dt, t.duration());
      if (static_cast<double>(k) * dt > t.duration()) continue;
      const dynamics::KinoState s = adapters::toKinoState(path.getState(static_cast<unsigned>(k)));
      worst = std::max(worst, (s.p - t.position(tk)).norm());
    }
    EXPECT_LT(worst, 1e-4);  // bounded by the per-step averaging error, not accumulating
    // The last stored state is the goal at rest (the reference continues with zero jerk past T).
    const dynamics::KinoState end =
        adapters::toKinoState(path.getState(static_cast<unsigned>(path.getStateCount() - 1)));
    EXPECT_LT((end.p - t.position(t.duration())).norm(), 1e-4);
    EXPECT_NEAR(path.length(), t.duration(), 1e-12);
    EXPECT_NEAR(path.cost(ss->getProblemDefinition()->getOptimizationObjective()).value(),
                50.0 * t.duration() + 0.5 * t.jerkIntegral(), 1e-9);
    // The copy keeps the exact segments.
    const adapters::TrajectoryPath copy(path);
    EXPECT_EQ(copy.segments().size(), t.size());
    EXPECT_TRUE(copy.check());
    // The PathControl part, read back as constant-jerk pieces, stays close to the exact trajectory.
    const core::PiecewiseTrajectory back = adapters::toTrajectory(path);
    EXPECT_LT((back.position(t.duration()) - t.position(t.duration())).norm(), 1e-4);
  }
  EXPECT_GT(checked, 5);
}

TEST(TrajectoryPath, RejectsEmptyAndNonFinite) {
  auto ss = adapters::makeSetup(okr_test::emptyWorld(), dynamics::KinoState::atRest({2, 0, 1.5}),
                                dynamics::KinoState::atRest({15, 0, 1}));
  ss->setup();
  EXPECT_THROW(adapters::TrajectoryPath(ss->getSpaceInformation(), core::PiecewiseTrajectory{}), std::invalid_argument);
  core::PolySegment s;
  s.duration = 1.0;
  s.coeffs(0, 3) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(adapters::TrajectoryPath(ss->getSpaceInformation(), core::PiecewiseTrajectory({s})),
               std::invalid_argument);
}

TEST(PathControlCost, MatchesTheExactCostOfConstantJerkPieces) {
  auto ss = adapters::makeSetup(okr_test::emptyWorld(), dynamics::KinoState::atRest({2, 0, 1.5}),
                                dynamics::KinoState::atRest({15, 0, 1}));
  ss->setup();
  std::mt19937_64 rng(19);
  const core::PiecewiseTrajectory t = randomTrajectory(rng, 2);
  const adapters::TrajectoryPath path(ss->getSpaceInformation(), t, 50.0);
  const core::PiecewiseTrajectory pieces = adapters::toTrajectory(path);
  EXPECT_NEAR(adapters::pathControlCost(path, 50.0), dynamics::trajectoryCost(pieces, 50.0), 1e-6);
}
