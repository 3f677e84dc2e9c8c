#pragma once
// State validity backed by the world: a state (p, v, a) is valid iff it lies inside the state
// space's bounds, |v| <= v_max, |a| <= a_max (Euclidean norms) and the robot sphere at p is free
// (collision::World::isFree, fast and exact). clearance() is the exact FCL clearance of the position,
// so Benchmark's "solution clearance" column is meaningful.
//
// Bounds are checked explicitly: OMPL 1.5.2 propagation never enforces them, and out-of-bounds
// states in native trees trip assertions in Debian's libompl.

#include <ompl/base/StateValidityChecker.h>
#include <memory>

#include "ompl_kino_ro/collision/world.h"
#include "ompl_kino_ro/dynamics/triple_integrator.h"

namespace ompl_kino_ro::adapters {

class WorldValidityChecker : public ::ompl::base::StateValidityChecker {
 public:
  WorldValidityChecker(const ::ompl::base::SpaceInformationPtr& si, std::shared_ptr<const collision::World> world,
                       const dynamics::DynamicLimits& limits);

  bool isValid(const ::ompl::base::State* state) const override;
  /// Exact clearance (m) of the robot sphere at the state's position; <= 0 in collision.
  double clearance(const ::ompl::base::State* state) const override;

  const std::shared_ptr<const collision::World>& world() const { return world_; }
  const dynamics::DynamicLimits& limits() const { return limits_; }

 private:
  std::shared_ptr<const collision::World> world_;
  dynamics::DynamicLimits limits_;
};

}  // namespace ompl_kino_ro::adapters
