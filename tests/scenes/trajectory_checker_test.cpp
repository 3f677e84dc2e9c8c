// TrajectoryChecker: no tunnelling through thin walls, grazing contacts, collision intervals
// against brute-force sampling, bounds, merging across segments, min clearance.
#include "ompl_kino_ro/collision/trajectory_checker.h"

#include <gtest/gtest.h>

#include <random>

#include "../collision/collision_test_util.h"
#include "ompl_kino_ro/scenes/scene_generators.h"

using namespace ompl_kino_ro;
using namespace ompl_kino_ro::collision;
using namespace ompl_kino_ro::scenes;
using okr_test::lineSegment;
using okr_test::quinticSegment;
using okr_test::uniformIn;

namespace {

std::shared_ptr<World> makeWorld(const Bounds& b, std::vector<Obstacle> obs) {
  return std::make_shared<World>(b, std::move(obs));
}

// Intervals by sampling every dt with the FCL ground truth (entry = first colliding sample,
// exit = first free sample).
struct Sampled {
  double entry, exit;
};
std::vector<Sampled> bruteForceIntervals(const World& w, const core::PolySegment& s, double dt) {
  std::vector<Sampled> out;
  bool inside = false;
  const long n = static_cast<long>(std::ceil(s.duration / dt));
  for (long i = 0; i <= n; ++i) {
    const double t = std::min(s.duration, i * dt);
    const bool free = w.isFreeExact(s.position(t));
    if (!free && !inside) out.push_back({t, s.duration});
    if (free && inside) out.back().exit = t;
    inside = !free;
  }
  return out;
}

}  // namespace

TEST(TrajectoryChecker, ThinWallAtSevenMetresPerSecondIsAlwaysDetected) {
  // A 0.1 m wall; straight lines at 7 m/s cross it at random angles and offsets. A fixed-dt
  // sampler at 0.02 s (14 cm) would miss some; the certified marcher must catch all, and its
  // first-contact time must match the analytic one.
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const Bounds b{{-10, -10, -3}, {10, 10, 3}};
  int tested = 0;
  for (int trial = 0; trial < 20; ++trial) {
    const double yaw = 6.28 * u(rng);
    const Eigen::Vector3d n(std::cos(yaw), std::sin(yaw), 0.0);  // wall normal
    const Eigen::Vector3d center = uniformIn(rng, {-1.5, -1.5, -1}, {1.5, 1.5, 1});
    auto w = makeWorld(b, {Obstacle::box(center, {0.1, 30.0, 20.0}, yaw)});
    TrajectoryChecker checker(w);
    for (int k = 0; k < 100; ++k) {
      // Direction within 60 degrees of the normal, speed 7 m/s, start 3-6 m before the wall.
      const double ang = (u(rng) - 0.5) * 2.0 * 1.047, elev = (u(rng) - 0.5) * 0.3;
      const Eigen::Vector3d tangent(-n.y(), n.x(), 0.0);
      const Eigen::Vector3d dir = (std::cos(ang) * std::cos(elev) * n + std::sin(ang) * std::cos(elev) * tangent +
                                   std::sin(elev) * Eigen::Vector3d::UnitZ())
                                      .normalized();
      const double start_dist = 2.0 + 2.0 * u(rng);
      const Eigen::Vector3d p0 =
          center - n * start_dist + tangent * (u(rng) - 0.5) + Eigen::Vector3d(0, 0, u(rng) - 0.5);
      const auto seg = lineSegment(p0, 7.0 * dir, 2.0);
      // Contact when the distance to the near face (0.05 from the centre plane) reaches r.
      const double t_contact = (start_dist - 0.05 - 0.3) / (7.0 * dir.dot(n));
      const auto hit = checker.firstCollision(seg);
      ASSERT_TRUE(hit.has_value()) << trial << " " << k;
      EXPECT_NEAR(*hit, t_contact, 2e-3);
      EXPECT_FALSE(checker.isFree(seg));
      ++tested;
    }
  }
  EXPECT_EQ(tested, 2000);
}

