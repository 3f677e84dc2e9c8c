#include "ompl_kino_ro/adapters/world_validity_checker.h"

#include <ompl/base/SpaceInformation.h>
#include <stdexcept>

#include "ompl_kino_ro/adapters/triple_integrator_state_space.h"

namespace ompl_kino_ro::adapters {

namespace ob = ::ompl::base;

WorldValidityChecker::WorldValidityChecker(const ob::SpaceInformationPtr& si,
                                           std::shared_ptr<const collision::World> world,
                                           const dynamics::DynamicLimits& limits)
    : ob::StateValidityChecker(si), world_(std::move(world)), limits_(limits) {
  if (!world_) throw std::invalid_argument("WorldValidityChecker: null world");
  if (!limits_.isValid()) throw std::invalid_argument("WorldValidityChecker: invalid dynamic limits");
  specs_.clearanceComputationType = ob::StateValidityCheckerSpecs::EXACT;
}

bool WorldValidityChecker::isValid(const ob::State* state) const {
  if (!si_->satisfiesBounds(state)) return false;
  const dynamics::KinoState x = toKinoState(state);
  if (!x.isFinite()) return false;
  if (x.v.squaredNorm() > limits_.v_max * limits_.v_max || x.a.squaredNorm() > limits_.a_max * limits_.a_max)
    return false;
  return world_->isFree(x.p);
}

double WorldValidityChecker::clearance(const ob::State* state) const {
  return world_->clearanceExact(toKinoState(state).p);
}

}  // namespace ompl_kino_ro::adapters
