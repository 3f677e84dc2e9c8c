// The acceptance check of the fast checker: on 10^6 uniform random points per scene type, plus
// points within +-1 cm of obstacle surfaces and of the robot-radius offset surfaces, the fast
// isFree() equals FCL's answer on every query, clearance() equals FCL's distance to 1e-6 m, and
// clearanceLowerBound() never exceeds it.
#include <gtest/gtest.h>

#include <random>

#include "../collision/collision_test_util.h"
#include "ompl_kino_ro/scenes/scene_generators.h"

using namespace ompl_kino_ro::collision;
using namespace ompl_kino_ro::scenes;

namespace {

struct Tally {
  long points = 0, free_mismatch = 0, clearance_mismatch = 0, bound_violation = 0, undecidable_free = 0;
  double max_err = 0.0;
};

void check(const World& w, const Eigen::Vector3d& p, Tally& t) {
  ++t.points;
  if (w.isFree(p) != w.isFreeExact(p)) ++t.free_mismatch;
  const double c = w.clearance(p), ce = w.clearanceExact(p);
  const double err = std::abs(c - ce);
  if (!(err <= 1e-6) && !(std::isinf(c) && std::isinf(ce))) ++t.clearance_mismatch;
  if (std::isfinite(err)) t.max_err = std::max(t.max_err, err);
  if (w.clearanceLowerBound(p) > ce + 1e-12) ++t.bound_violation;
}

void runScene(const std::string& type, long uniform, long near) {
  const Scene s = makeScene(type, 1);
  const auto w = buildWorld(s);
  std::mt19937_64 rng(42);
  Tally t;
  const Eigen::Vector3d out = Eigen::Vector3d::Constant(0.3);  // a margin outside the bounds too
  for (long i = 0; i < uniform; ++i) check(*w, okr_test::uniformIn(rng, s.bounds.min - out, s.bounds.max + out), t);
  std::uniform_real_distribution<double> cm(-0.01, 0.01);
  for (long i = 0; i < near; ++i) check(*w, okr_test::nearSurfacePoint(rng, *w, cm(rng)), t);
  for (long i = 0; i < near; ++i) check(*w, okr_test::nearSurfacePoint(rng, *w, w->robotRadius() + cm(rng)), t);
  EXPECT_EQ(t.free_mismatch, 0) << type << ": of " << t.points;
  EXPECT_EQ(t.clearance_mismatch, 0) << type << ": max error " << t.max_err;
  EXPECT_EQ(t.bound_violation, 0) << type;
  EXPECT_LE(t.max_err, 1e-6) << type;
  ::testing::Test::RecordProperty(type + "_points", static_cast<int>(t.points));
}

}  // namespace

TEST(SceneAgreement, Forest) { runScene("forest", 1'000'000, 100'000); }
TEST(SceneAgreement, Cave) { runScene("cave", 1'000'000, 100'000); }
TEST(SceneAgreement, Corridor) { runScene("corridor", 1'000'000, 100'000); }
TEST(SceneAgreement, Walls) { runScene("walls", 1'000'000, 100'000); }
