#pragma once
// The regional optimizer (RO): repairs one colliding tree edge in closed form (paper §III-B to
// §III-D, Alg. 3 "RegionalOptimize").
//
// The edge (a quintic from the parent state to the sample state) is split uniformly in time into
// `pieces` quintics (the original split edge is the resemblance target p* and the first guess). For every
// collision interval, a local grid A* between the last free point before and
// the first free point after the collision gives a free path; with P_m its middle point and P_c the
// trajectory's point at the middle of the collision, the attracting point is
// P_a = P_m + max(|P_m - P_c|, min_push_m) · unit(P_m - P_c), acting on [t_entry - window_s,
// t_exit + window_s]. Then: solve (SplineQP, weights 0.5/50/300) -> check
// -> add attracting points for the new collisions (old ones persist) ..., at most
// `loop.max_iterations` solves; the first iterate that is collision-free and within the limits is
// returned. On a limit violation the durations are enlarged and the QP re-solved with
// the same boundary states, so the result still starts at the parent state and ends at the sample
// state exactly (never plain time scaling).
//
// @par External documentation
// H. Ye, X. Liu, C. Xu, F. Gao, "Integrating Fast Regional Optimization into Sampling-based
// Kinodynamic Planning for Multirotor Flight", §III-C, §III-D, Alg. 3, Fig. 2a.

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "ompl_kino_ro/collision/trajectory_checker.h"
#include "ompl_kino_ro/collision/world.h"
#include "ompl_kino_ro/core/piecewise_trajectory.h"
#include "ompl_kino_ro/dynamics/triple_integrator.h"
#include "ompl_kino_ro/optimization/grid_astar.h"
#include "ompl_kino_ro/optimization/need_optimize.h"
#include "ompl_kino_ro/optimization/solve_loop_options.h"
#include "ompl_kino_ro/optimization/spline_qp.h"

namespace ompl_kino_ro::optimization {

/// The regional optimizer's local A*: GridAstarOptions' defaults with a heuristic weight of 2, which
/// halves the A* time on the forest harvest with the same RO success (docs/optimizer.md); the
/// authors' code uses the tie-breaker weight 1.0001 (GridAstarOptions' default).
GridAstarOptions regionalAstarOptions();

/// How a colliding edge is repaired.
enum class RegionalMethod {
  kPaper,  ///< the paper's: j equal-time pieces, attracting points from the local A* (Alg. 3)
};

/// "paper"; the planner parameter ro_method uses these names.
const char* toString(RegionalMethod m);
/// The method called `name`; throws std::invalid_argument for an unknown name.
RegionalMethod regionalMethodFromString(const std::string& name);

struct RegionalOptimizerOptions {
  RegionalMethod method = RegionalMethod::kPaper;
  /// j: pieces the edge is split into (the paper: 2). More pieces add freedom and cost.
  int pieces = 2;
  /// QP solves (enlargement re-solves included) and time enlargement.
  SolveLoopOptions loop;
  /// QP weights λs, λr, λc (QPWeights' defaults are the regional optimizer's).
  QPWeights weights;
  /// Padding (s) of an attracting window around its collision interval.
  double window_s = 0.2;
  /// Smallest push (m) of an attracting point beyond the A* middle point.
  double min_push_m = 0.6;
  /// The local A* between the free ends of a collision.
  GridAstarOptions astar = regionalAstarOptions();
  /// true: an A* failure on any interval fails the call; false (default, the paper's version):
  /// that interval is skipped.
  bool fail_on_astar_failure = false;

  /// Throws std::invalid_argument unless pieces >= 1, the loop is valid, window_s >= 0,
  /// min_push_m >= 0, weights.resemblance > 0 and the other weights >= 0.
  void validate() const;
};

enum class RegionalStatus {
  kSuccess,
  kInvalidInput,       ///< non-finite edge, duration <= 0
  kEndsInCollision,    ///< a collision never exits (the fixed end state is inside an obstacle)
  kNoAttractingPoint,  ///< no attracting point could be made for a colliding iterate (A* failed)
  kMaxIterations,
  kSolveFailed,
  kLimitsNotMet,
  kStopped,  ///< the caller's stop predicate answered true before a QP solve
};

const char* toString(RegionalStatus s);

struct RegionalResult {
  bool success = false;
  /// `pieces` segments, from the edge's start state to its end state exactly (the last iterate on
  /// failure; do not use it then).
  core::PiecewiseTrajectory trajectory;
  int iterations = 0;  ///< QP solves
  RegionalStatus status = RegionalStatus::kInvalidInput;
  int enlargements = 0;       ///< time enlargements applied
  int attracting_points = 0;  ///< (piece, point, window) tuples in the final QP
  int astar_failures = 0;
};

class RegionalOptimizer {
 public:
  /// `rho` is the planner's time weight (J = ∫(ρ + ½|j|²)dt); it is kept for the cost of the
  /// result (see cost()) and does not enter the QP. Throws std::invalid_argument on a null world,
  /// invalid limits or options.
  RegionalOptimizer(std::shared_ptr<const collision::World> world, const dynamics::DynamicLimits& limits, double rho,
                    const RegionalOptimizerOptions& options = {});

  /// Repairs `edge`; `collisions` in edge-local time, as given by TrajectoryChecker::collisionIntervals(edge).
  /// `should_stop` (if set) is polled before every QP solve after the first; true ends the call
  /// with kStopped (a planner's termination condition: one call can take tens of milliseconds).
  /// Thread-safe (const, no shared scratch).
  RegionalResult optimize(const core::PolySegment& edge, const std::vector<collision::CollisionInterval>& collisions,
                          const std::function<bool()>& should_stop = {}) const;

  /// J = Σ (ρ T_k + ½ ∫|j|²) of a result, the planner's edge cost.
  double cost(const core::PiecewiseTrajectory& t) const;

  const RegionalOptimizerOptions& options() const { return options_; }
  const dynamics::DynamicLimits& limits() const { return limits_; }
  double rho() const { return rho_; }

 private:
  std::shared_ptr<const collision::World> world_;
  collision::TrajectoryChecker checker_;
  dynamics::DynamicLimits limits_;
  double rho_;
  RegionalOptimizerOptions options_;
};

}  // namespace ompl_kino_ro::optimization
