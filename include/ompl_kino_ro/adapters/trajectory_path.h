#pragma once
// The solution type of our planners: an ompl::control::PathControl that also keeps the exact
// piecewise-quintic trajectory.
//
// The PathControl part is one jerk control per propagation step dt (the SpaceInformation's
// propagation step size): u_k = (a(t_{k+1}) - a(t_k))/dt, the step average of the exact jerk, plus
// a state feedback toward the exact trajectory that keeps the re-propagated states within a few 1e-5 m
// of it (open-loop averaging drifts by ~4e-4 m over 5 s). The states are produced by the
// SpaceInformation's own propagation, so PathControl::check() passes. The last step ends at
// ceil(T/dt)·dt >= T; past T the reference continues with zero jerk (for a goal at rest it stays
// put). The exact segments are authoritative: use trajectory() for anything quantitative.

#include <ompl/control/PathControl.h>

#include "ompl_kino_ro/core/piecewise_trajectory.h"
#include "ompl_kino_ro/dynamics/trajectory_cost.h"

namespace ompl_kino_ro::adapters {

class TrajectoryPath : public ::ompl::control::PathControl {
 public:
  /// `si` must be a control::SpaceInformation whose state space is the 9-D triple integrator and
  /// whose control space is 3-D jerk. `rho` is used by cost(). Throws std::invalid_argument for an
  /// empty or non-finite trajectory.
  TrajectoryPath(const ::ompl::control::SpaceInformationPtr& si, core::PiecewiseTrajectory trajectory,
                 double rho = dynamics::kDefaultRho);

  const core::PiecewiseTrajectory& trajectory() const { return trajectory_; }
  const std::vector<core::PolySegment>& segments() const { return trajectory_.segments(); }
  double rho() const { return rho_; }

  /// J = ρT + ½∫|j|² of the exact trajectory (PathControl::cost() is unimplemented in 1.5.2).
  /// If `opt` is a TimeJerkObjective its ρ is used, otherwise this path's ρ.
  ::ompl::base::Cost cost(const ::ompl::base::OptimizationObjectivePtr& opt) const override;
  /// Duration of the exact trajectory (s), the PathControl convention (sum of durations).
  double length() const override;
  /// The exact segments with their coefficients, then the PathControl states.
  void print(std::ostream& out) const override;

 private:
  core::PiecewiseTrajectory trajectory_;
  double rho_;
};

/// The exact trajectory of any PathControl with 3-D jerk controls (one cubic segment per control:
/// constant jerk from the stored state). For a TrajectoryPath, use trajectory() instead.
core::PiecewiseTrajectory toTrajectory(const ::ompl::control::PathControl& path);

}  // namespace ompl_kino_ro::adapters