TEST(TrajectoryChecker, ThinWallCrossedByAQuinticIsDetected) {
  std::mt19937_64 rng(4);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const Bounds b{{-7, -7, -2}, {7, 7, 2}};
  auto w = makeWorld(b, {Obstacle::box({0, 0, 0}, {0.1, 30, 10}, 0.0)});
  TrajectoryChecker checker(w);
  for (int i = 0; i < 500; ++i) {
    const Eigen::Vector3d p0(-4 - u(rng), 3 * u(rng), u(rng)), p1(4 + u(rng), 3 * u(rng), u(rng));
    const auto seg = quinticSegment(p0, {7 + u(rng), u(rng), 0}, Eigen::Vector3d::Zero(), p1, {7 + u(rng), 0, u(rng)},
                                    Eigen::Vector3d::Zero(), 1.0 + 0.3 * u(rng));
    const auto hit = checker.firstCollision(seg);
    ASSERT_TRUE(hit.has_value());
    EXPECT_FALSE(w->isFreeExact(seg.position(*hit)));
  }
}

TEST(TrajectoryChecker, GrazingABoxCornerByOneMillimetre) {
  // Straight line passing a yawed box's vertical edge at distance r +- 1 mm.
  const double yaw = 0.4;
  const Eigen::Vector3d c(0, 0, 0);
  auto w = makeWorld(Bounds{{-5, -5, -5}, {5, 5, 5}}, {Obstacle::box(c, {1.0, 1.0, 1.0}, yaw)});
  TrajectoryChecker checker(w);
  // Corner (0.5, 0.5, 0.5) in the box frame; pass diagonally above it, perpendicular to the
  // corner direction, so the closest approach is exactly at the corner.
  const Eigen::Vector3d corner_l(0.5, 0.5, 0.5), dir_l = Eigen::Vector3d(1, 1, 1).normalized();
  const Eigen::Vector3d travel_l = Eigen::Vector3d(1, -1, 0).normalized();
  auto rot = [&](const Eigen::Vector3d& v) {
    return Eigen::Vector3d(std::cos(yaw) * v.x() - std::sin(yaw) * v.y(), std::sin(yaw) * v.x() + std::cos(yaw) * v.y(),
                           v.z());
  };
  for (double gap : {1e-3, -1e-3}) {
    const Eigen::Vector3d closest = c + rot(corner_l) + rot(dir_l) * (0.3 + gap);
    const Eigen::Vector3d v = rot(travel_l) * 5.0;
    const auto seg = lineSegment(closest - v * 0.7, v, 1.4);
    EXPECT_EQ(checker.isFree(seg), gap > 0) << gap;
    TrajectoryCheckOptions exact;
    exact.exact_only = true;
    EXPECT_EQ(TrajectoryChecker(w, exact).isFree(seg), gap > 0) << gap;
    EXPECT_NEAR(checker.minClearance(seg), gap, 1.1e-3);
  }
}

TEST(TrajectoryChecker, IntervalsMatchBruteForceSampling) {
  std::mt19937_64 rng(8);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const Bounds b{{-8, -8, 0}, {8, 8, 3}};
  std::vector<Obstacle> obs;
  for (int i = 0; i < 40; ++i) {
    const Eigen::Vector3d c = uniformIn(rng, b.min, b.max);
    if (i % 3 == 0) obs.push_back(Obstacle::box(c, {0.1 + u(rng), 0.1 + u(rng), 0.2 + 2 * u(rng)}, 3 * u(rng)));
    if (i % 3 == 1) obs.push_back(Obstacle::cylinder(c, 0.1 + 0.4 * u(rng), 3 * u(rng) + 0.1));
    if (i % 3 == 2) obs.push_back(Obstacle::sphere(c, 0.05 + 0.4 * u(rng)));
  }
  auto w = makeWorld(b, obs);
  TrajectoryCheckOptions o;
  o.time_tolerance_s = 1e-4;
  TrajectoryChecker checker(w, o);
  const double dt = 1e-4;
  int compared = 0, with_collision = 0;
  for (int i = 0; i < 60; ++i) {
    const Eigen::Vector3d lo = b.min + Eigen::Vector3d(0.5, 0.5, 0.4), hi = b.max - Eigen::Vector3d(0.5, 0.5, 0.4);
    const Eigen::Vector3d p0 = uniformIn(rng, lo, hi), p1 = uniformIn(rng, lo, hi);
    const Eigen::Vector3d v0 = uniformIn(rng, {-3, -3, -1}, {3, 3, 1}), v1 = uniformIn(rng, {-3, -3, -1}, {3, 3, 1});
    const auto seg =
        quinticSegment(p0, v0, Eigen::Vector3d::Zero(), p1, v1, Eigen::Vector3d::Zero(), 2.0 + 2.0 * u(rng));
    const auto got = checker.collisionIntervals(seg);
    const auto want = bruteForceIntervals(*w, seg, dt);
    // Intervals shorter than the sampling step may be seen by one side only.
    std::vector<CollisionInterval> g;
    for (const auto& c : got)
      if (c.t_exit - c.t_entry > 3 * dt || !c.exits) g.push_back(c);
    std::vector<Sampled> s;
    for (const auto& c : want)
      if (c.exit - c.entry > 3 * dt || c.exit >= seg.duration) s.push_back(c);
    ASSERT_EQ(g.size(), s.size()) << "segment " << i;
    for (std::size_t k = 0; k < g.size(); ++k) {
      EXPECT_NEAR(g[k].t_entry, s[k].entry, o.time_tolerance_s + dt + 1e-9);
      EXPECT_NEAR(g[k].t_exit, s[k].exit, o.time_tolerance_s + dt + 1e-9);
      EXPECT_TRUE(w->isFreeExact(g[k].p_entry) || g[k].t_entry == 0.0);
      if (g[k].exits) {
        EXPECT_TRUE(w->isFreeExact(g[k].p_exit))
            << g[k].t_exit << " " << seg.duration << " " << g[k].out_of_bounds << " " << g[k].p_exit.transpose()
            << " clr " << w->clearanceExact(g[k].p_exit);
      }
      ++compared;
    }
    EXPECT_EQ(checker.isFree(seg), got.empty()) << "segment " << i;  // covering vs time-ordered march
    if (!got.empty()) {
      ++with_collision;
      const auto first = checker.firstCollision(seg);
      ASSERT_TRUE(first.has_value());
      EXPECT_NEAR(*first, got.front().t_entry, 1e-12);
    } else {
      EXPECT_TRUE(checker.isFree(seg));
    }
  }
  EXPECT_GT(with_collision, 20);
  EXPECT_GT(compared, 30);
}

