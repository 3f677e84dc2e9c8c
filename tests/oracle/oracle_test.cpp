// The test oracle against hand-computed cases: distances to a rotated box, a cylinder's side, rim
// and cap, a sphere; maxima of known polynomials; the scene parser; and check() on trajectories
// whose verdicts are known (free, colliding, too fast, discontinuous, off the goal, out of
// bounds, tunnelling through a thin plate between 1 cm samples).
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>

#include "oracle.h"

namespace {

constexpr double kPi = 3.14159265358979323846;

oracle::Vec3 rotateZ(const oracle::Vec3& v, double yaw) {
  return {std::cos(yaw) * v[0] - std::sin(yaw) * v[1], std::sin(yaw) * v[0] + std::cos(yaw) * v[1], v[2]};
}

oracle::Vec3 plus(const oracle::Vec3& a, const oracle::Vec3& b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }

// A straight segment p0 + v t.
oracle::Segment line(const oracle::Vec3& p0, const oracle::Vec3& v, double T) {
  oracle::Segment s;
  s.duration = T;
  for (std::size_t k = 0; k < 3; ++k) {
    s.coefficients[k][0] = p0[k];
    s.coefficients[k][1] = v[k];
  }
  return s;
}

std::string writeScene(const std::string& name, const std::string& json) {
  const std::string path = std::string(OKR_BINARY_DIR) + "/oracle_test_" + name + ".json";
  std::ofstream(path) << json;
  return path;
}

}  // namespace

TEST(OracleGeometry, RotatedBoxDistances) {
  const double yaw = kPi / 6;
  const oracle::Box b{{1, 2, 3}, {1, 2, 3}, yaw};  // size 2 x 4 x 6
  auto at = [&](const oracle::Vec3& local) { return plus(b.center, rotateZ(local, yaw)); };
  EXPECT_NEAR(oracle::signedDistance(b, at({1.5, 0, 0})), 0.5, 1e-12);         // off the +x face
  EXPECT_NEAR(oracle::signedDistance(b, at({0, -2.25, 1})), 0.25, 1e-12);      // off the -y face
  EXPECT_NEAR(oracle::signedDistance(b, at({4, 6, 0})), 5.0, 1e-12);           // off the vertical edge: 3-4-5
  EXPECT_NEAR(oracle::signedDistance(b, at({2, 3, 5})), std::sqrt(6), 1e-12);  // off the corner: 1, 1, 2
  EXPECT_NEAR(oracle::signedDistance(b, at({0.5, 0, 0})), -0.5, 1e-12);        // inside, nearest the +x face
  EXPECT_NEAR(oracle::signedDistance(b, b.center), -1.0, 1e-12);
  // The same world point without the rotation would be inside: the yaw is applied.
  EXPECT_GT(oracle::signedDistance(oracle::Box{{0, 0, 0}, {1, 1, 1}, kPi / 4}, {0.95, 0.95, 0}), 0.0);
}

TEST(OracleGeometry, CylinderSideRimAndCap) {
  const oracle::Cylinder c{{1, 1, 2}, 1.0, 2.0};                              // z in [1, 3]
  EXPECT_NEAR(oracle::signedDistance(c, {4, 1, 2}), 2.0, 1e-12);              // side
  EXPECT_NEAR(oracle::signedDistance(c, {1, 1, 6}), 3.0, 1e-12);              // cap
  EXPECT_NEAR(oracle::signedDistance(c, {1, 5, 7}), 5.0, 1e-12);              // rim: 3-4-5
  EXPECT_NEAR(oracle::signedDistance(c, {1.5, 1, 2}), -0.5, 1e-12);           // inside, near the side
  EXPECT_NEAR(oracle::signedDistance(c, {1, 1, 2.9}), -0.1, 1e-12);           // inside, near the cap
  EXPECT_NEAR(oracle::signedDistance(c, {1 + 0.6, 1 + 0.8, 1}), 0.0, 1e-12);  // on the bottom rim
}

TEST(OracleGeometry, SphereAndScene) {
  oracle::Scene s;
  s.robot_radius = 0.5;
  s.spheres.push_back({{1, 1, 1}, 2.0});
  s.boxes.push_back({{10, 0, 0}, {1, 1, 1}, 0.0});
  EXPECT_NEAR(oracle::signedDistance(s.spheres[0], {4, 5, 1}), 3.0, 1e-12);
  EXPECT_NEAR(oracle::robotClearance(s, {4, 5, 1}), 2.5, 1e-12);
  EXPECT_NEAR(oracle::robotClearance(s, {7, 0, 0}), 1.5, 1e-12);  // nearer the box
  EXPECT_EQ(oracle::signedDistance(oracle::Scene{}, {0, 0, 0}), std::numeric_limits<double>::infinity());
}

