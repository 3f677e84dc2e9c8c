// The certified sweep: grazing contacts decided on the right side of its tolerance, tunnelling
// cases (a thin plate, a clipped corner) that fall between 1 mm samples caught, the bounds exit
// found analytically, bad input rejected.
#include <gtest/gtest.h>

#include <cmath>

#include "../collision/collision_test_util.h"
#include "../oracle/oracle_scene.h"
#include "ompl_kino_ro/evaluation/certified_sweep.h"

using namespace ompl_kino_ro;
using namespace ompl_kino_ro::collision;
using namespace ompl_kino_ro::evaluation;

namespace {

constexpr double kRobotRadius = 0.3;  // m

std::shared_ptr<World> worldWith(std::vector<Obstacle> obstacles, double robot_radius = kRobotRadius) {
  Bounds b;
  b.min = {0, -5, 0};
  b.max = {20, 5, 3};
  WorldOptions o;
  o.robot_radius = robot_radius;
  return std::make_shared<World>(b, std::move(obstacles), o);
}

// A straight pass along +x at 5 m/s through (x, y, z) = (1..19, y, z).
core::PolySegment passAlongX(double y, double z) { return okr_test::lineSegment({1, y, z}, {5, 0, 0}, 18.0 / 5.0); }

// 1 mm-spaced samples of FCL collide (the check the sweep replaces), the first colliding time.
std::optional<double> sampledContact(const World& w, const core::PolySegment& s, double spacing_m) {
  const double v = s.velocity(0.0).norm();
  const auto n = static_cast<int>(std::ceil(s.duration * v / spacing_m));
  for (int k = 0; k <= n; ++k) {
    const double t = s.duration * k / n;
    if (!w.isFreeExact(s.position(t))) return t;
  }
  return std::nullopt;
}

}  // namespace

// What the sweep relies on: World::clearanceExact is FCL's distance of the centre minus r, exact
// outside the obstacles (against the oracle's own closed forms), and on the right side of FCL's
// collide whenever it is beyond a tolerance; inside an obstacle it is -r.
TEST(CertifiedSweep, FclDistanceAgreesWithCollideAndClosedForms) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Obstacle> obs;
  oracle::Scene scene;
  for (int i = 0; i < 30; ++i) {
    const Eigen::Vector3d c = okr_test::uniformIn(rng, {1, -4, 0.5}, {19, 4, 2.5});
    const oracle::Vec3 oc{c.x(), c.y(), c.z()};
    if (i % 3 == 0) {
      const Eigen::Vector3d size(0.2 + u(rng), 0.2 + u(rng), 0.2 + u(rng));
      const double yaw = 3 * u(rng);
      obs.push_back(Obstacle::box(c, size, yaw));
      scene.boxes.push_back({oc, {size.x() / 2, size.y() / 2, size.z() / 2}, yaw});
    } else if (i % 3 == 1) {
      const double r = 0.1 + 0.5 * u(rng), h = 0.2 + u(rng);
      obs.push_back(Obstacle::cylinder(c, r, h));
      scene.cylinders.push_back({oc, r, h});
    } else {
      const double r = 0.1 + 0.5 * u(rng);
      obs.push_back(Obstacle::sphere(c, r));
      scene.spheres.push_back({oc, r});
    }
  }
  auto w = worldWith(obs);
  int outside = 0, inside = 0;
  for (int k = 0; k < 20000; ++k) {
    const double offset = (u(rng) - 0.5) * (k % 2 ? 1e-3 : 1.0);  // m from a surface; half very close
    const Eigen::Vector3d p = okr_test::nearSurfacePoint(rng, *w, offset);
    if (!w->bounds().contains(p)) continue;
    const double c = w->clearanceExact(p), d = oracle::signedDistance(scene, {p.x(), p.y(), p.z()});
    if (d > 0.0) {
      ++outside;
      EXPECT_NEAR(c, d - kRobotRadius, 1e-9) << p.transpose();
    } else {
      ++inside;
      EXPECT_EQ(c, -kRobotRadius) << p.transpose();
    }
    if (c >= 1e-9 || c <= -1e-9) {
      EXPECT_EQ(w->isFreeExact(p), c > 0) << p.transpose();
    }
  }
  EXPECT_GT(outside, 5000);
  EXPECT_GT(inside, 2000);
}

TEST(CertifiedSweep, EmptyWorldNeedsOneQueryPerSegment) {
  auto w = worldWith({});
  const core::PiecewiseTrajectory t({passAlongX(0, 1.5), okr_test::lineSegment({19, 0, 1.5}, {-1, 0, 0}, 2.0)});
  const SweepResult r = certifiedSweep(*w, t);
  EXPECT_TRUE(r.free());
  EXPECT_EQ(r.queries, 2u);
}

