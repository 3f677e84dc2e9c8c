#pragma once
// The optimization objective J = ∫(ρ + ½|j|²)dt (paper Eq. 2).
// The paper's "cost/100" column equals J/ρ with ρ = 50.
//
// OMPL's base objective is state-to-state: motionCost(s1, s2) is the optimal steer cost J*(s1 -> s2)
// (fully constrained BVP, bvp_steer.h), which is what control::SST uses; it is not symmetric.
// The unconstrained J* is also a lower bound on the cost of any feasible trajectory between the two
// states, so it doubles as the (admissible) motion-cost heuristic.

#include <ompl/base/OptimizationObjective.h>
#include <ompl/control/PathControl.h>

#include "ompl_kino_ro/core/piecewise_trajectory.h"
#include "ompl_kino_ro/dynamics/trajectory_cost.h"

namespace ompl_kino_ro::adapters {

class TimeJerkObjective : public ::ompl::base::OptimizationObjective {
 public:
  /// rho > 0 (cost units per second); throws std::invalid_argument otherwise.
  TimeJerkObjective(const ::ompl::base::SpaceInformationPtr& si, double rho = dynamics::kDefaultRho);

  double rho() const { return rho_; }

  ::ompl::base::Cost stateCost(const ::ompl::base::State* s) const override;
  /// J* of the optimal BVP from s1 to s2 (+inf if no optimum within 100 s).
  ::ompl::base::Cost motionCost(const ::ompl::base::State* s1, const ::ompl::base::State* s2) const override;
  ::ompl::base::Cost motionCostHeuristic(const ::ompl::base::State* s1, const ::ompl::base::State* s2) const override;
  bool isSymmetric() const override { return false; }

  /// J of an exact trajectory: ρT + ½∫|j|².
  double trajectoryCost(const core::PiecewiseTrajectory& t) const;
  /// J of a PathControl with piecewise-constant jerk controls: Σ (ρ + ½|u_k|²) dur_k.
  double pathControlCost(const ::ompl::control::PathControl& p) const;

 private:
  double rho_;
};

/// Σ (ρ + ½|u_k|²) dur_k for a PathControl whose controls are 3-D jerks.
double pathControlCost(const ::ompl::control::PathControl& p, double rho);

}  // namespace ompl_kino_ro::adapters
