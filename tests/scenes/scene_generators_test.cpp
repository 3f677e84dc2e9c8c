// Scene generators: reproducible, parameters recorded and overridable, start/goal free, the
// cave connected for the sphere, and the authors' counts and sizes (docs/reference.md §10.1).
#include "ompl_kino_ro/scenes/scene_generators.h"

#include <gtest/gtest.h>

#include <chrono>

#include "ompl_kino_ro/collision/trajectory_checker.h"

using namespace ompl_kino_ro::collision;
using namespace ompl_kino_ro::scenes;

namespace {

bool sameScene(const Scene& a, const Scene& b) {
  if (a.obstacles.size() != b.obstacles.size() || a.start != b.start || a.goal != b.goal) return false;
  for (std::size_t i = 0; i < a.obstacles.size(); ++i) {
    const auto &x = a.obstacles[i], &y = b.obstacles[i];
    if (x.type != y.type || x.center != y.center || x.size != y.size || x.yaw != y.yaw || x.radius != y.radius ||
        x.height != y.height)
      return false;
  }
  return true;
}

}  // namespace

TEST(SceneGenerators, ReproducibleAndSeedDependent) {
  for (const auto& type : sceneTypes()) {
    const Scene a = makeScene(type, 7), b = makeScene(type, 7), c = makeScene(type, 8);
    EXPECT_TRUE(sameScene(a, b)) << type;
    EXPECT_FALSE(sameScene(a, c)) << type;
    EXPECT_EQ(a.seed, 7u);
    EXPECT_EQ(a.generator, type);
    EXPECT_FALSE(a.obstacles.empty()) << type;
  }
}

TEST(SceneGenerators, StartAndGoalAreFreeInTheWorld) {
  for (const auto& type : sceneTypes())
    for (unsigned long seed : {1ul, 2ul, 3ul}) {
      const Scene s = makeScene(type, seed);
      const auto w = buildWorld(s);
      EXPECT_TRUE(w->isFreeExact(s.start)) << type << " " << seed;
      EXPECT_TRUE(w->isFreeExact(s.goal)) << type << " " << seed;
      EXPECT_GE(s.start.z(), 1.0);
      EXPECT_LE(s.start.z(), 1.5);
    }
}

TEST(SceneGenerators, ForestMatchesTheNotes) {
  const Scene s = makeScene("forest", 3);
  int boxes = 0, spheres = 0;
  for (const auto& o : s.obstacles) {
    if (o.type == Obstacle::Type::kBox) {
      ++boxes;
      EXPECT_NEAR(o.size.x(), o.size.y(), 1e-12);
      EXPECT_GE(o.size.x(), 0.4);
      EXPECT_LE(o.size.x(), 2.0);
      EXPECT_LE(std::abs(o.center.y()), 27.5);
    }
    if (o.type == Obstacle::Type::kSphere) ++spheres;
  }
  EXPECT_EQ(boxes, 70);
  EXPECT_EQ(s.parameters.at("derived.pillars_placed"), 70);
  EXPECT_GT(spheres, 60 * 40);  // 60 rings of sphere chains
  EXPECT_NEAR(s.bounds.size().x(), 18.0, 1e-12);
  EXPECT_NEAR(s.bounds.size().z(), 3.5, 1e-12);
  EXPECT_LE(std::abs(s.parameters.at("derived.start_goal_offset")), 1.0);
  EXPECT_NEAR(s.start.y(), -30.0, 1e-12);
  EXPECT_NEAR(s.goal.x() - s.start.x(), 10.0, 1e-12);
}

TEST(SceneGenerators, WallGapsHaveTheRequestedWidth) {
  const Scene s = makeScene("corridor", 5);
  ASSERT_EQ(s.obstacles.size(), 3u * 5u);
  for (int w = 0; w < 3; ++w) {
    for (int g = 0; g < 4; ++g) {
      const auto& a = s.obstacles[static_cast<std::size_t>(w * 5 + g)];
      const auto& b = s.obstacles[static_cast<std::size_t>(w * 5 + g + 1)];
      const double gap = (b.center.x() - 0.5 * b.size.x()) - (a.center.x() + 0.5 * a.size.x());
      EXPECT_NEAR(gap, 0.75, 1e-9);
      EXPECT_NEAR(a.size.y(), 2.5, 1e-12);
    }
  }
  const Scene box = makeScene("walls", 5);
  EXPECT_EQ(box.obstacles.size(), 2u * 21u);
  EXPECT_EQ(box.start, Eigen::Vector3d(12, -12, 1.2));
}

TEST(SceneGenerators, OverridesAreAppliedAndRecorded) {
  const Scene s = makeScene("forest", 1, {{"pillars", 10}, {"rings", 0}, {"start_goal.z", 1.5}});
  EXPECT_EQ(s.obstacles.size(), 10u);
  EXPECT_EQ(s.parameters.at("pillars"), 10);
  EXPECT_EQ(s.start.z(), 1.5);
  // A scene's own parameters regenerate it.
  EXPECT_TRUE(sameScene(makeScene("forest", 1, s.parameters), s));
  EXPECT_THROW(makeScene("forest", 1, {{"pilars", 3}}), std::invalid_argument);
  EXPECT_THROW(makeScene("forest", 1, {{"pillars", 2.5}}), std::invalid_argument);
  EXPECT_THROW(makeScene("forest", 1, {{"width", -3}}), std::invalid_argument);
  EXPECT_THROW(makeScene("corridor", 1, {{"gaps", 40}}), std::invalid_argument);  // gaps wider than the wall
  EXPECT_THROW(makeScene("mars", 1), std::invalid_argument);
  EXPECT_EQ(defaultParameters("walls").at("gaps"), 20);
}

