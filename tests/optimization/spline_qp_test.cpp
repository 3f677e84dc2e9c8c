// The O(m) spline QP against the dense oracle and against properties of the optimum
// (zero gradient, boundary states, continuity, the minimum itself).

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <string>

#include "dense_spline_qp.h"
#include "ompl_kino_ro/optimization/spline_qp.h"
#include "optimization/attracting_points.h"
#include "optimization/quintic_hermite.h"
#include "random_problems.h"

namespace {

using namespace ompl_kino_ro;
using optimization::SplineQP;

double maxJunctionError(const SplineQP& qp, const std::vector<Eigen::Matrix3d>& oracle) {
  double e = 0.0;
  for (int i = 0; i <= qp.pieces(); ++i) {
    const Eigen::Matrix3d d = qp.junction(i) - oracle[static_cast<std::size_t>(i)];
    const double scale = 1.0 + oracle[static_cast<std::size_t>(i)].cwiseAbs().maxCoeff();
    e = std::max(e, d.cwiseAbs().maxCoeff() / scale);
  }
  return e;
}

// ∫ of (p''')², (p - p*)², window terms by 16-point Gauss-Legendre per piece: an evaluation of J
// that shares nothing with either solver.
double quadratureObjective(const SplineQP& qp, const std::vector<core::PolySegment>& pieces) {
  static const double x[8] = {0.0950125098376374, 0.2816035507792589, 0.4580167776572274, 0.6178762444026438,
                              0.7554044083550030, 0.8656312023878318, 0.9445750230732326, 0.9894009349916499};
  static const double w[8] = {0.1894506104550685, 0.1826034150449236, 0.1691565193950025, 0.1495959888165767,
                              0.1246289712555339, 0.0951585116824928, 0.0622535239386479, 0.0271524594117541};
  auto integrate = [&](double a, double b, auto f) {
    const double h = 0.5 * (b - a), c = 0.5 * (a + b);
    double s = 0.0;
    for (int i = 0; i < 8; ++i) s += w[i] * (f(c - h * x[i]) + f(c + h * x[i]));
    return s * h;
  };
  const auto& W = qp.weights();
  double J = 0.0;
  for (int k = 0; k < qp.pieces(); ++k) {
    const core::PolySegment& s = pieces[static_cast<std::size_t>(k)];
    const core::PolySegment ref = qp.referencePiece(k);
    J += W.smooth * integrate(0.0, s.duration, [&](double t) { return s.jerk(t).squaredNorm(); });
    J += W.resemblance *
         integrate(0.0, s.duration, [&](double t) { return (s.position(t) - ref.position(t)).squaredNorm(); });
  }
  for (const auto& ap : qp.attractingPoints()) {
    const core::PolySegment& s = pieces[static_cast<std::size_t>(ap.piece)];
    J += W.collision *
         integrate(ap.t_begin, ap.t_end, [&](double t) { return (s.position(t) - ap.position).squaredNorm(); });
  }
  return J;
}

TEST(QuinticHermite, BasisReproducesBoundaryDerivatives) {
  std::mt19937 rng(1);
  for (int trial = 0; trial < 50; ++trial) {
    const auto x0 = okr_test::randomState(rng), x1 = okr_test::randomState(rng);
    const double T = std::uniform_real_distribution<double>(0.1, 4.0)(rng);
    core::PolySegment ref = dynamics::minimumJerkSegment(x0, x1, T, dynamics::BoundaryVariant::kFullyConstrained);
    SplineQP qp;
    qp.reset(std::vector<core::PolySegment>{ref});
    ASSERT_TRUE(qp.solve());
    const core::PolySegment s = qp.piece(0);
    for (int order = 0; order < 3; ++order) {
      EXPECT_LT((s.derivative(order, 0.0) - ref.derivative(order, 0.0)).norm(), 1e-10);
      EXPECT_LT((s.derivative(order, T) - ref.derivative(order, T)).norm(), 1e-9);
    }
    EXPECT_NEAR(s.jerkIntegral(), ref.jerkIntegral(), 1e-9 * (1.0 + ref.jerkIntegral()));
  }
}

TEST(QuinticHermite, GramMatricesAreTheIntegrals) {
  // S and R against 16-point quadrature of the basis functions and their third derivatives.
  const auto B = optimization::hermite::asMatrix(optimization::hermite::kBasis);
  const auto S = optimization::hermite::asMatrix(optimization::hermite::kJerkGram);
  const auto R = optimization::hermite::asMatrix(optimization::hermite::kPositionGram);
  Eigen::Matrix<double, 6, 6> Sq = Eigen::Matrix<double, 6, 6>::Zero(), Rq = Sq;
  const int n = 2000;  // midpoint rule on polynomials of degree <= 10: error ~1e-8 relative
  for (int q = 0; q < n; ++q) {
    const double s = (q + 0.5) / n;
    Eigen::Matrix<double, 6, 1> mono, mono3 = Eigen::Matrix<double, 6, 1>::Zero();
    for (int i = 0; i < 6; ++i) mono(i) = std::pow(s, i);
    for (int i = 3; i < 6; ++i) mono3(i) = i * (i - 1) * (i - 2) * std::pow(s, i - 3);
    const Eigen::Matrix<double, 6, 1> b = B.transpose() * mono, b3 = B.transpose() * mono3;
    Sq += b3 * b3.transpose() / n;
    Rq += b * b.transpose() / n;
  }
  EXPECT_LT((Sq - S).cwiseAbs().maxCoeff(), 1e-4 * S.cwiseAbs().maxCoeff());
  EXPECT_LT((Rq - R).cwiseAbs().maxCoeff(), 1e-6);
  EXPECT_LT((S - S.transpose()).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_NEAR(S(0, 0), 720.0, 1e-9);  // ∫(p''')² of the min-jerk rest-to-rest unit step
}

class SplineQPVersusDense : public ::testing::TestWithParam<int> {};

TEST_P(SplineQPVersusDense, AgreesWithDenseOracleAndIsOptimal) {
  const int m = GetParam();
  std::mt19937 rng(1000u + static_cast<unsigned>(m));
  const int trials = m <= 16 ? 20 : 1;
  double worst = 0.0;
  for (int trial = 0; trial < trials; ++trial) {
    SplineQP qp;
    okr_test::randomProblem(rng, m, qp, /*with_fixed_positions=*/trial % 4 == 3);
    ASSERT_TRUE(qp.solve());
    const okr_test::DenseProblem problem = okr_test::DenseProblem::from(qp);
    const okr_test::DenseSplineQP<long double> dense(problem);
    const std::vector<Eigen::Matrix3d> oracle = dense.solve();
    const double err = maxJunctionError(qp, oracle);
    worst = std::max(worst, err);
    EXPECT_LT(err, 1e-9) << "m = " << m << " trial " << trial;

    // Zero gradient at our solution, relative to the size of the gradient's terms.
    std::vector<Eigen::Matrix3d> ours;
    for (int i = 0; i <= m; ++i) ours.push_back(qp.junction(i));
    if (dense.freeVariables() > 0) {
      const auto g = dense.gradient(ours);
      const long double gscale = 1.0L + std::abs(dense.objective(ours));
      EXPECT_LT(static_cast<double>(g.cwiseAbs().maxCoeff() / gscale), 1e-9) << "m = " << m;
    }
    // Same optimal value from three evaluations: ours, the dense one, quadrature.
    std::vector<core::PolySegment> pieces;
    qp.pieces(pieces);
    const double Jq = quadratureObjective(qp, pieces);
    EXPECT_NEAR(qp.objective(), Jq, 1e-8 * (1.0 + Jq));
    EXPECT_NEAR(static_cast<double>(dense.objective(ours)), Jq, 1e-8 * (1.0 + Jq));

    // Boundary states and continuity of p, v, a at every junction.
    const auto start = problem.junctions.front(), end = problem.junctions.back();
    for (int d = 0; d < 3; ++d) {
      EXPECT_LT((pieces.front().derivative(d, 0.0).transpose() - start.row(d)).norm(), 1e-9 * (1 + start.norm()));
      EXPECT_LT((pieces.back().derivative(d, pieces.back().duration).transpose() - end.row(d)).norm(),
                1e-9 * (1 + end.norm()));
      for (int k = 0; k + 1 < m; ++k) {
        const Eigen::Vector3d a =
            pieces[static_cast<std::size_t>(k)].derivative(d, pieces[static_cast<std::size_t>(k)].duration);
        const Eigen::Vector3d b = pieces[static_cast<std::size_t>(k + 1)].derivative(d, 0.0);
        EXPECT_LT((a - b).norm(), 1e-9 * (1 + a.norm())) << "junction " << k + 1 << " order " << d;
      }
    }
    // Fixed positions are kept.
    for (int i = 1; i < m; ++i) {
      if (!qp.isJunctionPositionFixed(i)) continue;
      EXPECT_LT((pieces[static_cast<std::size_t>(i)].position(0.0).transpose() -
                 problem.junctions[static_cast<std::size_t>(i)].row(0))
                    .norm(),
                1e-9);
    }
  }
  RecordProperty("max_relative_junction_error", std::to_string(worst));
  std::printf("m = %d: max |ours - dense| / (1 + |dense|) = %.2e over %d problems\n", m, worst, trials);
}

// Every m = 2..64 (the range); many problems for small m, one each above 16.
INSTANTIATE_TEST_SUITE_P(PieceCounts, SplineQPVersusDense, ::testing::Range(2, 65));

TEST(SplineQP, SolutionIsAMinimum) {
  // Perturbing any free junction state increases J (quadrature evaluation).
  std::mt19937 rng(7);
  SplineQP qp;
  okr_test::randomProblem(rng, 6, qp);
  ASSERT_TRUE(qp.solve());
  std::vector<core::PolySegment> best;
  qp.pieces(best);
  const double J0 = quadratureObjective(qp, best);
  for (int trial = 0; trial < 30; ++trial) {
    const int i = 1 + trial % 5;
    dynamics::KinoState x = qp.junctionState(i);
    x.p += okr_test::uniformVector(rng, -1e-3, 1e-3);
    x.v += okr_test::uniformVector(rng, -1e-3, 1e-3);
    x.a += okr_test::uniformVector(rng, -1e-3, 1e-3);
    // Rebuild the pieces around the moved junction state.
    std::vector<core::PolySegment> p = best;
    p[static_cast<std::size_t>(i - 1)] =
        dynamics::minimumJerkSegment(qp.junctionState(i - 1), x, p[static_cast<std::size_t>(i - 1)].duration,
                                     dynamics::BoundaryVariant::kFullyConstrained);
    p[static_cast<std::size_t>(i)] =
        dynamics::minimumJerkSegment(x, qp.junctionState(i + 1), p[static_cast<std::size_t>(i)].duration,
                                     dynamics::BoundaryVariant::kFullyConstrained);
    EXPECT_GT(quadratureObjective(qp, p), J0 - 1e-9 * (1 + J0));
  }
}

TEST(SplineQP, PureResemblanceReproducesTheReference) {
  std::mt19937 rng(3);
  const auto ref = okr_test::randomReference(rng, 9);
  SplineQP qp;
  qp.reset(ref);
  qp.setWeights({0.0, 1.0, 0.0});
  ASSERT_TRUE(qp.solve());
  for (int k = 0; k < 9; ++k) {
    const core::PolySegment& r = ref[static_cast<std::size_t>(k)];
    const double scale = 1.0 + r.coeffs.cwiseAbs().maxCoeff();
    EXPECT_LT((qp.piece(k).coeffs - r.coeffs).cwiseAbs().maxCoeff() / scale, 1e-10);
  }
}

TEST(SplineQP, ScaleDurationsKeepsBoundaryStatesAndRetimesTheTarget) {
  std::mt19937 rng(5);
  const auto ref = okr_test::randomReference(rng, 4);
  SplineQP qp;
  qp.reset(ref);
  qp.addAttractingPoint({1, Eigen::Vector3d(1, 2, 3), 0.1, 0.2});
  qp.scaleDurations(1.25);
  EXPECT_NEAR(qp.durations()[2], 1.25 * ref[2].duration, 1e-15);
  EXPECT_NEAR(qp.attractingPoints()[0].t_begin, 0.125, 1e-15);
  EXPECT_NEAR(qp.attractingPoints()[0].t_end, 0.25, 1e-15);
  const core::PolySegment target = qp.referencePiece(2);
  for (double t : {0.0, 0.3, 0.9}) EXPECT_LT((target.position(1.25 * t) - ref[2].position(t)).norm(), 1e-9);
  ASSERT_TRUE(qp.solve());
  const core::PiecewiseTrajectory traj = qp.trajectory();
  const auto x0 = dynamics::stateAt(ref.front(), 0.0), x1 = dynamics::stateAt(ref.back(), ref.back().duration);
  EXPECT_LT((traj.velocity(0.0) - x0.v).norm(), 1e-9);
  EXPECT_LT((traj.acceleration(0.0) - x0.a).norm(), 1e-9);
  EXPECT_LT((traj.velocity(traj.duration()) - x1.v).norm(), 1e-9);
  EXPECT_LT((traj.acceleration(traj.duration()) - x1.a).norm(), 1e-9);
  // The dense oracle agrees after scaling too (windows in seconds, target re-timed).
  const okr_test::DenseProblem problem = okr_test::DenseProblem::from(qp);
  EXPECT_LT(maxJunctionError(qp, okr_test::DenseSplineQP<long double>(problem).solve()), 1e-9);
}

TEST(SplineQP, AttractingPointPullsOnlyItsPiece) {
  // A strong point on piece 2 of 4 moves piece 2 toward it; the tuple keeps its piece.
  std::mt19937 rng(9);
  const auto ref = okr_test::randomReference(rng, 4, 1.0, 1.5);
  SplineQP qp;
  qp.reset(ref);
  const double T = ref[2].duration;
  const Eigen::Vector3d target = ref[2].position(0.5 * T) + Eigen::Vector3d(0, 0, 1.0);
  qp.addAttractingPoint({2, target, 0.4 * T, 0.6 * T});
  qp.setWeights({0.5, 50.0, 5000.0});
  ASSERT_TRUE(qp.solve());
  EXPECT_LT((qp.piece(2).position(0.5 * T) - target).norm(), 0.5);
  ASSERT_EQ(qp.attractingPoints().size(), 1u);
  EXPECT_EQ(qp.attractingPoints()[0].piece, 2);
}

TEST(SplineQP, WindowSplitsOverPieces) {
  std::vector<optimization::AttractingPoint> out;
  optimization::appendWindowOverPieces(Eigen::Vector3d(1, 1, 1), 0.8, 2.3, {1.0, 1.0, 1.0}, out);
  ASSERT_EQ(out.size(), 3u);
  EXPECT_EQ(out[0].piece, 0);
  EXPECT_NEAR(out[0].t_begin, 0.8, 1e-15);
  EXPECT_NEAR(out[0].t_end, 1.0, 1e-15);
  EXPECT_EQ(out[1].piece, 1);
  EXPECT_NEAR(out[1].t_begin, 0.0, 1e-15);
  EXPECT_NEAR(out[1].t_end, 1.0, 1e-15);
  EXPECT_EQ(out[2].piece, 2);
  EXPECT_NEAR(out[2].t_end, 0.3, 1e-12);
  out.clear();
  optimization::appendWindowOverPieces(Eigen::Vector3d(1, 1, 1), -0.5, 0.3, {1.0, 1.0}, out);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_NEAR(out[0].t_begin, 0.0, 1e-15);
}

TEST(SplineQP, AttractingPointRules) {
  const Eigen::Vector3d pm(1, 0, 0), pc(0.9, 0, 0);
  EXPECT_LT((*optimization::regionalAttractingPosition(pm, pc, 0.6) - Eigen::Vector3d(1.6, 0, 0)).norm(), 1e-12);
  EXPECT_LT((*optimization::regionalAttractingPosition(Eigen::Vector3d(2, 0, 0), Eigen::Vector3d(1, 0, 0), 0.6) -
             Eigen::Vector3d(3, 0, 0))
                .norm(),
            1e-12);
  EXPECT_FALSE(optimization::regionalAttractingPosition(pm, pm, 0.6).has_value());
  EXPECT_LT((optimization::mirroredAttractingPosition(pm, pc) - Eigen::Vector3d(1.1, 0, 0)).norm(), 1e-12);
  // The later rule: twice the deviation beyond P_r, also for large deviations.
  EXPECT_LT((optimization::mirroredAttractingPosition(pm, pc, true) - Eigen::Vector3d(1.2, 0, 0)).norm(), 1e-12);
  EXPECT_LT(
      (optimization::mirroredAttractingPosition(pm, Eigen::Vector3d(-2, 0, 0), true) - Eigen::Vector3d(7, 0, 0)).norm(),
      1e-12);
}

// With carry_over_pieces, a window near a junction continues into the next piece; without, it is
// clipped to its own piece.
TEST(SplineQP, MirroredPointsCarryOverJunctionsOnRequest) {
  std::mt19937 rng(12);
  const core::PiecewiseTrajectory reference(okr_test::randomReference(rng, 3));
  const double t_end0 = reference.segments()[0].duration;
  collision::CollisionInterval c;
  c.p_entry = c.p_exit = Eigen::Vector3d::Zero();
  c.t_entry = t_end0 - 0.05;  // 50 ms before the first junction
  c.t_exit = t_end0 - 0.04;
  for (const bool carry : {false, true}) {
    SplineQP qp;
    qp.reset(reference);
    const int added =
        optimization::addMirroredPoints(reference, {c}, reference.segments(), 0.2, 0.02, qp, {false, carry});
    EXPECT_EQ(added, 1);
    const auto& points = qp.attractingPoints();
    ASSERT_EQ(points.size(), carry ? 2u : 1u);
    EXPECT_EQ(points[0].piece, 0);
    EXPECT_NEAR(points[0].t_end, t_end0, 1e-12);
    if (carry) {
      EXPECT_EQ(points[1].piece, 1);
      EXPECT_NEAR(points[1].t_begin, 0.0, 1e-12);
      EXPECT_NEAR(points[1].t_end, 0.15, 1e-9);  // 0.2 s after the sample at t_end0 - 0.05
      EXPECT_EQ(points[1].position, points[0].position);
    }
  }
}

TEST(SplineQP, PositiveDefiniteness) {
  // Only attracting points (none added): the Hessian is zero and the solve must say so.
  std::mt19937 rng(11);
  SplineQP qp;
  qp.reset(okr_test::randomReference(rng, 3));
  qp.setWeights({0.0, 0.0, 1.0});
  EXPECT_FALSE(qp.solve());
  // The jerk term alone is PD in the junction states (a zero-jerk perturbation is quadratic on
  // every piece and vanishes on the first one with the start state fixed): the minimum-jerk
  // spline over the whole duration is the single quintic through the two boundary states.
  qp.setWeights({1.0, 0.0, 0.0});
  ASSERT_TRUE(qp.solve());
  const core::PiecewiseTrajectory traj = qp.trajectory();
  const core::PolySegment whole = dynamics::minimumJerkSegment(
      qp.junctionState(0), qp.junctionState(3), traj.duration(), dynamics::BoundaryVariant::kFullyConstrained);
  for (double t = 0.0; t <= traj.duration(); t += 0.1) EXPECT_LT((traj.position(t) - whole.position(t)).norm(), 1e-8);
  // Fixed positions with the jerk term only (Base 2).
  qp.fixJunctionPosition(1, qp.junctionState(1).p);
  qp.fixJunctionPosition(2, qp.junctionState(2).p);
  EXPECT_TRUE(qp.solve());
}

TEST(SplineQP, BadInputIsRejected) {
  SplineQP qp;
  EXPECT_THROW(qp.reset(std::vector<core::PolySegment>{}), std::invalid_argument);
  core::PolySegment bad;
  bad.duration = 0.0;
  EXPECT_THROW(qp.reset(std::vector<core::PolySegment>{bad}), std::invalid_argument);
  std::mt19937 rng(13);
  qp.reset(okr_test::randomReference(rng, 2));
  EXPECT_THROW(qp.setWeights({-1.0, 1.0, 1.0}), std::invalid_argument);
  EXPECT_THROW(qp.addAttractingPoint({2, Eigen::Vector3d::Zero(), 0.0, 0.1}), std::invalid_argument);
  EXPECT_THROW(qp.addAttractingPoint({0, Eigen::Vector3d::Zero(), 0.3, 0.1}), std::invalid_argument);
  EXPECT_THROW(qp.fixJunctionPosition(0, Eigen::Vector3d::Zero()), std::invalid_argument);
  EXPECT_THROW(qp.scaleDurations(0.0), std::invalid_argument);
  EXPECT_THROW(qp.setStartState({Eigen::Vector3d::Constant(NAN), Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()}),
               std::invalid_argument);
}

}  // namespace

// The normal push: an attracting point made for a colliding point ends up `normal_push_m` clear of
// the obstacle along its outward direction (here P_r = P_c, so the mirror alone would not move it);
// without a world the rule is the mirror alone.
TEST(SplineQP, NormalPushMovesAttractingPointsOutOfTheObstacle) {
  collision::WorldOptions wo;
  wo.robot_radius = 0.3;
  const collision::World world(collision::Bounds{Eigen::Vector3d(-3, -2, -3), Eigen::Vector3d(3, 3, 3)},
                               {collision::Obstacle::box(Eigen::Vector3d(0, 1.0, 0), Eigen::Vector3d(4, 1, 4))}, wo);
  // A straight piece along x at y = 0.35: 0.15 m from the face y = 0.5, 0.15 m inside the robot's reach.
  core::PolySegment s;
  s.duration = 2.0;
  s.coeffs.setZero();
  s.coeffs(0, 0) = -1.0;
  s.coeffs(0, 1) = 1.0;
  s.coeffs(1, 0) = 0.35;
  const core::PiecewiseTrajectory traj({s});
  collision::CollisionInterval c;
  c.t_entry = 0.9;
  c.t_exit = 0.9;
  c.p_entry = c.p_exit = traj.position(0.9);
  for (const double push : {0.0, 0.15}) {
    SplineQP qp;
    qp.reset(traj);
    ASSERT_EQ(optimization::addMirroredPoints(traj, {c}, traj.segments(), 0.2, 0.02, qp, {true, true, &world, push}),
              1);
    const Eigen::Vector3d p = qp.attractingPoints().front().position;
    const Eigen::Vector3d expected(-0.1, 0.35 - (push > 0.0 ? push + 0.15 : 0.0), 0.0);
    EXPECT_LT((p - expected).norm(), 1e-9) << "push " << push << ": " << p.transpose();
    if (push > 0.0) {
      EXPECT_NEAR(world.clearance(p), push, 1e-9);
    }
  }
}
