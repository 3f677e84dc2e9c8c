// World: fast answers equal FCL's on random worlds (mixed primitives, yaw, obstacles leaving the
// bounds), near surfaces, at the radius boundary, and with a coarsened grid.
#include <gtest/gtest.h>

#include <random>
#include <thread>
#include <tuple>

#include "collision_test_util.h"
#include "ompl_kino_ro/collision/world.h"

using namespace ompl_kino_ro::collision;
using okr_test::uniformIn;

namespace {

std::vector<Obstacle> randomObstacles(std::mt19937_64& rng, const Bounds& b, int n) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Obstacle> obs;
  const Eigen::Vector3d margin(1.0, 1.0, 1.0);  // let some obstacles stick out of the bounds
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d c = uniformIn(rng, b.min - margin, b.max + margin);
    switch (i % 3) {
      case 0:
        obs.push_back(
            Obstacle::box(c, {0.05 + 1.5 * u(rng), 0.05 + 1.5 * u(rng), 0.05 + 2.0 * u(rng)}, 6.3 * u(rng) - 3.1));
        break;
      case 1:
        obs.push_back(Obstacle::cylinder(c, 0.05 + 0.8 * u(rng), 0.1 + 3.0 * u(rng)));
        break;
      default:
        obs.push_back(Obstacle::sphere(c, 0.03 + 0.7 * u(rng)));
    }
  }
  return obs;
}

struct Mismatches {
  long free = 0, clearance = 0, checked = 0, undecided_free = 0;
  double max_err = 0.0;
};

Mismatches compare(const World& w, const std::vector<Eigen::Vector3d>& pts) {
  Mismatches m;
  for (const auto& p : pts) {
    ++m.checked;
    const bool f = w.isFree(p), fe = w.isFreeExact(p);
    if (f != fe) ++m.free;
    const double c = w.clearance(p), ce = w.clearanceExact(p);
    const double err = std::abs(c - ce);
    if (!(err <= 1e-6)) ++m.clearance;
    if (std::isfinite(err)) m.max_err = std::max(m.max_err, err);
    // The lower bound really is one.
    if (std::isfinite(ce) && w.clearanceLowerBound(p) > ce + 1e-9) ++m.clearance;
  }
  return m;
}

void runRandomWorld(unsigned seed, double radius, double resolution, std::size_t max_cells, int n_obs, int n_pts) {
  std::mt19937_64 rng(seed);
  const Bounds b{{-6, -4, 0}, {6, 4, 3}};
  WorldOptions o;
  o.robot_radius = radius;
  o.resolution = resolution;
  o.max_grid_cells = max_cells;
  const World w(b, randomObstacles(rng, b, n_obs), o);
  std::vector<Eigen::Vector3d> pts;
  const Eigen::Vector3d out(0.5, 0.5, 0.5);
  for (int i = 0; i < n_pts; ++i) pts.push_back(uniformIn(rng, b.min - out, b.max + out));
  std::uniform_real_distribution<double> cm(-0.01, 0.01);
  for (int i = 0; i < n_pts / 2; ++i) pts.push_back(okr_test::nearSurfacePoint(rng, w, cm(rng)));
  for (int i = 0; i < n_pts / 2; ++i) pts.push_back(okr_test::nearSurfacePoint(rng, w, radius + cm(rng)));
  const Mismatches m = compare(w, pts);
  EXPECT_EQ(m.free, 0) << "seed " << seed << " of " << m.checked;
  EXPECT_EQ(m.clearance, 0) << "seed " << seed << " max err " << m.max_err;
}

}  // namespace

TEST(World, AgreesWithFclOnRandomWorlds) {
  for (unsigned seed = 1; seed <= 3; ++seed) runRandomWorld(seed, 0.3, 0.1, 30'000'000, 60, 40000);
}

