#pragma once
// Exact maxima of |v(t)|, |a(t)|, |j(t)| on a segment (Euclidean norms), and the limit test.
//
// max |v| over [0,T]: candidates are 0, T and the roots of d/dt |v|² = 2 v·a (degree 7),
// likewise a·j (degree 5) for |a| and j·s (degree 3) for |j|. No sampling.
// The limit test decides by Bernstein subdivision: a derivative curve lies in the convex hull of
// its Bernstein control points (all inside the ball |x| <= limit: within), and its end control
// points are curve points (one outside: violated); otherwise the piece is split (de Casteljau) at
// the parameter of its largest control point -- the split point, a curve point near the maximum,
// is tested too -- at most 6 levels deep, and only a piece still undecided then (its maximum
// within ~1e-3 of the limit) gets the exact maximum. The answer is therefore the exact one,
// withinLimits(s, l) == (maxDerivativeNorm(s, k) <= limit_k for k = 1, 2, 3), up to rounding at
// exact ties. A value on the limit counts as within (the authors' code counts it as a
// violation: docs/reference.md §0.3).
//
// Input: a segment duration must be >= 0 and a limit >= 0 (+inf disables that limit); otherwise
// std::invalid_argument. A segment with a non-finite coefficient is never within limits, and
// its maxima are NaN.

#include "ompl_kino_ro/core/piecewise_trajectory.h"
#include "ompl_kino_ro/dynamics/triple_integrator.h"

namespace ompl_kino_ro::dynamics {

struct SegmentMaxima {
  double max_speed = 0.0;  ///< m/s
  double max_acc = 0.0;    ///< m/s^2
  double max_jerk = 0.0;   ///< m/s^3
};

/// Exact max of |d^order p / dt^order| over [0, T], order 1 (v), 2 (a) or 3 (j).
double maxDerivativeNorm(const core::PolySegment& s, int order);

SegmentMaxima segmentMaxima(const core::PolySegment& s);
SegmentMaxima trajectoryMaxima(const core::PiecewiseTrajectory& t);

/// True iff max |v| <= v_max, max |a| <= a_max and max |j| <= j_max on the whole segment.
bool withinLimits(const core::PolySegment& s, const DynamicLimits& limits);
bool withinLimits(const core::PiecewiseTrajectory& t, const DynamicLimits& limits);

}  // namespace ompl_kino_ro::dynamics
