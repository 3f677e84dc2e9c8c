#include "ompl_kino_ro/dynamics/trajectory_cost.h"

namespace ompl_kino_ro::dynamics {

double segmentCost(const core::PolySegment& s, double rho) { return rho * s.duration + 0.5 * s.jerkIntegral(); }

double trajectoryCost(const core::PiecewiseTrajectory& t, double rho) {
  return rho * t.duration() + 0.5 * t.jerkIntegral();
}

}  // namespace ompl_kino_ro::dynamics
