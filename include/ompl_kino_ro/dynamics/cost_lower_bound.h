#pragma once
// Lower bounds on the cost J = ∫(ρ + ½|j|²)dt of every trajectory that joins two states within
// the dynamic limits: admissible heuristics for the search planners.
//
// Two facts combine:
//  - a duration bound T_lb: the projection of the motion on the unit vector u from start to goal
//    position is a 1-D motion with |ẋ| <= v_max and |ẍ| <= a_max (|v·u| <= |v|, |a·u| <= |a|),
//    so the trajectory lasts at least the minimum time of that double integrator (a bang-bang
//    profile with a speed cap, closed form); the velocity change needs |Δv| / a_max as well;
//  - at a fixed duration T the least jerk energy is the minimum-jerk quintic's E(T), so a
//    trajectory of duration T costs at least J(T) = ρT + ½E(T) (bvp_steer.h).
// Hence J >= min over T >= T_lb of J(T). Where the unconstrained optimum τ* already lasts T_lb or
// more this is J* itself; otherwise (the common case for long distances, where the unconstrained
// optimum flies far faster than v_max) it is J at T_lb or at a stationary point beyond it. The
// jerk limit and the start acceleration are ignored, which keeps the bound valid, only looser.

#include "ompl_kino_ro/dynamics/triple_integrator.h"

namespace ompl_kino_ro::dynamics {

/// Minimum time (s) of the 1-D double integrator from position 0 at speed s0 to position
/// `distance` at speed s1 with |speed| <= v_max and |acceleration| <= a_max (speeds clamped to
/// ±v_max). Throws std::invalid_argument unless v_max, a_max > 0 and every input is finite.
double minimumTime1D(double distance, double s0, double s1, double v_max, double a_max);

/// T_lb: no trajectory from `from` to `to` within `limits` (v, a) lasts less.
double minimumDurationLowerBound(const KinoState& from, const KinoState& to, const DynamicLimits& limits);

/// min over T >= T_lb of J(T) for J = ρT + ½E(T) (fully constrained ends): a lower bound on the
/// cost of every trajectory from `from` to `to` within `limits`, never below the unconstrained
/// optimal steer cost J*. For T beyond max_duration_s the bound ρT is used. 0 for identical states.
/// Throws std::invalid_argument for a non-finite state, ρ <= 0 or invalid limits.
double costLowerBound(const KinoState& from, const KinoState& to, double rho, const DynamicLimits& limits,
                      double max_duration_s = 100.0);

/// min over T >= t_lb of J(T) (ρT beyond max_duration_s): the cost bound for a duration bound
/// known otherwise. costLowerBound() is this with t_lb = minimumDurationLowerBound(). Throws
/// std::invalid_argument for a non-finite state, ρ <= 0 or t_lb < 0 or not finite.
double costLowerBoundForDuration(const KinoState& from, const KinoState& to, double rho, double t_lb,
                                 double max_duration_s = 100.0);

}  // namespace ompl_kino_ro::dynamics
