#pragma once
// Internal: a limit repair without a re-solve, for trajectories that start and end at rest.
//
// p̃(t) = p(t / s) on [0, s T] is the same curve traversed s times slower: every point of it is a
// point of p, so a trajectory certified free stays free, and |v|, |a|, |j| shrink by s, s², s³.
// Its boundary velocities and accelerations shrink too, which keeps them only when they are zero:
// at rest at both ends (the usual planning queries) the boundary states are unchanged. Elsewhere
// (moving boundary states) this does not apply and the refiners enlarge durations and re-solve
// (paper §III-B), as the paper does.

#include "ompl_kino_ro/core/piecewise_trajectory.h"
#include "ompl_kino_ro/dynamics/triple_integrator.h"

namespace ompl_kino_ro::optimization {

/// |v| and |a| at both ends at most this (m/s, m/s²): "at rest".
inline constexpr double kAtRestTolerance = 1e-9;

/// If `t` starts and ends at rest, replaces it by p(t / s) with the smallest s >= 1 that meets
/// `limits` (exact maxima, times a 1e-6 relative margin) and returns true iff the result is within
/// the limits (dynamics::withinLimits). Otherwise (moving ends, empty or non-finite `t`, or the
/// scaled result still over the limits) leaves `t` unchanged and returns false.
bool timeScaleAtRest(core::PiecewiseTrajectory& t, const dynamics::DynamicLimits& limits);

}  // namespace ompl_kino_ro::optimization
