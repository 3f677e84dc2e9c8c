// Base 3's cost: every term's analytic gradient against central finite differences on random
// control points (relative error <= 1e-6), with the penalties active; and the distance field
// against the world's exact (FCL) clearance.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include "optimization/bspline_cost.h"
#include "optimization/clearance_field.h"
#include "optimization/uniform_bspline.h"
#include "random_problems.h"

namespace {

using namespace ompl_kino_ro;
using optimization::detail::BsplineCost;
using optimization::detail::ClearanceField;
using Points = std::vector<Eigen::Vector3d>;

std::shared_ptr<const collision::World> boxes() {
  collision::Bounds b;
  b.min = Eigen::Vector3d(0, 0, 0);
  b.max = Eigen::Vector3d(10, 6, 3);
  return std::make_shared<collision::World>(
      b, std::vector<collision::Obstacle>{
             collision::Obstacle::box(Eigen::Vector3d(3, 3, 1.5), Eigen::Vector3d(1, 1, 3), 0.4),
             collision::Obstacle::cylinder(Eigen::Vector3d(6, 2, 1.5), 0.5, 3.0),
             collision::Obstacle::sphere(Eigen::Vector3d(7, 4.5, 1.5), 0.6)});
}

// A random walk through the obstacles: steps of up to 1 m at dt = 0.1 s give speeds and
// accelerations far over the limits, and many points lie within the clearance threshold.
Points randomWalk(std::mt19937& rng, int n) {
  Points q{okr_test::uniformVector(rng, 1.5, 2.5)};
  std::uniform_real_distribution<double> step(-0.6, 0.6);
  for (int i = 1; i < n; ++i) {
    Eigen::Vector3d p = q.back() + Eigen::Vector3d(std::abs(step(rng)) + 0.1, step(rng), 0.3 * step(rng));
    p = p.cwiseMax(Eigen::Vector3d(0.2, 0.2, 0.2)).cwiseMin(Eigen::Vector3d(9.8, 5.8, 2.8));
    q.push_back(p);
  }
  return q;
}

// max |g - g_fd| / max |g| over all coordinates of the free control points.
template <class F>
double relativeGradientError(const Points& q0, F&& f) {
  Points grad(q0.size(), Eigen::Vector3d::Zero());
  f(q0, &grad);
  double err = 0.0, scale = 0.0;
  const double h = 1e-6;  // m; the terms are C1 and piecewise polynomial in each coordinate
  for (std::size_t i = 0; i < q0.size(); ++i)
    for (int a = 0; a < 3; ++a) {
      Points qp = q0, qm = q0;
      qp[i](a) += h;
      qm[i](a) -= h;
      const double fd = (f(qp, nullptr) - f(qm, nullptr)) / (2.0 * h);
      err = std::max(err, std::abs(fd - grad[i](a)));
      scale = std::max(scale, std::abs(grad[i](a)));
    }
  EXPECT_GT(scale, 0.0);
  return err / scale;
}

TEST(Base3Cost, GradientsMatchCentralDifferences) {
  const auto w = boxes();
  optimization::detail::BsplineCostParams params;
  params.clearance_threshold_m = 0.5;
  const ClearanceField field(*w, 0.1, 10'000'000);
  const BsplineCost cost(field, params);
  const double dt = 0.1;
  std::mt19937 rng(11);
  int active_clearance = 0;
  for (int trial = 0; trial < 10; ++trial) {
    const Points q = randomWalk(rng, 30);
    EXPECT_GT(cost.feasibility(q, dt, 1.0, nullptr), 0.0);
    EXPECT_LT(
        relativeGradientError(q, [&](const Points& x, Points* gr) { return BsplineCost::smoothness(x, 1.0, gr); }),
        1e-6);
    if (cost.clearancePenalty(q, 1.0, nullptr) > 0.0) {
      ++active_clearance;
      EXPECT_LT(
          relativeGradientError(q, [&](const Points& x, Points* gr) { return cost.clearancePenalty(x, 1.0, gr); }),
          1e-6);
    }
    EXPECT_LT(relativeGradientError(q, [&](const Points& x, Points* gr) { return cost.feasibility(x, dt, 1.0, gr); }),
              1e-6);
    EXPECT_LT(
        relativeGradientError(q, [&](const Points& x, Points* gr) { return cost.evaluate(x, dt, gr ? gr : nullptr); }),
        1e-6);
  }
  EXPECT_GE(active_clearance, 6);  // most walks pass near the obstacles
}

TEST(Base3Cost, FixedControlPointsCarryNoClearanceTerm) {
  const auto w = boxes();
  const ClearanceField field(*w, 0.1, 10'000'000);
  optimization::detail::BsplineCostParams params;
  params.clearance_threshold_m = 0.5;
  const BsplineCost cost(field, params);
  // Seven points next to the box: only Q_3 is free.
  const Points q(7, Eigen::Vector3d(3.0, 2.2, 1.5));
  Points g(q.size(), Eigen::Vector3d::Zero());
  const double c = field.value(q[3], nullptr);
  ASSERT_LT(c, 0.5);
  EXPECT_NEAR(cost.clearancePenalty(q, 1.0, &g), (c - 0.5) * (c - 0.5), 1e-12);
  for (std::size_t i = 0; i < q.size(); ++i)
    if (i != 3) {
      EXPECT_EQ(g[i].norm(), 0.0);
    }
  EXPECT_GT(g[3].norm(), 0.0);
}

TEST(Base3Cost, FieldFollowsTheWorldsClearance) {
  const auto w = boxes();
  const double h = 0.1;
  const ClearanceField field(*w, h, 10'000'000);
  EXPECT_GT(field.buildTimeS(), 0.0);
  EXPECT_EQ(field.resolution(), h);
  // Vertices: the sign is the world's verdict (isFreeExact) at the vertex.
  const Eigen::Vector3i n = field.dimensions();
  for (int iz = 1; iz + 1 < n.z(); iz += 3)
    for (int iy = 1; iy + 1 < n.y(); iy += 2)
      for (int ix = 1; ix + 1 < n.x(); ix += 2) {
        const Eigen::Vector3d p = field.vertex(ix, iy, iz);
        if (!w->bounds().contains(p)) continue;
        ASSERT_EQ(field.vertexValue(ix, iy, iz) > 0.0, w->isFreeExact(p)) << p.transpose();
      }
  // Anywhere outside the obstacle primitives (where the world's clearance is the signed distance
  // to the robot's collision region), within a cell diagonal of the exact clearance.
  std::mt19937 rng(12);
  std::uniform_real_distribution<double> x(0, 10), y(0, 6), z(0, 3);
  int near = 0;
  double worst = 0.0;
  Eigen::Vector3d g;
  for (int i = 0; i < 20000; ++i) {
    const Eigen::Vector3d p(x(rng), y(rng), z(rng));
    const double exact = w->clearanceExact(p);
    if (exact > 1.0 || exact < -0.25) continue;
    ++near;
    worst = std::max(worst, std::abs(field.value(p, &g) - exact));
  }
  std::printf("field vs exact clearance: %d points within 1 m, worst error %.4f m (h = %.2f m)\n", near, worst, h);
  EXPECT_GT(near, 2000);
  EXPECT_LE(worst, std::sqrt(3.0) * h);
  EXPECT_TRUE(std::isinf(field.value(Eigen::Vector3d(50, 50, 50), &g)));  // outside the lattice
  EXPECT_EQ(g.norm(), 0.0);
}

TEST(Base3Cost, FieldIsSharedPerWorldAndCoarsenedToItsBudget) {
  const auto w = boxes();
  const auto a = ClearanceField::shared(w, 0.1, 10'000'000);
  const auto b = ClearanceField::shared(w, 0.1, 10'000'000);
  const auto c = ClearanceField::shared(w, 0.2, 10'000'000);
  EXPECT_EQ(a.get(), b.get());
  EXPECT_NE(a.get(), c.get());
  EXPECT_NE(ClearanceField::shared(boxes(), 0.1, 10'000'000).get(), a.get());  // another world
  const ClearanceField small(*w, 0.1, 20'000);
  EXPECT_GT(small.resolution(), 0.1);
  EXPECT_LE(small.bytes() / sizeof(float), 20'000u);
  EXPECT_THROW(ClearanceField(*w, 0.0, 1000), std::invalid_argument);
  EXPECT_THROW(ClearanceField(*w, 0.1, 4), std::invalid_argument);
  EXPECT_THROW(ClearanceField::shared(nullptr, 0.1, 1000), std::invalid_argument);
}

}  // namespace
