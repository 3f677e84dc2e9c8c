// detail::HalfSpaceCertificate and TrajectoryCheckOptions::exit_step_m: a segment the certificate
// vouches for is free by the independent oracle (tests/oracle), in random worlds, along a box face
// at millimetres and across a sub-millimetre plate; its parts' bounds hold for curves moved by less;
// it agrees with the marching check; and a coarse exit step never changes whether a trajectory is
// free.
#include "collision/half_space_certificate.h"

#include <gtest/gtest.h>

#include <random>

#include "../oracle/from_library.h"
#include "../oracle/oracle.h"
#include "../oracle/random_world.h"
#include "../support/hermite_segment.h"
#include "collision/bernstein_bounds.h"
#include "ompl_kino_ro/collision/incremental_checker.h"
#include "ompl_kino_ro/collision/trajectory_checker.h"

using namespace ompl_kino_ro;
using collision::detail::HalfSpaceCertificate;

namespace {

constexpr double kLoose = 1e5;  // limits no collision verdict can fail on

bool oracleCollisionFree(const oracle::Scene& scene, const core::PolySegment& s) {
  return oracle::check(scene, oracle::fromLibrary(core::PiecewiseTrajectory({s})), {kLoose, kLoose, kLoose}, {}, {})
      .collision_free;
}

// A quintic between two random points of the random world's bounds, with random end velocities.
core::PolySegment randomSegment(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> px(1.0, 19.0), py(-4.0, 4.0), pz(0.5, 2.5), u(-1.0, 1.0), dur(0.3, 2.0);
  const Eigen::Vector3d a(px(rng), py(rng), pz(rng));
  Eigen::Vector3d b = a + Eigen::Vector3d(u(rng), u(rng), 0.3 * u(rng)) * 3.0;
  b = b.cwiseMax(Eigen::Vector3d(0.5, -4.5, 0.3)).cwiseMin(Eigen::Vector3d(19.5, 4.5, 2.7));
  const Eigen::Vector3d va = Eigen::Vector3d(u(rng), u(rng), u(rng)), vb = Eigen::Vector3d(u(rng), u(rng), u(rng));
  return okr_test::hermiteSegment(a, va, b, vb, dur(rng));
}

// `s` moved by at most `shift_m` at every τ (a random constant offset of that length).
core::PolySegment shifted(const core::PolySegment& s, const Eigen::Vector3d& offset) {
  core::PolySegment out = s;
  out.coeffs.col(0) += offset;
  return out;
}

core::PolySegment level(double z, double x0 = 6.0, double x1 = 14.0, double T = 2.0) {
  core::PolySegment s;
  s.duration = T;
  s.coeffs.setZero();
  s.coeffs(0, 0) = x0;
  s.coeffs(0, 1) = (x1 - x0) / T;
  s.coeffs(1, 0) = 0.0;
  s.coeffs(2, 0) = z;
  return s;
}

}  // namespace