// Each primitive passed at clearance +1e-4 m (free) and -1e-4 m (a contact): the
// side of a sphere, a box face, a cylinder's rim and its cap.
TEST(CertifiedSweep, GrazingContactsAreDecidedOnTheRightSide) {
  struct Case {
    const char* name;
    Obstacle obstacle;
    double y_at_contact, z_at_contact;  // path offsets where the clearance is exactly 0
    double dy, dz;                      // direction in which the clearance grows
  };
  const Case cases[] = {
      {"sphere side", Obstacle::sphere({10, 0, 1.5}, 0.5), 0.8, 1.5, 1, 0},
      {"box face", Obstacle::box({10, 0, 1.5}, {2, 1, 1}), 0.5 + kRobotRadius, 1.5, 1, 0},
      {"rotated box edge", Obstacle::box({10, 0, 1.5}, {1, 1, 1}, M_PI / 4), std::sqrt(0.5) + kRobotRadius, 1.5, 1, 0},
      {"cylinder rim", Obstacle::cylinder({10, 0, 1.5}, 0.4, 1.0), 0.4 + kRobotRadius, 1.5, 1, 0},
      {"cylinder cap", Obstacle::cylinder({10, 0, 1.0}, 0.4, 1.0), 0.0, 1.5 + kRobotRadius, 0, 1},
  };
  for (const Case& c : cases) {
    auto w = worldWith({c.obstacle});
    for (const double offset : {1e-4, -1e-4}) {
      const core::PolySegment s = passAlongX(c.y_at_contact + offset * c.dy, c.z_at_contact + offset * c.dz);
      const SweepResult r = certifiedSweep(*w, s);
      EXPECT_EQ(r.free(), offset > 0) << c.name << " at " << offset;
      if (offset < 0) {
        EXPECT_EQ(r.verdict, SweepVerdict::kContact) << c.name;
        ASSERT_TRUE(r.time_s.has_value());
        EXPECT_LT(r.clearance_m, 1e-6) << c.name;
        // Before the sampled check's first contact, never after it.
        const auto sampled = sampledContact(*w, s, 1e-3);
        ASSERT_TRUE(sampled.has_value()) << c.name;
        EXPECT_LE(*r.time_s, *sampled) << c.name;
      }
    }
  }
}

// Inside the tolerance band: a pass 0.7 µm from contact is rejected as a graze, one
// 2 µm away is certified free; the accepted one keeps >= ε/2 by construction.
TEST(CertifiedSweep, TheToleranceBandIsRejectedAsAGraze) {
  auto w = worldWith({Obstacle::sphere({10, 0, 1.5}, 0.5)});
  SweepResult r = certifiedSweep(*w, passAlongX(0.8 + 0.7e-6, 1.5));
  EXPECT_EQ(r.verdict, SweepVerdict::kContact);
  EXPECT_GE(r.clearance_m, 0.7e-6 - 1e-12);  // no sample is closer than the path's minimum
  EXPECT_LT(r.clearance_m, 1e-6);
  r = certifiedSweep(*w, passAlongX(0.8 + 2e-6, 1.5));
  EXPECT_TRUE(r.free());
  // A looser tolerance rejects the 2 µm pass too.
  CertifiedSweepOptions loose;
  loose.tolerance_m = 1e-5;
  EXPECT_FALSE(certifiedSweep(*w, passAlongX(0.8 + 2e-6, 1.5), loose).free());
}

// A 0.5 mm plate crossed at 10 m/s by a point robot, at 40 phases of the 1 mm sample grid: the
// sampled check misses some, the sweep none.
TEST(CertifiedSweep, CatchesAThinPlateBetweenSamples) {
  auto w = worldWith({Obstacle::box({10, 0, 1.5}, {0.5e-3, 4, 2})}, 0.0);
  int sampled_misses = 0;
  for (int phase = 0; phase < 40; ++phase) {
    const core::PolySegment s = okr_test::lineSegment({5 + phase * 2.5e-5, 0, 1.5}, {10, 0, 0}, 1.0);
    const SweepResult r = certifiedSweep(*w, s);
    EXPECT_EQ(r.verdict, SweepVerdict::kContact) << "phase " << phase;
    ASSERT_TRUE(r.time_s.has_value());
    EXPECT_NEAR(s.position(*r.time_s).x(), 10 - 0.25e-3, 1e-6);
    sampled_misses += !sampledContact(*w, s, 1e-3).has_value();
  }
  EXPECT_GT(sampled_misses, 0) << "no phase tunnels through the sampled check: the case tests nothing";
}

