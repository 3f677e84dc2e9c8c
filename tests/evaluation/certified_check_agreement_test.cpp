// The validator's certified collision check (default) against the sampled one (FCL every 1 mm,
// kept for comparison) and against the independent oracle (tests/oracle), on the existing
// validator cases and on random trajectories in seeded random worlds: the two checks agree
// except where the sampled one misses a collision between its samples, and each of those is a
// real collision by the oracle's certified march.
#include <gtest/gtest.h>

#include <iostream>

#include "../adapters/adapters_test_util.h"
#include "../oracle/from_library.h"
#include "../oracle/random_world.h"
#include "ompl_kino_ro/dynamics/bvp_steer.h"
#include "ompl_kino_ro/evaluation/trajectory_validator.h"

using namespace ompl_kino_ro;

namespace {

using Check = evaluation::ValidationOptions::CollisionCheck;
using oracle::RandomWorld;
using oracle::randomWorld;

evaluation::ValidationReport validate(const std::shared_ptr<const collision::World>& w,
                                      const core::PiecewiseTrajectory& t, Check mode) {
  evaluation::ValidationOptions o;
  o.collision_check = mode;
  dynamics::DynamicLimits loose;  // collision verdicts only: no limit may fail first
  loose.v_max = loose.a_max = loose.j_max = 1e5;
  return evaluation::TrajectoryValidator(w, loose, o).validate(t);
}

core::PolySegment straight(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return dynamics::steer(dynamics::KinoState::atRest(a), dynamics::KinoState::atRest(b), {}).segment;
}

// Two steer segments through random states, each 2-6 m long.
core::PiecewiseTrajectory randomTrajectory(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  dynamics::KinoState x = okr_test::randomState(rng);
  core::PiecewiseTrajectory t;
  for (int k = 0; k < 2; ++k) {
    dynamics::KinoState y = okr_test::randomState(rng);
    const Eigen::Vector3d d = y.p - x.p;
    y.p = x.p + d.normalized() * (2.0 + 4.0 * u(rng));
    y.p = y.p.cwiseMax(Eigen::Vector3d(0.5, -4.5, 0.3)).cwiseMin(Eigen::Vector3d(19.5, 4.5, 2.7));
    t.append(dynamics::steer(x, y, {}).segment);
    x = y;
  }
  return t;
}

struct Tally {
  int both_free = 0, both_reject = 0, certified_only = 0, certified_only_confirmed = 0;
};

void compare(const RandomWorld& rw, std::uint64_t seed, int trajectories, Tally& tally) {
  std::mt19937_64 rng(seed);
  for (int i = 0; i < trajectories; ++i) {
    const core::PiecewiseTrajectory t = randomTrajectory(rng);
    const auto cert = validate(rw.world, t, Check::kCertified);
    const auto samp = validate(rw.world, t, Check::kSampled);
    const oracle::Report truth = oracle::check(rw.scene, oracle::fromLibrary(t), {1e5, 1e5, 1e5}, {}, {});
    // Never accepts what the sampled check or the oracle rejects.
    if (!samp.collision_free || !truth.collision_free || !truth.in_bounds) {
      EXPECT_FALSE(cert.collision_free) << "trajectory " << i << ": sampled " << samp.message << ", oracle "
                                        << truth.message;
    }
    // Its accepted trajectories keep >= ε/2 = 5e-7 m, which the oracle (exact to 1e-9 m) confirms.
    if (cert.collision_free) {
      EXPECT_TRUE(truth.collision_free && truth.in_bounds) << "trajectory " << i;
    }
    if (cert.collision_free && samp.collision_free) ++tally.both_free;
    if (!cert.collision_free && !samp.collision_free) {
      ++tally.both_reject;
      EXPECT_LE(*cert.first_collision_s, *samp.first_collision_s + 1e-9) << "trajectory " << i;
    }
    if (!cert.collision_free && samp.collision_free) {
      ++tally.certified_only;
      tally.certified_only_confirmed += !truth.collision_free || !truth.in_bounds;
    }
  }
}

}  // namespace

// The cases of the validator tests (adapters/validator_test.cpp), in both modes.
TEST(CertifiedCheck, AgreesWithTheSampledCheckOnTheValidatorCases) {
  auto world = okr_test::wallWithGap();
  const core::PiecewiseTrajectory cases[] = {
      core::PiecewiseTrajectory({straight({3, 0, 1.5}, {17, 0, 1.5})}),  // the gap
      core::PiecewiseTrajectory({straight({1, 3, 1.5}, {19, 3, 1.5})}),  // the wall
      core::PiecewiseTrajectory({straight({1, 0, 1.5}, {5, 0, 1.5}), straight({5, 0.5, 1.5}, {8, 0, 1.5})}),  // a jump
  };
  for (const auto& t : cases) {
    const auto cert = validate(world, t, Check::kCertified), samp = validate(world, t, Check::kSampled);
    EXPECT_EQ(cert.collision_free, samp.collision_free);
    if (!samp.collision_free) {
      // The contact at x = 10 - 0.5 - 0.3, within the sweep's tolerance before the first sample.
      EXPECT_NEAR(t.position(*cert.first_collision_s).x(), 9.2, 1e-5);
      EXPECT_LE(*cert.first_collision_s, *samp.first_collision_s);
      EXPECT_NE(cert.message.find("collision"), std::string::npos) << cert.message;
    }
    EXPECT_LT(cert.samples * 20, samp.samples) << "the sweep should need far fewer FCL queries";
  }
}

TEST(CertifiedCheck, GrazingPassesAreDecidedLikeTheSampledCheck) {
  auto world = okr_test::wallWithGap();  // the gap's edges are at y = +-1, r = 0.3
  for (const double offset : {1e-4, -1e-4}) {
    const double y = 1.0 - 0.3 - offset;  // clearance = offset along the gap's edge, x in [9.5, 10.5]
    const core::PiecewiseTrajectory t({straight({3, y, 1.5}, {17, y, 1.5})});
    const auto cert = validate(world, t, Check::kCertified), samp = validate(world, t, Check::kSampled);
    EXPECT_EQ(cert.collision_free, offset > 0) << offset;
    EXPECT_EQ(samp.collision_free, offset > 0) << offset;
  }
}

TEST(CertifiedCheck, AgreesOnRandomTrajectoriesExceptSampledMisses) {
  struct Run {
    const char* name;
    RandomWorld world;
    std::uint64_t seed;
  };
  const Run runs[] = {{"r = 0.3 m, 25 obstacles", randomWorld(11, 0.3, 25), 12},
                      // A point robot: the thin plates tunnel through 1 mm samples more often.
                      {"point robot, 60 obstacles", randomWorld(21, 0.0, 60), 22}};
  Tally total;
  for (const Run& run : runs) {
    Tally tally;
    compare(run.world, run.seed, 150, tally);
    std::cout << "[ agreement ] " << run.name << ", 150 random trajectories: both free " << tally.both_free
              << ", both reject " << tally.both_reject << ", certified only " << tally.certified_only
              << " (oracle-confirmed collisions " << tally.certified_only_confirmed << ")\n";
    EXPECT_EQ(tally.certified_only, tally.certified_only_confirmed)
        << "a certified-only rejection that is no collision";
    total.both_free += tally.both_free;
    total.both_reject += tally.both_reject;
    total.certified_only += tally.certified_only;
  }
  // Both verdicts occur often enough for the agreement to mean something, and the tunnelling case
  // does occur.
  EXPECT_GT(total.both_free, 30);
  EXPECT_GT(total.both_reject, 30);
  EXPECT_GT(total.certified_only, 0);
}