TEST(SceneGenerators, CaveIsConnectedEvenWhenDense) {
  // A dense, small cave that needs carving: the guarantee must hold anyway.
  const Scene s = makeScene("cave", 4,
                            {{"fill", 0.45},
                             {"length", 20},
                             {"width", 8},
                             {"start_goal.start_y", -8},
                             {"start_goal.goal_y", 8},
                             {"start_goal.start_x", -1},
                             {"start_goal.goal_x", 1}});
  EXPECT_GE(s.parameters.at("derived.tunnels"), 1);
  const auto w = buildWorld(s);
  EXPECT_TRUE(w->isFreeExact(s.start));
  EXPECT_TRUE(w->isFreeExact(s.goal));
  // Flood fill over cell centres with a certified free ball of radius h/2 (via the exact world).
  const double h = 0.1;
  const Eigen::Vector3d lo = s.bounds.min;
  const long nx = std::lround(s.bounds.size().x() / h), ny = std::lround(s.bounds.size().y() / h),
             nz = std::lround(s.bounds.size().z() / h);
  auto at = [&](long i, long j, long k) { return i + nx * (j + ny * k); };
  std::vector<char> seen(static_cast<std::size_t>(nx * ny * nz), 0);
  auto freeCell = [&](long i, long j, long k) {
    return w->clearance(lo + h * Eigen::Vector3d(i + 0.5, j + 0.5, k + 0.5)) > 0.5 * h;
  };
  auto cell = [&](const Eigen::Vector3d& p) {
    const Eigen::Vector3d f = (p - lo) / h;
    return std::array<long, 3>{static_cast<long>(f.x()), static_cast<long>(f.y()), static_cast<long>(f.z())};
  };
  const auto a = cell(s.start), b = cell(s.goal);
  std::vector<std::array<long, 3>> stack{a};
  seen[static_cast<std::size_t>(at(a[0], a[1], a[2]))] = 1;
  bool reached = false;
  while (!stack.empty() && !reached) {
    const auto c = stack.back();
    stack.pop_back();
    reached = c == b;
    const long d[6][3] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
    for (const auto& e : d) {
      const long i = c[0] + e[0], j = c[1] + e[1], k = c[2] + e[2];
      if (i < 0 || j < 0 || k < 0 || i >= nx || j >= ny || k >= nz) continue;
      auto& v = seen[static_cast<std::size_t>(at(i, j, k))];
      if (v || !freeCell(i, j, k)) continue;
      v = 1;
      stack.push_back({i, j, k});
    }
  }
  EXPECT_TRUE(reached);
}

TEST(SceneGenerators, DefaultCaveFillFraction) {
  const Scene s = makeScene("cave", 2);
  const double total = 180.0 * 700.0 * 35.0;
  EXPECT_NEAR(s.parameters.at("derived.occupied_voxels") / total, 0.12, 0.002);
  EXPECT_GT(s.obstacles.size(), 1000u);
}

// floor_ceiling = 1: the robot sphere keeps its radius from z = 0 and z = height (slabs outside
// the bounds); without it only the centre must stay inside the bounds (the reference's rule).
TEST(SceneGenerators, FloorAndCeilingSlabsKeepTheSphereInsideTheHeight) {
  for (const std::string type : {"forest", "corridor", "walls"}) {
    const Scene open = makeScene(type, 2);
    const Scene closed = makeScene(type, 2, {{"floor_ceiling", 1}});
    ASSERT_EQ(closed.obstacles.size(), open.obstacles.size() + 2) << type;
    EXPECT_EQ(closed.parameters.at("floor_ceiling"), 1.0) << type;
    const auto w_open = buildWorld(open), w_closed = buildWorld(closed);
    const double r = closed.robot_radius, h = closed.bounds.max.z();
    // A column at the start's (x, y): with the slabs, free only for z in (r, h - r).
    const Eigen::Vector3d s = closed.start;
    for (const double z : {0.05, r - 0.01, h - r + 0.01, h - 0.05}) {
      EXPECT_FALSE(w_closed->isFreeExact({s.x(), s.y(), z})) << type << " z " << z;
      EXPECT_FALSE(w_closed->isFree({s.x(), s.y(), z})) << type << " z " << z;
    }
    EXPECT_TRUE(w_closed->isFree(s)) << type;
    EXPECT_NEAR(w_closed->clearance({s.x(), s.y(), r + 0.2}), std::min(0.2, w_open->clearance({s.x(), s.y(), r + 0.2})),
                1e-6)
        << type;
  }
  EXPECT_THROW(makeScene("forest", 1, {{"floor_ceiling", 2}}), std::invalid_argument);
  EXPECT_THROW(makeScene("cave", 1, {{"floor_ceiling", 1}}), std::invalid_argument);  // 3-D noise: not offered
}
