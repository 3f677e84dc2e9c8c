#pragma once
// Internal (Base 3): a uniform cubic B-spline in 3-D, its end conditions, its fit to a trajectory
// and its conversion to our piecewise polynomials.
//
// Control points Q_0 .. Q_{N-1}, knot span dt (s), M = N - 3 spans. Span s (global times
// [s dt, (s + 1) dt]) depends on Q_s .. Q_{s+3}; with u = t / dt its position is
//   p(u) = [1 u u^2 u^3] B [Q_s Q_{s+1} Q_{s+2} Q_{s+3}]^T,
//   B = 1/6 [[1, 4, 1, 0], [-3, 0, 3, 0], [3, -6, 3, 0], [-1, 3, -3, 1]],
// so at the span's start p = (Q_s + 4 Q_{s+1} + Q_{s+2}) / 6, v = (Q_{s+2} - Q_s) / (2 dt),
// a = (Q_s - 2 Q_{s+1} + Q_{s+2}) / dt^2, and the jerk on the span is the constant
// (Q_{s+3} - 3 Q_{s+2} + 3 Q_{s+1} - Q_s) / dt^3. The curve is C2 across spans and each span lies
// in the convex hull of its four control points (likewise its velocity and acceleration in the
// hulls of the difference points (Q_{i+1} - Q_i) / dt and (Q_{i+2} - 2 Q_{i+1} + Q_i) / dt^2).
//
// @par External documentation
// K. Qin, "General matrix representations for B-splines", The Visual Computer 16 (2000) (the
// matrix B); B. Zhou et al., "Robust and Efficient Quadrotor Trajectory Generation for Fast
// Autonomous Flight", RA-L 2019 (B-spline trajectory optimization).

#include <Eigen/Core>
#include <array>
#include <vector>

#include "ompl_kino_ro/core/piecewise_trajectory.h"
#include "ompl_kino_ro/dynamics/triple_integrator.h"

namespace ompl_kino_ro::optimization::detail {

/// Control points fixed by one end state: 3 (the first three, or the last three in order).
constexpr int kBoundaryControlPoints = 3;
/// Fewest spans with a free control point: M = 4 gives N = 7 points, 6 of them fixed by the ends.
constexpr int kMinSpans = 4;

struct UniformBspline {
  double knot_span_s = 0.0;
  std::vector<Eigen::Vector3d> control_points;

  int spans() const { return static_cast<int>(control_points.size()) - 3; }
  double duration() const { return spans() * knot_span_s; }
};

/// The three control points that give the spline position p, velocity v and acceleration a at its
/// start, for knot span dt: Q_1 = p - a dt^2 / 6, Q_0 = Q_1 + a dt^2 / 2 - v dt,
/// Q_2 = Q_1 + a dt^2 / 2 + v dt (the inverse of the span-start formulas above).
std::array<Eigen::Vector3d, kBoundaryControlPoints> startControlPoints(const dynamics::KinoState& s, double dt);
/// The last three control points (Q_{N-3}, Q_{N-2}, Q_{N-1}) for the end state: the start rule
/// on the time-reversed curve (velocity negated).
std::array<Eigen::Vector3d, kBoundaryControlPoints> endControlPoints(const dynamics::KinoState& s, double dt);

/// Sets the first and last three control points of `b` (which must have >= 6) from the end
/// states at b.knot_span_s. Returns the largest change of any of them (m).
double imposeEndStates(UniformBspline& b, const dynamics::KinoState& start, const dynamics::KinoState& end);

/// The spline with `spans` spans (>= kMinSpans) over the duration of `t`: end conditions from t's
/// start and end states (imposeEndStates), free control points Q_3 .. Q_{N-4} by least squares
/// on the positions at the internal knots, p(s dt) = t(s dt) for s = 1 .. M - 1 (two more
/// equations than unknowns; knots 0 and M hold exactly by the end conditions). Throws
/// std::invalid_argument for an empty t or spans < kMinSpans.
UniformBspline fitUniformBspline(const core::PiecewiseTrajectory& t, int spans);

/// One polynomial segment per span (degree 3; c4 = c5 = 0), duration knot_span_s each: the same
/// curve, so position, velocity, acceleration and jerk agree to rounding.
core::PiecewiseTrajectory toPiecewiseTrajectory(const UniformBspline& b);

}  // namespace ompl_kino_ro::optimization::detail