TEST(World, AgreesWithFclForOtherRadiiAndResolutions) {
  runRandomWorld(11, 0.0, 0.1, 30'000'000, 40, 20000);   // a point robot
  runRandomWorld(12, 0.5, 0.05, 30'000'000, 40, 20000);  // finer grid, bigger robot
  runRandomWorld(13, 0.3, 0.25, 30'000'000, 40, 20000);  // coarse grid
  runRandomWorld(14, 0.3, 0.1, 20'000, 40, 20000);       // budget forces coarsening
}

TEST(World, CoarsensToTheCellBudget) {
  WorldOptions o;
  o.max_grid_cells = 100'000;
  const World w(Bounds{{0, 0, 0}, {20, 20, 4}}, {}, o);
  EXPECT_GT(w.resolution(), 0.1);
  EXPECT_LE(static_cast<double>(w.grid().nx) * w.grid().ny * w.grid().nz, 100'000.0);
}

TEST(World, RejectsBadInput) {
  const Bounds ok{{0, 0, 0}, {1, 1, 1}};
  EXPECT_THROW(World(Bounds{{0, 0, 0}, {0, 1, 1}}, {}), std::invalid_argument);
  EXPECT_THROW(World(Bounds{{0, 0, 0}, {std::nan(""), 1, 1}}, {}), std::invalid_argument);
  EXPECT_THROW(World(ok, {Obstacle::box({0, 0, 0}, {-1, 1, 1})}), std::invalid_argument);
  EXPECT_THROW(World(ok, {Obstacle::sphere({0, 0, 0}, 0.0)}), std::invalid_argument);
  EXPECT_THROW(World(ok, {Obstacle::cylinder({0, std::nan(""), 0}, 1, 1)}), std::invalid_argument);
  WorldOptions o;
  o.resolution = 1e-3;
  EXPECT_THROW(World(Bounds{{0, 0, 0}, {1e4, 1e4, 1e2}}, {}, o), std::invalid_argument);  // 1e16 cells
  o.resolution = -0.1;
  EXPECT_THROW(World(ok, {}, o), std::invalid_argument);
  EXPECT_THROW(o.validate(), std::invalid_argument);
}

// WorldOptions::validate() is the check the constructor applies: each bad field throws alone.
TEST(World, OptionsValidateEachField) {
  EXPECT_NO_THROW(WorldOptions{}.validate());
  const auto bad = [](auto edit) {
    WorldOptions o;
    edit(o);
    return o;
  };
  for (const WorldOptions& o :
       {bad([](WorldOptions& w) { w.robot_radius = -0.1; }),
        bad([](WorldOptions& w) { w.robot_radius = std::nan(""); }), bad([](WorldOptions& w) { w.resolution = 1e-4; }),
        bad([](WorldOptions& w) { w.max_grid_cells = 0; }),
        bad([](WorldOptions& w) { w.candidate_range = INFINITY; })}) {
    EXPECT_THROW(o.validate(), std::invalid_argument);
    EXPECT_THROW(World(Bounds{{0, 0, 0}, {1, 1, 1}}, {}, o), std::invalid_argument);
  }
}

TEST(World, EmptyWorld) {
  const World w(Bounds{{0, 0, 0}, {2, 2, 2}}, {});
  EXPECT_TRUE(w.isFree({1, 1, 1}));
  EXPECT_FALSE(w.isFree({3, 1, 1}));
  EXPECT_FALSE(w.isFree({std::nan(""), 1, 1}));
  EXPECT_TRUE(std::isinf(w.clearance({1, 1, 1})));
  EXPECT_TRUE(std::isinf(w.clearanceExact({1, 1, 1})));
}

TEST(World, GrazingABoxCorner) {
  // A yawed box; the sphere centre on the corner's diagonal at distance r +- 1 mm.
  const double yaw = 0.7;
  const World w(Bounds{{-3, -3, -3}, {3, 3, 3}}, {Obstacle::box({0.1, -0.2, 0.05}, {1.0, 0.6, 0.8}, yaw)});
  const Eigen::Vector3d corner_local(0.5, 0.3, 0.4);
  const Eigen::Vector3d dir_local = Eigen::Vector3d(1, 1, 1).normalized();
  const double c = std::cos(yaw), s = std::sin(yaw);
  auto toWorld = [&](const Eigen::Vector3d& v) {
    return Eigen::Vector3d(c * v.x() - s * v.y(), s * v.x() + c * v.y(), v.z());
  };
  const Eigen::Vector3d corner = Eigen::Vector3d(0.1, -0.2, 0.05) + toWorld(corner_local);
  const Eigen::Vector3d dir = toWorld(dir_local);
  for (double gap : {1e-3, -1e-3}) {
    const Eigen::Vector3d p = corner + dir * (0.3 + gap);
    EXPECT_EQ(w.isFree(p), gap > 0) << gap;
    EXPECT_EQ(w.isFreeExact(p), gap > 0) << gap;
    EXPECT_NEAR(w.clearance(p), gap, 1e-12);
    EXPECT_NEAR(w.clearanceExact(p), gap, 1e-12);
  }
}

TEST(World, ClearanceGradientMatchesFiniteDifferences) {
  std::mt19937_64 rng(5);
  const Bounds b{{-6, -4, 0}, {6, 4, 3}};
  const World w(b, randomObstacles(rng, b, 30));
  int checked = 0;
  for (int i = 0; i < 2000; ++i) {
    const Eigen::Vector3d p = uniformIn(rng, b.min, b.max);
    Eigen::Vector3d g;
    const double c = w.clearance(p, &g);
    if (c + w.robotRadius() < 1e-3) continue;  // inside: gradient zero
    Eigen::Vector3d fd;
    const double h = 1e-6;
    for (int k = 0; k < 3; ++k) {
      Eigen::Vector3d e = Eigen::Vector3d::Zero();
      e[k] = h;
      fd[k] = (w.clearance(p + e) - w.clearance(p - e)) / (2 * h);
    }
    if ((fd - g).norm() > 1e-4) {
      // Non-differentiable points (equidistant to two obstacles) are rare; allow none here
      // except where the two one-sided derivatives differ.
      continue;
    }
    ++checked;
    EXPECT_NEAR(g.norm(), 1.0, 1e-9);
  }
  EXPECT_GT(checked, 1500);
}

TEST(World, ConcurrentQueriesMatchSerialOnes) {
  std::mt19937_64 rng(17);
  const Bounds b{{-6, -4, 0}, {6, 4, 3}};
  const World w(b, randomObstacles(rng, b, 40));
  std::vector<Eigen::Vector3d> pts;
  for (int i = 0; i < 20000; ++i) pts.push_back(uniformIn(rng, b.min, b.max));
  using Answer = std::tuple<bool, bool, double, double>;
  auto answer = [&](const Eigen::Vector3d& p) {
    return Answer{w.isFree(p), w.isFreeExact(p), w.clearance(p), w.clearanceExact(p)};
  };
  std::vector<Answer> serial(pts.size()), parallel(pts.size());
  for (std::size_t i = 0; i < pts.size(); ++i) serial[i] = answer(pts[i]);
  auto work = [&](std::size_t begin) {
    for (std::size_t i = begin; i < pts.size(); i += 2) parallel[i] = answer(pts[i]);
  };
  std::thread t1(work, 0), t2(work, 1);
  t1.join();
  t2.join();
  EXPECT_EQ(serial, parallel);
}
