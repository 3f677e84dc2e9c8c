#include "ompl_kino_ro/adapters/jerk_ball_control_sampler.h"

#include <ompl/control/spaces/RealVectorControlSpace.h>
#include <stdexcept>
#include <vector>

namespace ompl_kino_ro::adapters {

JerkBallControlSampler::JerkBallControlSampler(const ::ompl::control::ControlSpace* space, double j_max)
    : ::ompl::control::ControlSampler(space), j_max_(j_max) {
  if (space == nullptr || space->getDimension() != 3)
    throw std::invalid_argument("JerkBallControlSampler: needs a 3-D control space");
  if (!(j_max > 0.0)) throw std::invalid_argument("JerkBallControlSampler: j_max must be > 0");
}

void JerkBallControlSampler::sample(::ompl::control::Control* control) {
  std::vector<double> jerk(3);
  rng_.uniformInBall(j_max_, jerk);
  auto* values = control->as<::ompl::control::RealVectorControlSpace::ControlType>()->values;
  for (int k = 0; k < 3; ++k) values[k] = jerk[static_cast<std::size_t>(k)];
}

}  // namespace ompl_kino_ro::adapters
