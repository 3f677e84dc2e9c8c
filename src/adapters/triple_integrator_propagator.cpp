#include "ompl_kino_ro/adapters/triple_integrator_propagator.h"

#include <ompl/control/spaces/RealVectorControlSpace.h>
#include <cmath>
#include <stdexcept>

#include "ompl_kino_ro/adapters/triple_integrator_state_space.h"

namespace ompl_kino_ro::adapters {

namespace ob = ::ompl::base;
namespace oc = ::ompl::control;

TripleIntegratorPropagator::TripleIntegratorPropagator(oc::SpaceInformation* si, double rho)
    : oc::StatePropagator(si), rho_(rho) {
  setRho(rho);
}

void TripleIntegratorPropagator::setRho(double rho) {
  if (!(rho > 0 && std::isfinite(rho))) throw std::invalid_argument("TripleIntegratorPropagator: rho must be > 0");
  rho_ = rho;
}

void TripleIntegratorPropagator::propagate(const ob::State* state, const oc::Control* control, double duration,
                                           ob::State* result) const {
  // Read everything before writing: state and result may alias (SpaceInformation::propagate).
  const dynamics::KinoState x = toKinoState(state);
  const double* u = control->as<oc::RealVectorControlSpace::ControlType>()->values;
  fromKinoState(dynamics::propagate(x, Eigen::Vector3d(u[0], u[1], u[2]), duration), result);
}

dynamics::SteerResult TripleIntegratorPropagator::analyticSteer(const ob::State* from, const ob::State* to) const {
  dynamics::SteerOptions o;
  o.rho = rho_;
  return dynamics::steer(toKinoState(from), toKinoState(to), o);
}

}  // namespace ompl_kino_ro::adapters