// A vertical box edge clipped 0.1 µm deep by the r = 0.3 m sphere on a diagonal pass: the contact
// chord is 2 sqrt(2 r δ) ≈ 0.5 mm, shorter than the sample spacing, and lasts ~0.1 ms.
TEST(CertifiedSweep, CatchesACornerClippedBetweenSamples) {
  const Eigen::Vector3d corner(10, 0, 1.5);
  // The box occupies x <= 10, y >= 0 near the corner.
  auto w = worldWith({Obstacle::box({9, 1, 1.5}, {2, 2, 2})});
  const Eigen::Vector3d dir = Eigen::Vector3d(1, 1, 0).normalized(), side = Eigen::Vector3d(1, -1, 0).normalized();
  const double depth = 1e-7, speed = 5.0;
  int sampled_misses = 0;
  for (int phase = 0; phase < 40; ++phase) {
    const Eigen::Vector3d closest = corner + (kRobotRadius - depth) * side;
    const Eigen::Vector3d p0 = closest - (1.0 + phase * 2.5e-5) * dir;
    const core::PolySegment s = okr_test::lineSegment(p0, speed * dir, 2.0 / speed);
    const SweepResult r = certifiedSweep(*w, s);
    EXPECT_EQ(r.verdict, SweepVerdict::kContact) << "phase " << phase;
    ASSERT_TRUE(r.time_s.has_value());
    // Reported where the clearance first drops below ε = 1e-6 m: sqrt(2 r (ε + δ)) ≈ 0.8 mm before.
    EXPECT_NEAR((s.position(*r.time_s) - closest).norm(), std::sqrt(2 * kRobotRadius * (1e-6 + depth)), 1e-5);
    sampled_misses += !sampledContact(*w, s, 1e-3).has_value();
  }
  EXPECT_GT(sampled_misses, 0) << "no phase tunnels through the sampled check: the case tests nothing";
}

TEST(CertifiedSweep, FindsTheBoundsExitAnalytically) {
  auto w = worldWith({});
  // A parabola in z whose apex is 1 µm above the ceiling (z max = 3) for ~0.9 ms.
  core::PolySegment s = okr_test::lineSegment({2, 0, 2.0}, {2, 0, 0}, 2.0);
  const double apex = 3.0 + 1e-6, peak_t = 1.0;
  s.coeffs(2, 0) = apex - peak_t * peak_t;  // z = apex - (t - 1)^2
  s.coeffs(2, 1) = 2 * peak_t;
  s.coeffs(2, 2) = -1.0;
  SweepResult r = certifiedSweep(*w, s);
  EXPECT_EQ(r.verdict, SweepVerdict::kOutOfBounds);
  ASSERT_TRUE(r.time_s.has_value());
  EXPECT_NEAR(*r.time_s, peak_t - 1e-3, 1e-9);  // apex - (t - 1)^2 = 3  <=>  t = 1 - 1e-3
  // 1 µm below the ceiling instead: inside.
  s.coeffs(2, 0) -= 2e-6;
  EXPECT_TRUE(certifiedSweep(*w, s).free());
  // Starting outside.
  EXPECT_EQ(certifiedSweep(*w, okr_test::lineSegment({-1, 0, 1}, {1, 0, 0}, 2.0)).time_s.value_or(-1), 0.0);
}

TEST(CertifiedSweep, AContactBeforeTheBoundsExitIsReportedFirst) {
  auto w = worldWith({Obstacle::box({10, 0, 1.5}, {1, 4, 4})});
  // Along +x from x = 1 out of the bounds at x = 20: the wall at x = 9.5 comes first.
  const SweepResult r = certifiedSweep(*w, okr_test::lineSegment({1, 0, 1.5}, {5, 0, 0}, 5.0));
  EXPECT_EQ(r.verdict, SweepVerdict::kContact);
  EXPECT_NEAR(1 + 5 * r.time_s.value_or(0), 9.5 - kRobotRadius, 1e-6);
}

TEST(CertifiedSweep, GlobalTimesAndTheQueryBudget) {
  auto w = worldWith({Obstacle::box({10, 0, 1.5}, {1, 4, 4})});
  const core::PiecewiseTrajectory t(
      {okr_test::lineSegment({1, 0, 1.5}, {1, 0, 0}, 2.0), okr_test::lineSegment({3, 0, 1.5}, {5, 0, 0}, 3.0)});
  SweepResult r = certifiedSweep(*w, t);
  ASSERT_EQ(r.verdict, SweepVerdict::kContact);
  EXPECT_NEAR(*r.time_s, 2.0 + (9.2 - 3.0) / 5.0, 1e-6);
  CertifiedSweepOptions tight;
  tight.max_queries = r.queries - 1;  // one query short of the contact
  r = certifiedSweep(*w, t, tight);
  EXPECT_EQ(r.verdict, SweepVerdict::kUndecided);
  EXPECT_FALSE(r.free());
  EXPECT_EQ(r.queries, tight.max_queries);
}

TEST(CertifiedSweep, RejectsBadInput) {
  auto w = worldWith({});
  core::PolySegment bad = passAlongX(0, 1.5);
  bad.coeffs(0, 3) = std::nan("");
  EXPECT_THROW(certifiedSweep(*w, bad), std::invalid_argument);
  bad = passAlongX(0, 1.5);
  bad.duration = -1.0;
  EXPECT_THROW(certifiedSweep(*w, core::PiecewiseTrajectory({bad})), std::invalid_argument);
  CertifiedSweepOptions o;
  o.tolerance_m = 0.0;
  EXPECT_THROW(certifiedSweep(*w, passAlongX(0, 1.5), o), std::invalid_argument);
  o.tolerance_m = std::nan("");
  EXPECT_THROW(certifiedSweep(*w, passAlongX(0, 1.5), o), std::invalid_argument);
  // A zero-duration segment is its single point.
  core::PolySegment point = passAlongX(0, 1.5);
  point.duration = 0.0;
  EXPECT_TRUE(certifiedSweep(*w, point).free());
}