TEST(OraclePolynomial, MaximaOfKnownPolynomials) {
  using oracle::certifiedMax;
  EXPECT_NEAR(certifiedMax({0, 1, -1}, 0, 1), 0.25, 1e-15);     // t - t^2: interior maximum at 1/2
  EXPECT_NEAR(certifiedMax({0, 0, 0, 1}, -2, 1), 1.0, 1e-15);   // t^3: at the right end
  EXPECT_NEAR(certifiedMax({0, -3, 0, 1}, -2, 2), 2.0, 1e-14);  // t^3 - 3t: max 2 at t = -1 and t = 2
  // 1 - (t - 0.3)^2 (t - 0.3001)^2: two maxima 1e-4 apart with a dip of 6e-18 between them, far
  // inside one grid cell; the branch-and-bound certificate still closes at 1.
  const oracle::Poly a = oracle::multiply({-0.3, 1}, {-0.3001, 1});
  const oracle::Poly twin = oracle::add({1}, oracle::multiply(oracle::multiply(a, a), {-1}));
  EXPECT_NEAR(certifiedMax(twin, 0.0, 1.0), 1.0, 1e-12);
  // The trajectory maxima: x = t^3 / 3 on [0, 2]: |v| = t^2 -> 4, |a| = 2t -> 4, |j| = 2.
  oracle::Segment s;
  s.duration = 2.0;
  s.coefficients[0][3] = 1.0 / 3.0;
  EXPECT_NEAR(oracle::maxDerivativeNorm(s, 1), 4.0, 1e-12);
  EXPECT_NEAR(oracle::maxDerivativeNorm(s, 2), 4.0, 1e-12);
  EXPECT_NEAR(oracle::maxDerivativeNorm(s, 3), 2.0, 1e-12);
  // v = (1 - t^2, 2t, 0): |v| = 1 + t^2 -> 2 on [0, 1] (a norm, not an axis, reaches it).
  oracle::Segment u;
  u.duration = 1.0;
  u.coefficients[0] = {0, 1, 0, -1.0 / 3.0, 0, 0};
  u.coefficients[1] = {0, 0, 1, 0, 0, 0};
  EXPECT_NEAR(oracle::maxDerivativeNorm(u, 1), 2.0, 1e-12);
  // Interior speed maximum: x = t^2 / 2 - t^3 / 3 on [0, 1]: v = t - t^2 -> 1/4 at t = 1/2.
  oracle::Segment w;
  w.duration = 1.0;
  w.coefficients[2] = {0, 0, 0.5, -1.0 / 3.0, 0, 0};
  EXPECT_NEAR(oracle::maxDerivativeNorm(w, 1), 0.25, 1e-12);
}

TEST(OracleScene, ParsesTheSceneFile) {
  const std::string path = writeScene("parse", R"({
    "bounds": {"min": [0, -5, 0], "max": [20, 5, 3]}, "robot_radius": 0.25,
    "obstacles": [
      {"type": "box", "center": [10, 0, 1.5], "size": [1, 2, 3], "yaw": 0.5},
      {"type": "box", "center": [5, 0, 1.5], "size": [1, 1, 1]},
      {"type": "cylinder", "center": [3, 1, 1], "radius": 0.3, "height": 2},
      {"type": "sphere", "center": [15, 2, 1], "radius": 0.4}]})");
  const oracle::Scene s = oracle::loadScene(path);
  EXPECT_EQ(s.bounds_max[0], 20.0);
  EXPECT_EQ(s.robot_radius, 0.25);
  ASSERT_EQ(s.boxes.size(), 2u);
  EXPECT_EQ(s.boxes[0].half[2], 1.5);
  EXPECT_EQ(s.boxes[0].yaw, 0.5);
  EXPECT_EQ(s.boxes[1].yaw, 0.0);
  ASSERT_EQ(s.cylinders.size(), 1u);
  EXPECT_EQ(s.cylinders[0].height, 2.0);
  ASSERT_EQ(s.spheres.size(), 1u);
  const std::string bad = writeScene("bad", R"({"bounds": {"min": [0, 0], "max": [1, 1, 1]}, "obstacles": []})");
  EXPECT_THROW(oracle::loadScene(bad), std::exception);
  std::remove(bad.c_str());
  std::remove(path.c_str());
}

