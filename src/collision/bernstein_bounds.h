#pragma once
// Internal: conservative bounds on a polynomial segment from its Bernstein control points.
//
// On [t0, t1], write a polynomial of degree n in tau = (t - t0) / (t1 - t0) in the Bernstein
// basis: the curve is a convex combination of its control points b_j, so it stays in their
// convex hull. Hence max |v(t)| <= max_j |b_j| (the norm is convex), and the position stays in the
// axis-aligned box of the position control points. Power -> Bernstein:
// b_j = sum_{i <= j} C(j, i) / C(n, i) alpha_i, with alpha_i the coefficients in tau.

#include "ompl_kino_ro/collision/world.h"
#include "ompl_kino_ro/core/piecewise_trajectory.h"

namespace ompl_kino_ro::collision::detail {

/// An upper bound (m/s) on |velocity| over local times [t0, t1] of the segment.
double speedBound(const core::PolySegment& s, double t0, double t1);

/// True if the position control points over [0, T] all lie in the bounds (so does the segment).
bool hullInsideBounds(const core::PolySegment& s, const Bounds& b);

/// The coefficients of the segment in normalized time tau = t / T (column i times T^i).
core::PolySegment::Coefficients normalizedCoefficients(const core::PolySegment& s);

/// The 6 position control points (columns) over [u, w] of the curve with normalized coefficients
/// `scaled` (0 <= u <= w <= 1).
core::PolySegment::Coefficients controlPoints(const core::PolySegment::Coefficients& scaled, double u, double w);

}  // namespace ompl_kino_ro::collision::detail
