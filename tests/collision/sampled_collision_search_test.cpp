// collision::sampledCollisionIntervals: at every sample time its verdict is the independent
// oracle's (tests/oracle: closed-form distances and bounds, no library code), its runs are exactly
// the runs of the oracle's colliding samples, the memory never changes a verdict, and bad input
// gets a clear error.
#include "ompl_kino_ro/collision/sampled_collision_search.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>
#include <vector>

#include "../oracle/from_library.h"
#include "../oracle/oracle.h"
#include "../oracle/random_world.h"
#include "../support/hermite_segment.h"

using namespace ompl_kino_ro;

namespace {

// A chain of 1-4 quintics with random end states (continuous in p, v), partly leaving the bounds.
core::PiecewiseTrajectory randomChain(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> px(-0.5, 20.5), py(-5.5, 5.5), pz(-0.2, 3.2), u(-1.0, 1.0), dur(0.3, 2.0);
  std::uniform_int_distribution<int> count(1, 4);
  Eigen::Vector3d a(px(rng), py(rng), pz(rng)), va(u(rng), u(rng), u(rng));
  std::vector<core::PolySegment> segments;
  for (int n = count(rng); n > 0; --n) {
    const Eigen::Vector3d b(px(rng), py(rng), pz(rng)), vb(u(rng), u(rng), u(rng));
    segments.push_back(okr_test::hermiteSegment(a, va, b, vb, dur(rng)));
    a = b;
    va = vb;
  }
  return core::PiecewiseTrajectory(std::move(segments));
}

struct OracleRun {
  double first, last;
  bool out_of_bounds, exits;
};

// The runs of the oracle's colliding samples at j dt (and T), positions from the library's curve.
std::vector<OracleRun> oracleRuns(const oracle::Scene& scene, const core::PiecewiseTrajectory& t, double dt) {
  std::vector<double> times;
  for (long j = 0; static_cast<double>(j) * dt < t.duration(); ++j) times.push_back(static_cast<double>(j) * dt);
  times.push_back(t.duration());
  std::vector<OracleRun> runs;
  bool in_run = false;
  for (const double time : times) {
    const oracle::Vec3 p = oracle::fromLibrary(t.position(time));
    const bool in_bounds = oracle::insideBounds(scene, p);
    const bool colliding = !in_bounds || oracle::robotClearance(scene, p) <= 0.0;
    if (!colliding) {
      if (in_run) runs.back().exits = true;
      in_run = false;
      continue;
    }
    if (!in_run) runs.push_back({time, time, false, false});
    in_run = true;
    runs.back().last = time;
    runs.back().out_of_bounds = runs.back().out_of_bounds || !in_bounds;
  }
  return runs;
}

}  // namespace

// Random chains in random worlds (plates, yawed boxes, cylinders, spheres; r = 0.3 m and a point
// robot), searched with one memory shared by all of them and without: the runs equal the oracle's.
TEST(SampledCollisionSearch, RunsAreTheOraclesCollidingSamples) {
  const oracle::RandomWorld worlds[] = {oracle::randomWorld(61, 0.3, 40), oracle::randomWorld(62, 0.0, 80)};
  std::mt19937_64 rng(63);
  int runs_seen = 0, free_chains = 0;
  for (const oracle::RandomWorld& rw : worlds) {
    collision::SampledSearchMemory memory;
    for (int i = 0; i < 150; ++i) {
      const core::PiecewiseTrajectory t = randomChain(rng);
      const double dt = i % 2 ? 0.02 : 0.013;
      const std::vector<OracleRun> expected = oracleRuns(rw.scene, t, dt);
      const auto plain = collision::sampledCollisionIntervals(*rw.world, t, dt);
      const auto remembered = collision::sampledCollisionIntervals(*rw.world, t, dt, &memory);
      ASSERT_EQ(plain.size(), expected.size()) << "chain " << i;
      ASSERT_EQ(remembered.size(), expected.size()) << "chain " << i;
      for (std::size_t k = 0; k < expected.size(); ++k) {
        for (const auto* got : {&plain[k], &remembered[k]}) {
          EXPECT_NEAR(got->t_entry, expected[k].first, 1e-12) << "chain " << i << " run " << k;
          EXPECT_NEAR(got->t_exit, expected[k].last, 1e-12) << "chain " << i << " run " << k;
          EXPECT_EQ(got->out_of_bounds, expected[k].out_of_bounds) << "chain " << i << " run " << k;
          EXPECT_EQ(got->exits, expected[k].exits) << "chain " << i << " run " << k;
          EXPECT_LT((got->p_entry - t.position(got->t_entry)).norm(), 1e-9);
        }
      }
      runs_seen += static_cast<int>(expected.size());
      free_chains += expected.empty() ? 1 : 0;
    }
  }
  // Both kinds of chains occur (the test is not vacuous).
  EXPECT_GT(runs_seen, 50);
  EXPECT_GT(free_chains, 10);
}