// Random segments in random worlds (plates, yawed boxes, cylinders, spheres; r = 0.3 and a point
// robot): every certified segment is free by the oracle, so is every curve moved by less than the
// smallest bound of a part, and the certificate vouches for most of the free segments.
TEST(HalfSpaceCertificate, CertifiedSegmentsAndTheirBoundsAreFreeByTheOracle) {
  const oracle::RandomWorld worlds[] = {oracle::randomWorld(51, 0.3, 30), oracle::randomWorld(52, 0.0, 60)};
  std::mt19937_64 rng(53);
  int segments = 0, free = 0, certified = 0, shifted_checked = 0;
  std::vector<collision::ObstacleHalfSpace> scratch;
  std::vector<HalfSpaceCertificate::Part> parts;
  for (const oracle::RandomWorld& rw : worlds) {
    const collision::TrajectoryChecker checker(rw.world);
    HalfSpaceCertificate certificate(*rw.world, scratch);
    for (int i = 0; i < 150; ++i) {
      const core::PolySegment s = randomSegment(rng);
      ++segments;
      const bool oracle_free = oracleCollisionFree(rw.scene, s);
      free += oracle_free ? 1 : 0;
      if (!certificate.certifiesFree(s, &parts)) continue;
      ++certified;
      EXPECT_TRUE(oracle_free) << "certified but not free: world " << &rw - worlds << ", segment " << i;
      if (collision::detail::hullInsideBounds(s, rw.world->bounds())) {
        EXPECT_TRUE(checker.isFree(s)) << "the marching check disagrees: segment " << i;
      }
      ASSERT_FALSE(parts.empty());
      double covered = 0.0, least = std::numeric_limits<double>::infinity();
      for (const auto& p : parts) {
        EXPECT_GT(p.bound, 0.0);
        covered += p.tau_b - p.tau_a;
        least = std::min(least, p.bound);
      }
      EXPECT_NEAR(covered, 1.0, 1e-12) << "the parts cover [0, 1]";
      // A curve moved by 0.99 of the least bound in a random direction stays free.
      std::uniform_real_distribution<double> u(-1.0, 1.0);
      const Eigen::Vector3d dir = Eigen::Vector3d(u(rng), u(rng), u(rng)).normalized();
      EXPECT_TRUE(oracleCollisionFree(rw.scene, shifted(s, 0.99 * least * dir))) << "segment " << i;
      ++shifted_checked;
    }
  }
  std::cout << "[ half-space ] " << segments << " segments, " << free << " free by the oracle, " << certified
            << " certified\n";
  EXPECT_GT(certified, free / 2) << "the certificate should vouch for most free segments";
  EXPECT_GT(shifted_checked, 0);
}

// A robot (r = 0.3) along a box's top face: 4 cm, 1 mm and 0.1 mm of clearance are certified (where
// a march steps by the clearance); touching the face or cutting 1e-6 m into it never is; a fast
// pass through a 0.5 mm plate (tunnelling between samples) is never certified either.
TEST(HalfSpaceCertificate, GrazingTouchingAndTunnellingCases) {
  const collision::Bounds bounds{{0, -5, 0}, {20, 5, 3}};
  const Eigen::Vector3d center(10, 0, 0.5), size(4, 4, 1);
  const Eigen::Vector3d plate_center(17, 0, 1.5), plate_size(0.5e-3, 9, 2.8);
  collision::WorldOptions wo;
  wo.robot_radius = 0.3;
  const collision::World world(
      bounds, {collision::Obstacle::box(center, size), collision::Obstacle::box(plate_center, plate_size)}, wo);
  oracle::Scene scene;
  scene.bounds_min = {0, -5, 0};
  scene.bounds_max = {20, 5, 3};
  scene.robot_radius = 0.3;
  scene.boxes.push_back({oracle::fromLibrary(center), oracle::fromLibrary(Eigen::Vector3d(size / 2)), 0.0});
  scene.boxes.push_back({oracle::fromLibrary(plate_center), oracle::fromLibrary(Eigen::Vector3d(plate_size / 2)), 0.0});
  std::vector<collision::ObstacleHalfSpace> scratch;
  HalfSpaceCertificate certificate(world, scratch);
  const double z_touch = 1.0 + 0.3;
  for (const double gap : {0.04, 1e-3, 1e-4}) {
    EXPECT_TRUE(oracleCollisionFree(scene, level(z_touch + gap)));
    EXPECT_TRUE(certificate.certifiesFree(level(z_touch + gap))) << "gap " << gap;
  }
  for (const double gap : {0.0, -1e-6, -0.1}) {
    EXPECT_FALSE(oracleCollisionFree(scene, level(z_touch + gap)));
    EXPECT_FALSE(certificate.certifiesFree(level(z_touch + gap))) << "gap " << gap;
  }
  // Across the plate at 100 m/s in 0.05 s (5 m): the plate is thinner than any step.
  const core::PolySegment through = level(2.0, 14.5, 19.5, 0.05);
  EXPECT_FALSE(oracleCollisionFree(scene, through));
  EXPECT_FALSE(certificate.certifiesFree(through));
  const core::PolySegment before = level(2.0, 14.5, 16.6, 0.05);  // stops 0.4 m before it
  EXPECT_TRUE(oracleCollisionFree(scene, before));
  EXPECT_TRUE(certificate.certifiesFree(before));
  core::PolySegment bad = before;
  bad.coeffs(1, 2) = std::nan("");
  EXPECT_FALSE(certificate.certifiesFree(bad));
}

