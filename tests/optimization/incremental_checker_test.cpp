// collision::IncrementalChecker: a segment it certifies free is free by the independent oracle
// (tests/oracle), grazing and touching candidates included; its collision intervals equal the
// checker's exactly; and the Proposed refiner gives identical results with and without it.
#include <gtest/gtest.h>

#include <random>

#include "../oracle/random_world.h"
#include "front_end_generator.h"
#include "ompl_kino_ro/collision/incremental_checker.h"
#include "ompl_kino_ro/dynamics/bvp_steer.h"
#include "ompl_kino_ro/optimization/proposed_refiner.h"
#include "ompl_kino_ro/scenes/scene.h"
#include "ompl_kino_ro/scenes/scene_generators.h"

using namespace ompl_kino_ro;

namespace {

constexpr double kLoose = 1e5;  // limits no collision verdict can fail on

// The oracle's verdict on one segment: free of obstacles and inside the bounds.
bool oracleFree(const oracle::Scene& scene, const core::PolySegment& s) {
  const oracle::Report r =
      oracle::check(scene, oracle::fromLibrary(core::PiecewiseTrajectory({s})), {kLoose, kLoose, kLoose}, {}, {});
  return r.collision_free && r.in_bounds;
}

// A chain of steer segments through random states inside the random world's bounds.
core::PiecewiseTrajectory randomReference(std::mt19937_64& rng, int segments) {
  std::uniform_real_distribution<double> u(-1.0, 1.0), px(1.0, 19.0), py(-4.0, 4.0), pz(0.5, 2.5);
  dynamics::KinoState x = dynamics::KinoState::atRest({px(rng), py(rng), pz(rng)});
  core::PiecewiseTrajectory t;
  for (int k = 0; k < segments; ++k) {
    dynamics::KinoState y;
    y.p = {px(rng), py(rng), pz(rng)};
    y.p = x.p + (y.p - x.p).normalized() * (2.0 + 3.0 * (0.5 + 0.5 * u(rng)));
    y.p = y.p.cwiseMax(Eigen::Vector3d(0.5, -4.5, 0.3)).cwiseMin(Eigen::Vector3d(19.5, 4.5, 2.7));
    y.v = Eigen::Vector3d(u(rng), u(rng), u(rng)) * 2.0;
    t.append(dynamics::steer(x, y, {}).segment);
    x = y;
  }
  return t;
}

// `s` moved in normalized time by a random polynomial whose coefficients are at most `amplitude_m`
// each, and lasting `duration_factor` times as long (the checker compares at the same normalized time).
core::PolySegment perturbed(const core::PolySegment& s, std::mt19937_64& rng, double amplitude_m,
                            double duration_factor) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  core::PolySegment out;
  out.duration = s.duration * duration_factor;
  for (int i = 0; i < 6; ++i) {
    const double to_normalized = std::pow(s.duration, i), from_normalized = std::pow(out.duration, -i);
    for (int k = 0; k < 3; ++k)
      out.coeffs(k, i) = (s.coeffs(k, i) * to_normalized + amplitude_m * u(rng)) * from_normalized;
  }
  return out;
}

void expectSameIntervals(const std::vector<collision::CollisionInterval>& a,
                         const std::vector<collision::CollisionInterval>& b, const std::string& what) {
  ASSERT_EQ(a.size(), b.size()) << what;
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].t_entry, b[i].t_entry) << what;
    EXPECT_EQ(a[i].t_exit, b[i].t_exit) << what;
    EXPECT_EQ(a[i].p_entry, b[i].p_entry) << what;
    EXPECT_EQ(a[i].p_exit, b[i].p_exit) << what;
    EXPECT_EQ(a[i].exits, b[i].exits) << what;
    EXPECT_EQ(a[i].out_of_bounds, b[i].out_of_bounds) << what;
  }
}

}  // namespace

