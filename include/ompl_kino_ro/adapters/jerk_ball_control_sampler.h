#pragma once
// The control sampler of OMPL's own control planners (RRT, SST, KPIECE1, EST, PDST) on our setups:
// a jerk drawn uniformly from the ball |j| <= j_max, the limit the problem states on the Euclidean
// norm. OMPL's default sampler draws from the control space's per-axis box; a box inside the ball
// (half-width j_max/√3) would leave out 63 % of the admissible jerks, a box around it would propose
// infeasible ones. makeSetup() installs this sampler (the control bounds are the ball's bounding box).

#include <ompl/control/ControlSampler.h>

namespace ompl_kino_ro::adapters {

class JerkBallControlSampler : public ::ompl::control::ControlSampler {
 public:
  /// `space` must be a 3-D RealVectorControlSpace; j_max > 0 (m/s³).
  JerkBallControlSampler(const ::ompl::control::ControlSpace* space, double j_max);
  void sample(::ompl::control::Control* control) override;

 private:
  double j_max_;
};

}  // namespace ompl_kino_ro::adapters