TEST(TrajectoryChecker, LeavingTheBoundsIsAnExactInterval) {
  auto w = makeWorld(Bounds{{0, 0, 0}, {10, 10, 3}}, {});
  TrajectoryChecker checker(w);
  // x(t) = 9 + 2t - t^2 ... leaves x <= 10 at t = 1 and re-enters at... x = 10 at t = 1 (double root)?
  // Use x(t) = 8 + 3 t - t^2: x = 10 at t = 1 and t = 2.
  core::PolySegment s;
  s.duration = 3.0;
  s.coeffs(0, 0) = 8;
  s.coeffs(0, 1) = 3;
  s.coeffs(0, 2) = -1;
  s.coeffs(1, 0) = 5;
  s.coeffs(2, 0) = 1;
  const auto iv = checker.collisionIntervals(s);
  ASSERT_EQ(iv.size(), 1u);
  EXPECT_TRUE(iv[0].out_of_bounds);
  EXPECT_NEAR(iv[0].t_entry, 1.0, 1e-12);
  EXPECT_NEAR(iv[0].t_exit, 2.0, 1e-12);
  EXPECT_TRUE(iv[0].exits);
  ASSERT_TRUE(checker.firstCollision(s).has_value());
  EXPECT_NEAR(*checker.firstCollision(s), 1.0, 1e-12);
  // Starting outside: collides at 0.
  s.coeffs(0, 0) = -1;
  s.coeffs(0, 1) = 1;
  s.coeffs(0, 2) = 0;
  EXPECT_EQ(*checker.firstCollision(s), 0.0);
  const auto iv2 = checker.collisionIntervals(s);
  ASSERT_EQ(iv2.size(), 1u);
  EXPECT_NEAR(iv2[0].t_exit, 1.0, 1e-12);
}

TEST(TrajectoryChecker, IntervalsMergeAcrossSegmentsAndReportEndsInside) {
  auto w = makeWorld(Bounds{{-5, -3, -3}, {5, 3, 3}}, {Obstacle::box({0, 0, 0}, {2, 2, 2})});
  TrajectoryChecker checker(w);
  // Two segments along x at 1 m/s from -4: the box (+ r) spans x in [-1.3, 1.3].
  core::PiecewiseTrajectory t({lineSegment({-4, 0, 0}, {1, 0, 0}, 3.5), lineSegment({-0.5, 0, 0}, {1, 0, 0}, 3.5)});
  const auto iv = checker.collisionIntervals(t);
  ASSERT_EQ(iv.size(), 1u);
  EXPECT_NEAR(iv[0].t_entry, 2.7, 2e-3);
  EXPECT_NEAR(iv[0].t_exit, 5.3, 2e-3);
  EXPECT_TRUE(iv[0].exits);
  EXPECT_FALSE(iv[0].out_of_bounds);
  // Ending inside the box.
  core::PiecewiseTrajectory t2({lineSegment({-4, 0, 0}, {1, 0, 0}, 4.0)});
  const auto iv2 = checker.collisionIntervals(t2);
  ASSERT_EQ(iv2.size(), 1u);
  EXPECT_FALSE(iv2[0].exits);
  EXPECT_DOUBLE_EQ(iv2[0].t_exit, 4.0);
  EXPECT_NEAR(*checker.firstCollision(t), 2.7, 2e-3);
}

