#pragma once
// The 9-D state space of the triple integrator, x = (p, v, a), as an OMPL state space
//.
//
// Layout of a state's values: [0..2] position (m), [3..5] velocity (m/s), [6..8] acceleration
// (m/s^2), world frame. The bounds are a per-coordinate box (position = scene bounds, v and a per
// axis within ±limit); the Euclidean norm limits |v| <= v_max, |a| <= a_max are enforced by the
// validity checker, not by satisfiesBounds(), so OMPL's uniform sampler stays consistent with the
// bounds (sanityChecks() passes).

#include <ompl/base/spaces/RealVectorStateSpace.h>

#include "ompl_kino_ro/collision/world.h"
#include "ompl_kino_ro/dynamics/triple_integrator.h"

namespace ompl_kino_ro::adapters {

class TripleIntegratorStateSpace : public ::ompl::base::RealVectorStateSpace {
 public:
  /// Weights of the metric: d = sqrt(|dp|^2 + w_v |dv|^2 + w_a |da|^2). w_v in s^2, w_a in s^4.
  struct Weights {
    double velocity = 0.25;        ///< (0.5 s)^2: 1 m/s of velocity error counts as 0.5 m
    double acceleration = 0.0625;  ///< (0.25 s^2)^2: 1 m/s^2 counts as 0.25 m
  };

  TripleIntegratorStateSpace();
  explicit TripleIntegratorStateSpace(const Weights& weights);

  /// Sets the position box to `bounds` and the velocity / acceleration boxes to ±v_max / ±a_max
  /// per axis. Throws std::invalid_argument for an empty box or invalid limits.
  void setBounds(const collision::Bounds& bounds, const dynamics::DynamicLimits& limits);
  using ::ompl::base::RealVectorStateSpace::setBounds;

  const Weights& weights() const { return weights_; }

  /// Weighted Euclidean distance (a metric, so OMPL's GNAT works).
  double distance(const ::ompl::base::State* a, const ::ompl::base::State* b) const override;
  /// Diameter of the bounds box under the weighted metric (consistent with distance()).
  double getMaximumExtent() const override;
  /// The default projection is the position (cell size 1/20 of the smallest position extent, at
  /// least 0.25 m); the 1.5.2 default would be a random linear mix of p, v and a.
  void registerProjections() override;

 private:
  Weights weights_;
};

/// Reads a state of a TripleIntegratorStateSpace (or any RealVectorStateSpace of dimension 9).
dynamics::KinoState toKinoState(const ::ompl::base::State* s);
/// Writes x into s (9 values).
void fromKinoState(const dynamics::KinoState& x, ::ompl::base::State* s);

}  // namespace ompl_kino_ro::adapters