// The memory is a cache of world facts: entries left by one trajectory never make a colliding
// sample of another one look free (a curve through an obstacle after one that passed beside it).
TEST(SampledCollisionSearch, StaleMemoryNeverHidesACollision) {
  const collision::Bounds b{Eigen::Vector3d(0, -5, 0), Eigen::Vector3d(20, 5, 3)};
  collision::WorldOptions wo;
  wo.robot_radius = 0.3;
  const collision::World world(b, {collision::Obstacle::box(Eigen::Vector3d(10, 0, 1.5), Eigen::Vector3d(1, 1, 1))},
                               wo);
  auto line = [](double y) {
    core::PolySegment s;
    s.duration = 4.0;
    s.coeffs.setZero();
    s.coeffs(0, 0) = 2.0;
    s.coeffs(0, 1) = 4.0;  // x from 2 to 18 m
    s.coeffs(1, 0) = y;
    s.coeffs(2, 0) = 1.5;
    return core::PiecewiseTrajectory({s});
  };
  collision::SampledSearchMemory memory;
  EXPECT_TRUE(collision::sampledCollisionIntervals(world, line(-1.0), 0.02, &memory).empty());
  const auto hits = collision::sampledCollisionIntervals(world, line(0.0), 0.02, &memory);
  ASSERT_EQ(hits.size(), 1u);
  // In contact for x in [9.2, 10.8] m (faces at 9.5 and 10.5, r = 0.3), i.e. t in [1.8, 2.2] s:
  // the first and last colliding samples lie within one step inside.
  EXPECT_GE(hits[0].t_entry, 1.8 - 1e-9);
  EXPECT_LE(hits[0].t_entry, 1.82 + 1e-9);
  EXPECT_GE(hits[0].t_exit, 2.18 - 1e-9);
  EXPECT_LE(hits[0].t_exit, 2.2 + 1e-9);
  EXPECT_FALSE(hits[0].out_of_bounds);
  EXPECT_TRUE(hits[0].exits);
}

TEST(SampledCollisionSearch, BadInputGetsAClearError) {
  const oracle::RandomWorld rw = oracle::randomWorld(64, 0.3, 5);
  std::mt19937_64 rng(65);
  const core::PiecewiseTrajectory t = randomChain(rng);
  for (const double dt :
       {0.0, -0.01, std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()})
    EXPECT_THROW(collision::sampledCollisionIntervals(*rw.world, t, dt), std::invalid_argument) << dt;
  core::PolySegment bad = t.segments().front();
  bad.coeffs(1, 3) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(collision::sampledCollisionIntervals(*rw.world, core::PiecewiseTrajectory({bad}), 0.02),
               std::invalid_argument);
  core::PolySegment endless = t.segments().front();
  endless.duration = 1e9;
  EXPECT_THROW(collision::sampledCollisionIntervals(*rw.world, core::PiecewiseTrajectory({endless}), 0.02),
               std::runtime_error);
  EXPECT_TRUE(collision::sampledCollisionIntervals(*rw.world, core::PiecewiseTrajectory(), 0.02).empty());
}
