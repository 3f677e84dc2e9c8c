#include "ompl_kino_ro/adapters/time_jerk_objective.h"

#include <ompl/control/spaces/RealVectorControlSpace.h>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "ompl_kino_ro/adapters/triple_integrator_state_space.h"
#include "ompl_kino_ro/dynamics/bvp_steer.h"

namespace ompl_kino_ro::adapters {

namespace ob = ::ompl::base;
namespace oc = ::ompl::control;

TimeJerkObjective::TimeJerkObjective(const ob::SpaceInformationPtr& si, double rho)
    : ob::OptimizationObjective(si), rho_(rho) {
  if (!(rho > 0 && std::isfinite(rho))) throw std::invalid_argument("TimeJerkObjective: rho must be finite and > 0");
  description_ = "Time-jerk J = integral of (rho + 0.5 |jerk|^2) dt";
}

ob::Cost TimeJerkObjective::stateCost(const ob::State*) const { return identityCost(); }

ob::Cost TimeJerkObjective::motionCost(const ob::State* s1, const ob::State* s2) const {
  dynamics::SteerOptions o;
  o.rho = rho_;
  const dynamics::SteerResult r = dynamics::steerCost(toKinoState(s1), toKinoState(s2), o);
  if (r.status == dynamics::SteerStatus::kOk || r.status == dynamics::SteerStatus::kIdenticalStates)
    return ob::Cost(r.cost);
  return infiniteCost();
}

ob::Cost TimeJerkObjective::motionCostHeuristic(const ob::State* s1, const ob::State* s2) const {
  return motionCost(s1, s2);
}

double TimeJerkObjective::trajectoryCost(const core::PiecewiseTrajectory& t) const {
  return dynamics::trajectoryCost(t, rho_);
}

double TimeJerkObjective::pathControlCost(const oc::PathControl& p) const { return adapters::pathControlCost(p, rho_); }

double pathControlCost(const oc::PathControl& p, double rho) {
  double J = 0.0;
  for (unsigned i = 0; i < p.getControlCount(); ++i) {
    const double* u = p.getControl(i)->as<oc::RealVectorControlSpace::ControlType>()->values;
    const double dur = p.getControlDuration(i);
    J += (rho + 0.5 * (u[0] * u[0] + u[1] * u[1] + u[2] * u[2])) * dur;
  }
  return J;
}

}  // namespace ompl_kino_ro::adapters