// Random references in random worlds (the reference itself may collide), marched and remembered;
// candidates from nearly equal to far off: every certified segment is free by the oracle, the
// intervals equal the checker's, and the certificate does certify often enough to matter.
TEST(IncrementalChecker, CertifiedSegmentsAreFreeByTheOracleAndIntervalsMatchTheChecker) {
  const oracle::RandomWorld worlds[] = {oracle::randomWorld(31, 0.3, 25), oracle::randomWorld(32, 0.0, 60)};
  std::mt19937_64 rng(33);
  int certified = 0, oracle_free = 0, candidates = 0;
  for (const oracle::RandomWorld& rw : worlds) {
    const collision::TrajectoryChecker checker(rw.world);
    for (int trial = 0; trial < 25; ++trial) {
      const core::PiecewiseTrajectory reference = randomReference(rng, 3);
      collision::IncrementalChecker incremental(checker);
      expectSameIntervals(incremental.collisionIntervals(reference), checker.collisionIntervals(reference),
                          "reference " + std::to_string(trial));
      for (const double amplitude : {0.0, 1e-3, 0.02, 0.1, 0.4, 1.5}) {
        for (const double factor : {1.0, 1.0 / 0.9}) {
          std::vector<core::PolySegment> segs;
          for (const auto& s : reference.segments()) segs.push_back(perturbed(s, rng, amplitude, factor));
          const core::PiecewiseTrajectory candidate(segs);
          for (std::size_t k = 0; k < segs.size(); ++k) {
            ++candidates;
            const bool free = oracleFree(rw.scene, segs[k]);
            oracle_free += free ? 1 : 0;
            if (incremental.certifiesFree(k, segs[k])) {
              ++certified;
              EXPECT_TRUE(free) << "certified but not free: trial " << trial << ", amplitude " << amplitude;
            }
          }
          // This also remembers the candidate's free marched segments for the next candidates.
          expectSameIntervals(incremental.collisionIntervals(candidate), checker.collisionIntervals(candidate),
                              "trial " + std::to_string(trial));
        }
      }
    }
  }
  std::cout << "[ incremental ] " << candidates << " candidate segments, " << oracle_free << " free by the oracle, "
            << certified << " certified\n";
  EXPECT_GT(certified, oracle_free / 3) << "the certificate should vouch for a good share of the free segments";
}

// A reference along a box face at a clearance of 5 cm; candidates moved towards the face keep 4 cm
// (certified), stay free by 5e-4 or 1e-4 m, touch it, or cut 1e-6 m into it. Only free ones may be
// certified; the touching and colliding ones never are (and the oracle agrees they are contacts).
TEST(IncrementalChecker, GrazingAndTouchingCandidatesAreNotCertified) {
  // A box with its top face at z = 1; the robot (r = 0.3) flies along it.
  const collision::Bounds bounds{{0, -5, 0}, {20, 5, 3}};
  const Eigen::Vector3d center(10, 0, 0.5), size(4, 4, 1);
  collision::WorldOptions wo;
  wo.robot_radius = 0.3;
  auto world = std::make_shared<collision::World>(bounds, std::vector{collision::Obstacle::box(center, size)}, wo);
  oracle::Scene scene;
  scene.bounds_min = {0, -5, 0};
  scene.bounds_max = {20, 5, 3};
  scene.robot_radius = 0.3;
  scene.boxes.push_back({oracle::fromLibrary(center), oracle::fromLibrary(Eigen::Vector3d(size / 2)), 0.0});
  const collision::TrajectoryChecker checker(world);

  auto level = [](double z) {
    return dynamics::steer(dynamics::KinoState::atRest({6, 0, z}), dynamics::KinoState::atRest({14, 0, z}), {}).segment;
  };
  const double z_touch = 1.0 + 0.3;
  const core::PiecewiseTrajectory reference({level(z_touch + 0.05)});
  collision::IncrementalChecker incremental(checker);
  EXPECT_FALSE(incremental.certifiesFree(0, reference.segments()[0])) << "nothing remembered yet";
  EXPECT_TRUE(incremental.collisionIntervals(reference).empty());
  EXPECT_TRUE(incremental.certifiesFree(0, reference.segments()[0]));
  EXPECT_TRUE(incremental.certifiesFree(0, level(z_touch + 0.04)));
  const struct {
    double z;
    bool free;
  } cases[] = {{z_touch + 5e-4, true}, {z_touch + 1e-4, true}, {z_touch, false}, {z_touch - 1e-6, false}};
  for (const auto& c : cases) {
    const core::PolySegment s = level(c.z);
    EXPECT_EQ(oracleFree(scene, s), c.free) << "oracle at z = " << c.z;
    if (!c.free) {
      EXPECT_FALSE(incremental.certifiesFree(0, s)) << "z = " << c.z;
    }
    const core::PiecewiseTrajectory t({s});
    collision::IncrementalChecker copy = incremental;  // keeps the 5 cm reference remembered
    expectSameIntervals(copy.collisionIntervals(t), checker.collisionIntervals(t), "z = " + std::to_string(c.z));
  }
  // After marching a grazing candidate (free by 1e-4 m), it is remembered: the touching one is still refused.
  incremental.collisionIntervals(core::PiecewiseTrajectory({level(z_touch + 1e-4)}));
  EXPECT_FALSE(incremental.certifiesFree(0, level(z_touch)));
  EXPECT_FALSE(incremental.certifiesFree(0, level(z_touch - 1e-6)));
  // Out of the bounds (the clearance ignores them): above the top face by 1 mm, far from obstacles.
  collision::IncrementalChecker high(checker);
  high.collisionIntervals(core::PiecewiseTrajectory({level(2.8)}));
  EXPECT_TRUE(high.certifiesFree(0, level(2.8)));
  EXPECT_FALSE(high.certifiesFree(0, level(3.001)));
  EXPECT_FALSE(oracleFree(scene, level(3.001)));
}

