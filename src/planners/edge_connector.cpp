#include "planners/edge_connector.h"

#include <limits>

#include "ompl_kino_ro/dynamics/derivative_limits.h"
#include "ompl_kino_ro/dynamics/time_enlargement.h"
#include "ompl_kino_ro/dynamics/trajectory_cost.h"

#include "ompl_kino_ro/optimization/regional_optimizer.h"

namespace ompl_kino_ro::planners {

namespace {
// An optimized edge must start and end at the colliding edge's states to this tolerance (m, m/s, m/s²).
constexpr double kEndStateTolerance = 1e-6;
}  // namespace

EdgeConnector::EdgeConnector(std::shared_ptr<const collision::World> world, const EdgeOptions& options, bool regional)
    : world_(std::move(world)), options_(options), checker_(world_) {
  if (regional) {
    optimizer_ =
        std::make_unique<optimization::RegionalOptimizer>(world_, options.limits, options.rho, options.regional);
  }
}

EdgeConnector::~EdgeConnector() = default;

bool EdgeConnector::regionalAvailable() const { return optimizer_ != nullptr; }

double EdgeConnector::steerCost(const dynamics::KinoState& a, const dynamics::KinoState& b) {
  ++counters_.steer_cost_calls;
  dynamics::SteerOptions so;
  so.rho = options_.rho;
  so.max_duration_s = options_.max_duration_s;
  const dynamics::SteerResult r = dynamics::steerCost(a, b, so);
  if (r.status == dynamics::SteerStatus::kOk) return r.cost;
  if (r.status == dynamics::SteerStatus::kIdenticalStates) return 0.0;
  return std::numeric_limits<double>::infinity();
}

ConnectOutcome EdgeConnector::connect(const dynamics::KinoState& a, const dynamics::KinoState& b, Edge& out,
                                      core::PolySegment* colliding) {
  ++counters_.steer_calls;
  dynamics::SteerOptions so;
  so.rho = options_.rho;
  so.max_duration_s = options_.max_duration_s;
  dynamics::SteerResult r = dynamics::steer(a, b, so);
  if (!r.ok()) return ConnectOutcome::kNoSteer;
  if (!dynamics::withinLimits(r.segment, options_.limits)) {
    if (!options_.time_enlargement) return ConnectOutcome::kLimits;
    if (!dynamics::enlargeUntilFeasible(a, b, so, options_.limits, dynamics::TimeEnlargementOptions{}, r))
      return ConnectOutcome::kLimits;
  }
  ++counters_.collision_checks;
  if (!checker_.isFree(r.segment)) {
    if (colliding) *colliding = r.segment;
    return ConnectOutcome::kCollision;
  }
  out.trajectory = core::PiecewiseTrajectory({r.segment});
  // The trajectory's own J, not the steer's closed form: on edges of a few ms the two differ by
  // ~1e-5 relative, and a tree cost must be what its edges' trajectories cost.
  out.cost = dynamics::trajectoryCost(out.trajectory, options_.rho);
  out.regional = false;
  return ConnectOutcome::kFeasible;
}

bool EdgeConnector::mayOptimize(const core::PolySegment& colliding,
                                const optimization::NeedOptimizeOptions& gates) const {
  if (!optimizer_) return false;
  const double d = (colliding.position(colliding.duration) - colliding.position(0.0)).norm();
  return d > gates.min_distance_m && d < gates.max_distance_m;
}

bool EdgeConnector::eligible(const core::PolySegment& colliding, const optimization::NeedOptimizeOptions& gates,
                             std::vector<collision::CollisionInterval>& intervals) {
  intervals.clear();
  if (!mayOptimize(colliding, gates)) return false;
  ++counters_.collision_checks;
  intervals = checker_.collisionIntervals(colliding);
  if (intervals.empty() || !optimization::worthOptimizing(colliding, intervals, gates)) return false;
  ++counters_.ro_eligible;
  return true;
}

bool EdgeConnector::regionalConnect(const core::PolySegment& colliding,
                                    const std::vector<collision::CollisionInterval>& intervals, Edge& out,
                                    const std::function<bool()>& should_stop) {
  if (!optimizer_) return false;
  ++counters_.ro_calls;
  const optimization::RegionalResult res = optimizer_->optimize(colliding, intervals, should_stop);
  counters_.ro_qp_solves += static_cast<unsigned long>(res.iterations);
  if (!res.success || res.trajectory.empty()) return false;
  // The optimizer's own checks are not trusted blindly: same ends, then the tests of a direct edge.
  const auto same = [](const dynamics::KinoState& x, const dynamics::KinoState& y) {
    return dynamics::statesClose(x, y, kEndStateTolerance);
  };
  const auto& first = res.trajectory.segments().front();
  const auto& last = res.trajectory.segments().back();
  if (!same(dynamics::stateAt(first, 0.0), dynamics::stateAt(colliding, 0.0)) ||
      !same(dynamics::stateAt(last, last.duration), dynamics::stateAt(colliding, colliding.duration)))
    return false;
  if (!dynamics::withinLimits(res.trajectory, options_.limits)) return false;
  ++counters_.collision_checks;
  if (!checker_.isFree(res.trajectory)) return false;
  out.trajectory = res.trajectory;
  out.cost = dynamics::trajectoryCost(res.trajectory, options_.rho);
  out.regional = true;
  ++counters_.ro_successes;
  return true;
}

}  // namespace ompl_kino_ro::planners
