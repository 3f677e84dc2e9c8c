#pragma once
// Exact maxima of |v(t)|, |a(t)|, |j(t)| on a segment (Euclidean norms), and the limit test.
//
// max |v| over [0,T]: candidates are 0, T and the roots of d/dt |v|² = 2 v·a (degree 7),
// likewise a·j (degree 5) for |a| and j·s (degree 3) for |j|. No sampling.
// The limit test first tries a conservative bound (the convex hull of the Bernstein control
// points of each derivative contains the curve, so max |b_i| bounds max |v|); only when the
// bound does not decide it computes the exact maximum.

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