// The incremental check with the half-space certificate gives the marching check's intervals
// exactly (random worlds, random chains, perturbed repeatedly as a refiner's iterates would be).
TEST(HalfSpaceCertificate, IncrementalCheckWithItKeepsTheCheckersIntervals) {
  const oracle::RandomWorld rw = oracle::randomWorld(61, 0.3, 40);
  const collision::TrajectoryChecker checker(rw.world);
  std::mt19937_64 rng(62);
  long half_space = 0;
  for (int trial = 0; trial < 20; ++trial) {
    std::vector<core::PolySegment> segs;
    for (int k = 0; k < 4; ++k) segs.push_back(randomSegment(rng));
    collision::IncrementalChecker incremental(checker, true);
    std::normal_distribution<double> n(0.0, 1.0);
    for (const double amplitude : {0.0, 1e-3, 0.02, 0.2}) {
      for (auto& s : segs) s = shifted(s, amplitude * Eigen::Vector3d(n(rng), n(rng), n(rng)));
      const core::PiecewiseTrajectory t(segs);
      const auto a = incremental.collisionIntervals(t), b = checker.collisionIntervals(t);
      ASSERT_EQ(a.size(), b.size()) << "trial " << trial;
      for (std::size_t i = 0; i < a.size(); ++i) {
        EXPECT_EQ(a[i].t_entry, b[i].t_entry);
        EXPECT_EQ(a[i].t_exit, b[i].t_exit);
        EXPECT_EQ(a[i].p_entry, b[i].p_entry);
        EXPECT_EQ(a[i].out_of_bounds, b[i].out_of_bounds);
      }
    }
    half_space += incremental.counts().half_space_certified_segments;
  }
  EXPECT_GT(half_space, 0) << "the half-space certificate should be exercised";
}

// A coarse exit step: the same free verdicts, and the first interval has the same entry (the same
// march up to it) and an exit no earlier (to the time tolerance).
TEST(TrajectoryCheckExitStep, FreeVerdictsAreUnchangedAndIntervalsOnlyGrow) {
  const oracle::RandomWorld rw = oracle::randomWorld(71, 0.3, 40);
  collision::TrajectoryCheckOptions coarse;
  coarse.exit_step_m = 0.01;
  const collision::TrajectoryChecker fine_checker(rw.world), coarse_checker(rw.world, coarse);
  std::mt19937_64 rng(72);
  int colliding = 0;
  for (int i = 0; i < 200; ++i) {
    const core::PiecewiseTrajectory t({randomSegment(rng), randomSegment(rng)});
    const auto f = fine_checker.collisionIntervals(t), c = coarse_checker.collisionIntervals(t);
    EXPECT_EQ(f.empty(), c.empty()) << "trajectory " << i;
    colliding += f.empty() ? 0 : 1;
    if (f.empty() || c.empty()) continue;
    EXPECT_EQ(f[0].t_entry, c[0].t_entry) << "trajectory " << i;
    // Both exits are bracketed to time_tolerance_s: the coarse one is no earlier beyond that.
    EXPECT_GE(c[0].t_exit, f[0].t_exit - fine_checker.options().time_tolerance_s) << "trajectory " << i;
  }
  EXPECT_GT(colliding, 20);
  collision::TrajectoryCheckOptions bad;
  bad.exit_step_m = -1.0;
  EXPECT_THROW(collision::TrajectoryChecker(rw.world, bad), std::invalid_argument);
}
