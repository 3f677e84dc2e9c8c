#include "ompl_kino_ro/optimization/regional_optimizer.h"

#include <cmath>
#include <stdexcept>

#include "ompl_kino_ro/dynamics/derivative_limits.h"
#include "ompl_kino_ro/dynamics/trajectory_cost.h"
#include "ompl_kino_ro/optimization/spline_qp.h"
#include "optimization/attracting_points.h"
#include "optimization/solve_loop.h"

namespace ompl_kino_ro::optimization {
namespace {

// Outcome of making attracting points for a set of collision intervals.
struct PointsOutcome {
  int added = 0;
  int astar_failures = 0;
  bool ends_in_collision = false;
};

}  // namespace

const char* toString(RegionalMethod m) {
  switch (m) {
    case RegionalMethod::kPaper:
      return "paper";
  }
  return "unknown";
}

RegionalMethod regionalMethodFromString(const std::string& name) {
  if (name == "paper") return RegionalMethod::kPaper;
  throw std::invalid_argument("RegionalOptimizer: unknown method \"" + name + "\" (paper)");
}

const char* toString(RegionalStatus s) {
  switch (s) {
    case RegionalStatus::kSuccess:
      return "success";
    case RegionalStatus::kInvalidInput:
      return "invalid_input";
    case RegionalStatus::kEndsInCollision:
      return "ends_in_collision";
    case RegionalStatus::kNoAttractingPoint:
      return "no_attracting_point";
    case RegionalStatus::kMaxIterations:
      return "max_iterations";
    case RegionalStatus::kSolveFailed:
      return "solve_failed";
    case RegionalStatus::kLimitsNotMet:
      return "limits_not_met";
    case RegionalStatus::kStopped:
      return "stopped";
  }
  return "unknown";
}

RegionalOptimizer::RegionalOptimizer(std::shared_ptr<const collision::World> world,
                                     const dynamics::DynamicLimits& limits, double rho,
                                     const RegionalOptimizerOptions& options)
    : world_(std::move(world)),
      checker_(world_ ? world_ : throw std::invalid_argument("RegionalOptimizer: null world")),
      limits_(limits),
      rho_(rho),
      options_(options) {
  if (!limits.isValid()) throw std::invalid_argument("RegionalOptimizer: invalid dynamic limits");
  if (!(rho > 0.0) || !std::isfinite(rho)) throw std::invalid_argument("RegionalOptimizer: rho must be > 0");
  options_.validate();
}

GridAstarOptions regionalAstarOptions() {
  GridAstarOptions o;
  o.heuristic_weight = 2.0;
  return o;
}

void RegionalOptimizerOptions::validate() const {
  if (pieces < 1 || !(window_s >= 0.0) || !(min_push_m >= 0.0) || !(weights.smooth >= 0.0) ||
      !(weights.resemblance > 0.0) || !(weights.collision >= 0.0))
    throw std::invalid_argument(
        "RegionalOptimizer: options need pieces >= 1, window_s >= 0, min_push_m >= 0, weights.resemblance > 0, "
        "other weights >= 0");
  try {
    loop.validate();
    weights.validate();
    astar.validate();
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(std::string("RegionalOptimizer: ") + e.what());
  }
}

double RegionalOptimizer::cost(const core::PiecewiseTrajectory& t) const { return dynamics::trajectoryCost(t, rho_); }

RegionalResult RegionalOptimizer::optimize(const core::PolySegment& edge,
                                           const std::vector<collision::CollisionInterval>& collisions,
                                           const std::function<bool()>& should_stop) const {
  RegionalResult result;
  if (!edge.isFinite()) return result;  // kInvalidInput
  const RegionalOptimizerOptions& o = options_;

  // §7.1: split uniformly in time; the split edge is the target p* and the first guess.
  std::vector<core::PolySegment> reference;
  reference.reserve(static_cast<std::size_t>(o.pieces));
  const double T = edge.duration;
  for (int k = 0; k < o.pieces; ++k) reference.push_back(edge.subSegment(T * k / o.pieces, T * (k + 1) / o.pieces));
  if (collisions.empty() && dynamics::withinLimits(edge, limits_) && checker_.isFree(edge)) {
    result.success = true;
    result.status = RegionalStatus::kSuccess;
    result.trajectory = core::PiecewiseTrajectory(std::move(reference));
    return result;
  }
  SplineQP qp;
  qp.reset(reference);
  // The pieces' boundary states come from Taylor shifts; pin the ends to the edge's own states.
  qp.setStartState(dynamics::stateAt(edge, 0.0));
  qp.setEndState(dynamics::stateAt(edge, T));
  qp.setWeights(o.weights);
  const GridAstarOptions& astar = o.astar;
  std::vector<AttractingPoint> tuples;

  // §7.5: one attracting point per collision interval of `traj` (global times), on every piece
  // its padded window touches.
  auto addPoints = [&](const auto& position_at, const std::vector<collision::CollisionInterval>& intervals) {
    PointsOutcome out;
    for (const collision::CollisionInterval& c : intervals) {
      if (!c.exits) {
        out.ends_in_collision = true;
        return out;
      }
      const GridAstarResult path = gridAstar(*world_, c.p_entry, c.p_exit, astar);
      if (!path.found) {
        ++out.astar_failures;
        if (o.fail_on_astar_failure) {
          out.added = 0;
          return out;
        }
        continue;
      }
      const Eigen::Vector3d p_m = path.path[path.path.size() / 2];
      const Eigen::Vector3d p_c = position_at(0.5 * (c.t_entry + c.t_exit));
      const auto p_a = regionalAttractingPosition(p_m, p_c, o.min_push_m);
      if (!p_a) continue;
      tuples.clear();
      appendWindowOverPieces(*p_a, c.t_entry - o.window_s, c.t_exit + o.window_s, qp.durations(), tuples);
      for (const AttractingPoint& ap : tuples) qp.addAttractingPoint(ap);
      out.added += static_cast<int>(tuples.size());
    }
    return out;
  };

  if (!collisions.empty()) {
    const PointsOutcome first = addPoints([&](double t) { return edge.position(t); }, collisions);
    result.astar_failures += first.astar_failures;
    if (first.ends_in_collision) {
      result.status = RegionalStatus::kEndsInCollision;
      return result;
    }
    if (first.added == 0) {
      result.status = RegionalStatus::kNoAttractingPoint;
      return result;
    }
  }

  bool ends_in_collision = false, stopped = false;
  const SolveLoopResult r = solveUntilFeasible(
      qp, checker_, limits_, o.loop, result.trajectory,
      [&](const core::PiecewiseTrajectory& candidate, const std::vector<collision::CollisionInterval>& intervals,
          SplineQP&) {
        if (should_stop && should_stop()) {
          stopped = true;
          return false;
        }
        const PointsOutcome next = addPoints([&](double t) { return candidate.position(t); }, intervals);
        result.astar_failures += next.astar_failures;
        ends_in_collision = next.ends_in_collision;
        return next.added > 0;
      });
  result.iterations = r.iterations;
  result.enlargements = r.enlargements;
  result.attracting_points = static_cast<int>(qp.attractingPoints().size());
  switch (r.status) {
    case SolveLoopStatus::kFeasible:
      result.success = true;
      result.status = RegionalStatus::kSuccess;
      break;
    case SolveLoopStatus::kStopped:
      result.status = stopped             ? RegionalStatus::kStopped
                      : ends_in_collision ? RegionalStatus::kEndsInCollision
                                          : RegionalStatus::kNoAttractingPoint;
      break;
    case SolveLoopStatus::kMaxIterations:
      result.status = RegionalStatus::kMaxIterations;
      break;
    case SolveLoopStatus::kSolveFailed:
      result.status = RegionalStatus::kSolveFailed;
      break;
    case SolveLoopStatus::kLimitsNotMet:
      result.status = RegionalStatus::kLimitsNotMet;
      break;
  }
  return result;
}

}  // namespace ompl_kino_ro::optimization