TEST(OracleCheck, JudgesKnownTrajectories) {
  const std::string path = writeScene("check", R"({
    "bounds": {"min": [0, -5, 0], "max": [20, 5, 3]}, "robot_radius": 0.3,
    "obstacles": [{"type": "box", "center": [10, 3, 1.5], "size": [1, 4, 3]}]})");
  const oracle::Limits limits{7, 5, 15};
  const oracle::State start{{1, 0, 1.5}, {2, 0, 0}, {0, 0, 0}}, goal{{19, 0, 1.5}, {2, 0, 0}, {0, 0, 0}};
  // Free: along y = 0, the box spans y in [1, 5]: clearance 0.7 m.
  oracle::Report r = oracle::check(path, {line({1, 0, 1.5}, {2, 0, 0}, 9)}, limits, start, goal);
  EXPECT_TRUE(r.valid) << r.message;
  EXPECT_NEAR(r.min_clearance_m, 0.7, 1e-12);
  EXPECT_NEAR(r.max_speed, 2.0, 1e-12);
  // Through the box at y = 2: first contact where x = 9.5 - 0.3.
  const oracle::State start2{{1, 2, 1.5}, {2, 0, 0}, {0, 0, 0}};
  r = oracle::check(path, {line({1, 2, 1.5}, {2, 0, 0}, 9)}, limits, start2, {{19, 2, 1.5}, {2, 0, 0}, {0, 0, 0}});
  EXPECT_FALSE(r.collision_free);
  EXPECT_NEAR(1 + 2 * r.first_contact_s, 9.2, 1e-6);
  // Too fast for v_max = 1.5.
  r = oracle::check(path, {line({1, 0, 1.5}, {2, 0, 0}, 9)}, {1.5, 5, 15}, start, goal);
  EXPECT_FALSE(r.within_limits);
  EXPECT_TRUE(r.collision_free);
  // A jump at the joint, and a wrong goal.
  r = oracle::check(path, {line({1, 0, 1.5}, {2, 0, 0}, 4), line({9.1, 0, 1.5}, {2, 0, 0}, 4.9)}, limits, start, goal);
  EXPECT_FALSE(r.continuous);
  r = oracle::check(path, {line({1, 0, 1.5}, {2, 0, 0}, 8)}, limits, start, goal);
  EXPECT_FALSE(r.ends_at_goal);
  EXPECT_FALSE(r.valid);
  // Over the ceiling (z max = 3) for a moment: z = 1.5 + 3 t - t^2 peaks at 3.75.
  oracle::Segment arc = line({1, 0, 1.5}, {2, 0, 3}, 3);
  arc.coefficients[2][2] = -1.0;
  r = oracle::check(path, {arc}, limits, {{1, 0, 1.5}, {2, 0, 3}, {0, 0, -2}}, {{7, 0, 1.5}, {2, 0, -3}, {0, 0, -2}});
  EXPECT_FALSE(r.in_bounds);
  EXPECT_TRUE(r.continuous && r.starts_at_start && r.ends_at_goal) << r.message;
  EXPECT_FALSE(oracle::check(path, {}, limits, start, goal).valid);
  std::remove(path.c_str());
}

// A point robot through a 0.2 mm plate at 10 m/s: a 1 cm grid of samples would step over it; the
// certificate (steps <= clearance / speed) cannot.
TEST(OracleCheck, ThinPlateCannotBeSteppedOver) {
  const std::string path = writeScene("plate", R"({
    "bounds": {"min": [0, -5, 0], "max": [20, 5, 3]}, "robot_radius": 0.0,
    "obstacles": [{"type": "box", "center": [10.005, 0, 1.5], "size": [0.0002, 4, 2]}]})");
  const oracle::Trajectory t = {line({1, 0, 1.5}, {10, 0, 0}, 1.8)};
  const oracle::Report r =
      oracle::check(path, t, {20, 5, 15}, {{1, 0, 1.5}, {10, 0, 0}, {0, 0, 0}}, {{19, 0, 1.5}, {10, 0, 0}, {0, 0, 0}});
  EXPECT_FALSE(r.collision_free);
  EXPECT_NEAR(1 + 10 * r.first_contact_s, 10.005 - 0.0001, 1e-8);
  std::remove(path.c_str());
}