TEST(IncrementalChecker, BadInputThrowsLikeTheChecker) {
  const oracle::RandomWorld rw = oracle::randomWorld(41, 0.3, 5);
  const collision::TrajectoryChecker checker(rw.world);
  collision::IncrementalChecker incremental(checker);
  std::mt19937_64 rng(42);
  const core::PiecewiseTrajectory reference = randomReference(rng, 2);
  incremental.collisionIntervals(reference);
  core::PolySegment bad = reference.segments()[0];
  bad.coeffs(0, 0) = std::nan("");
  EXPECT_FALSE(incremental.certifiesFree(0, bad));
  EXPECT_FALSE(incremental.certifiesFree(5, reference.segments()[0])) << "nothing remembered for index 5";
  EXPECT_THROW(incremental.collisionIntervals(core::PiecewiseTrajectory({bad})), std::invalid_argument);
  EXPECT_THROW(checker.collisionIntervals(core::PiecewiseTrajectory({bad})), std::invalid_argument);
  // Another segment count: the first segment is compared with remembered segment 0, and the
  // intervals are still the checker's.
  const core::PiecewiseTrajectory one({reference.segments()[1]});
  expectSameIntervals(incremental.collisionIntervals(one), checker.collisionIntervals(one), "one segment");
}

// The refiner with the incremental check (default), with it seeded by the front-end, and marching
// every iterate: the same results, bit for bit.
TEST(IncrementalChecker, ProposedRefinerResultsAreIdenticalWithAndWithoutIt) {
  int compared = 0, succeeded = 0, collided_first = 0;
  for (const char* name : {"forest", "corridor"}) {
    const scenes::Scene scene = scenes::makeScene(name, 3);
    const auto world = scenes::buildWorld(scene);
    okr_test::FrontEndOptions fo;
    std::mt19937_64 rng(7);
    optimization::ProposedRefinerOptions marching, seeded;
    marching.incremental_check = false;
    seeded.remember_front_end = true;
    const optimization::ProposedRefiner incremental(world, fo.limits, fo.rho),
        with_seed(world, fo.limits, fo.rho, seeded), without(world, fo.limits, fo.rho, marching);
    for (int i = 0; i < 4; ++i) {
      const auto front = okr_test::makeFrontEnd(world, scene.start, scene.goal, rng, fo);
      if (!front) continue;
      const optimization::RefineResult b = without.refine(*front);
      for (const optimization::RefineResult& a : {incremental.refine(*front), with_seed.refine(*front)}) {
        EXPECT_EQ(a.success, b.success);
        EXPECT_EQ(a.status, b.status);
        EXPECT_EQ(a.iterations, b.iterations);
        EXPECT_EQ(a.enlargements, b.enlargements);
        EXPECT_EQ(a.attracting_points, b.attracting_points);
        ASSERT_EQ(a.trajectory.size(), b.trajectory.size());
        for (std::size_t k = 0; k < a.trajectory.size(); ++k) {
          EXPECT_EQ(a.trajectory.segments()[k].duration, b.trajectory.segments()[k].duration);
          EXPECT_EQ(a.trajectory.segments()[k].coeffs, b.trajectory.segments()[k].coeffs);
        }
      }
      ++compared;
      succeeded += b.success ? 1 : 0;
      collided_first += b.attracting_points > 0 ? 1 : 0;
    }
  }
  EXPECT_GE(compared, 6);
  EXPECT_GT(succeeded, 0);
  EXPECT_GT(collided_first, 0) << "some front-end should exercise the attracting points";
}
