#pragma once
// State propagation of the triple integrator under constant jerk, exact in closed form (no ODE
// solver), and the analytic steer as a method of its own.
//
// canSteer() stays false: OMPL 1.5.2's SteeredControlSampler would replay one constant control
// step by step, which is wrong for the quadratic-in-time jerk of the BVP solution, and would
// silently change the native control planners. Our planners call analyticSteer() directly.

#include <ompl/control/SpaceInformation.h>
#include <ompl/control/StatePropagator.h>

#include "ompl_kino_ro/dynamics/bvp_steer.h"

namespace ompl_kino_ro::adapters {

class TripleIntegratorPropagator : public ::ompl::control::StatePropagator {
 public:
  /// `rho`: time weight of J = ∫(ρ + ½|j|²)dt used by analyticSteer().
  TripleIntegratorPropagator(::ompl::control::SpaceInformation* si, double rho = dynamics::kDefaultRho);

  /// Exact: x(t + duration) under constant jerk = control (m/s^3). state and result may alias.
  /// A negative duration propagates backward (also exact).
  void propagate(const ::ompl::base::State* state, const ::ompl::control::Control* control, double duration,
                 ::ompl::base::State* result) const override;
  bool canPropagateBackward() const override { return true; }
  bool canSteer() const override { return false; }

  /// The optimal-time BVP between two states (fully constrained, bvp_steer.h). Not OMPL's steer().
  dynamics::SteerResult analyticSteer(const ::ompl::base::State* from, const ::ompl::base::State* to) const;

  double rho() const { return rho_; }
  void setRho(double rho);

 private:
  double rho_;
};

}  // namespace ompl_kino_ro::adapters