TEST(TrajectoryChecker, MinClearanceMatchesDenseSampling) {
  std::mt19937_64 rng(21);
  const Bounds b{{-8, -8, 0}, {8, 8, 3}};
  std::vector<Obstacle> obs;
  for (int i = 0; i < 20; ++i) obs.push_back(Obstacle::cylinder(uniformIn(rng, b.min, b.max), 0.3, 3.0));
  auto w = makeWorld(b, obs);
  TrajectoryChecker checker(w);
  for (int i = 0; i < 20; ++i) {
    const auto seg =
        quinticSegment(uniformIn(rng, b.min, b.max), Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(),
                       uniformIn(rng, b.min, b.max), Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), 3.0);
    double sampled = std::numeric_limits<double>::infinity();
    double vmax = 0.0;
    for (double t = 0; t <= 3.0; t += 1e-4) {
      sampled = std::min(sampled, w->clearanceExact(seg.position(t)));
      vmax = std::max(vmax, seg.velocity(t).norm());
    }
    const double got = checker.minClearance(seg);
    EXPECT_LE(got, sampled + 1e-3 + 1e-12);           // at most min_step above the true minimum
    EXPECT_GE(got, sampled - vmax * 0.5e-4 - 1e-12);  // the true min is within half a sample
  }
}

TEST(TrajectoryChecker, RejectsInvalidSegments) {
  auto w = makeWorld(Bounds{{0, 0, 0}, {1, 1, 1}}, {});
  TrajectoryChecker checker(w);
  core::PolySegment s;
  s.duration = 1.0;
  s.coeffs(0, 3) = std::nan("");
  EXPECT_THROW(checker.isFree(s), std::invalid_argument);
  s.coeffs(0, 3) = 0.0;
  s.duration = -1.0;
  EXPECT_THROW(checker.isFree(s), std::invalid_argument);
  s.duration = 0.0;
  s.coeffs.col(0) = Eigen::Vector3d(0.5, 0.5, 0.5);
  EXPECT_TRUE(checker.isFree(s));  // a single free point
  EXPECT_THROW(TrajectoryChecker(nullptr), std::invalid_argument);
}

TEST(TrajectoryChecker, CoveringAndMarchingAgreeInTheForest) {
  // isFree (interval covering) against firstCollision (time-ordered march) on many edges of a
  // scene with thin ring chains, and against the FCL-only checker.
  const auto scene = ompl_kino_ro::scenes::makeScene("forest", 2);
  const auto w = buildWorld(scene);
  TrajectoryChecker fast(w);
  TrajectoryCheckOptions exact_options;
  exact_options.exact_only = true;
  TrajectoryChecker exact(w, exact_options);
  std::mt19937_64 rng(12);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  int colliding = 0;
  for (int i = 0; i < 400; ++i) {
    const Eigen::Vector3d lo(scene.bounds.min.x(), scene.bounds.min.y(), 0.5),
        hi(scene.bounds.max.x(), scene.bounds.max.y(), 3.0);
    const Eigen::Vector3d p0 = uniformIn(rng, lo, hi);
    const double ang = 6.283 * u(rng);
    const Eigen::Vector3d p1 =
        (p0 + (3 + 5 * u(rng)) * Eigen::Vector3d(std::cos(ang), std::sin(ang), 0)).cwiseMax(lo).cwiseMin(hi);
    const auto seg = quinticSegment(p0, uniformIn(rng, {-3, -3, 0}, {3, 3, 0}), Eigen::Vector3d::Zero(), p1,
                                    uniformIn(rng, {-3, -3, 0}, {3, 3, 0}), Eigen::Vector3d::Zero(), 2.0);
    const bool free = fast.isFree(seg);
    EXPECT_EQ(free, !fast.firstCollision(seg).has_value()) << i;
    EXPECT_EQ(free, exact.isFree(seg)) << i;
    colliding += !free;
  }
  EXPECT_GT(colliding, 50);
  EXPECT_LT(colliding, 350);
}
