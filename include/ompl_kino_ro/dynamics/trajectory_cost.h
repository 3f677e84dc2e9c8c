#pragma once
// The cost every part of the library optimizes and reports: J = ∫(ρ + ½|j|²)dt = ρT + ½∫|j|²
// (paper "Integrating Fast Regional Optimization into Sampling-based Kinodynamic Planning for
// Multirotor Flight", Eq. 2). J/ρ = T + ∫|j|²/(2ρ) (s); with ρ = 50 it equals the paper's
// "cost/100" column. One home for the formula and for the default ρ.

#include "ompl_kino_ro/core/piecewise_trajectory.h"

namespace ompl_kino_ro::dynamics {

/// The default time weight ρ (cost units per second): the paper's value.
inline constexpr double kDefaultRho = 50.0;

/// J = ρT + ½∫|j|² of one segment.
double segmentCost(const core::PolySegment& s, double rho);
/// J = ρT + ½∫|j|² of a trajectory (the sum over its segments).
double trajectoryCost(const core::PiecewiseTrajectory& t, double rho);

}  // namespace ompl_kino_ro::dynamics
