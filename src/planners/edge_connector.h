#pragma once
// Builds tree edges for the kinodynamic planners: the optimal steer (bvp_steer.h), the exact limit
// test with time enlargement (paper §III-A: "we increase τ*"), continuous collision checking
// (collision::TrajectoryChecker), and, on a colliding edge, the regional optimizer (paper §III-B/C,
// Alg. 3). One place for the machinery every planner shares.
//
// Counters (steer calls, collision checks, RO calls and successes) are kept per connector; the
// planner reads them for its progress properties.

#include <functional>
#include <memory>

#include "ompl_kino_ro/collision/trajectory_checker.h"
#include "ompl_kino_ro/collision/world.h"
#include "ompl_kino_ro/core/piecewise_trajectory.h"
#include "ompl_kino_ro/dynamics/bvp_steer.h"
#include "ompl_kino_ro/dynamics/triple_integrator.h"
#include "ompl_kino_ro/optimization/regional_optimizer.h"

namespace ompl_kino_ro::planners {

/// What the planner resolved at setup(); no defaults of its own (those are the planner's options).
struct EdgeOptions {
  dynamics::DynamicLimits limits;  ///< limits every edge must satisfy (exact test)
  double rho;                      ///< ρ of J = ∫(ρ + ½|j|²)dt
  bool time_enlargement;  ///< re-solve at longer durations (dynamics::TimeEnlargementOptions) on a limit violation
  optimization::RegionalOptimizerOptions regional;                  ///< the regional optimizer of colliding edges
  double max_duration_s = dynamics::SteerOptions{}.max_duration_s;  ///< steer search interval (0, T_max]
};

struct EdgeCounters {
  unsigned long steer_cost_calls = 0;  ///< τ*/J* only
  unsigned long steer_calls = 0;       ///< with coefficients
  unsigned long collision_checks = 0;
  unsigned long ro_eligible = 0;   ///< colliding edges that passed the gates (NeedOptimize)
  unsigned long ro_calls = 0;      ///< regional optimizer runs
  unsigned long ro_successes = 0;  ///< runs that returned an edge passing the tests of a direct edge
  unsigned long ro_qp_solves = 0;  ///< QP solves inside the optimizer
};

/// A feasible edge: one segment (steer) or `ro_pieces` segments (regional optimizer).
struct Edge {
  core::PiecewiseTrajectory trajectory;
  double cost = 0.0;  ///< J of the trajectory
  bool regional = false;
};

enum class ConnectOutcome { kFeasible, kNoSteer, kLimits, kCollision };

class EdgeConnector {
 public:
  /// `regional`: build the regional optimizer (needs the optimization layer; if it is not
  /// available regionalConnect() always fails).
  EdgeConnector(std::shared_ptr<const collision::World> world, const EdgeOptions& options, bool regional);
  ~EdgeConnector();

  const EdgeOptions& options() const { return options_; }
  bool regionalAvailable() const;

  /// J*(a -> b) of the unconstrained optimal steer; +inf if there is none within T_max.
  double steerCost(const dynamics::KinoState& a, const dynamics::KinoState& b);

  /// The optimal edge a -> b if it satisfies the limits (after time enlargement) and is free.
  /// On kCollision, `colliding` (if given) receives the colliding segment, for regionalConnect().
  ConnectOutcome connect(const dynamics::KinoState& a, const dynamics::KinoState& b, Edge& out,
                         core::PolySegment* colliding = nullptr);

  /// Cheap pre-test of the gates' distance rule (2 m < |p(T) - p(0)| < 5 m by default), before
  /// the collision intervals of a long edge are computed for nothing.
  bool mayOptimize(const core::PolySegment& colliding, const optimization::NeedOptimizeOptions& gates) const;

  /// The full test of a colliding edge (NeedOptimize, paper Alg. 2 line 8): its collision
  /// intervals (into `intervals`) and optimization::worthOptimizing() with `gates`.
  bool eligible(const core::PolySegment& colliding, const optimization::NeedOptimizeOptions& gates,
                std::vector<collision::CollisionInterval>& intervals);

  /// Regional optimization of an eligible edge (Alg. 2 lines 9-10) with its intervals: the
  /// optimizer, then the same limit and collision tests as connect() and the edge's end states.
  /// `should_stop` goes to RegionalOptimizer::optimize() (a stopped call fails).
  bool regionalConnect(const core::PolySegment& colliding, const std::vector<collision::CollisionInterval>& intervals,
                       Edge& out, const std::function<bool()>& should_stop = {});

  const EdgeCounters& counters() const { return counters_; }
  void resetCounters() { counters_ = {}; }

 private:
  std::shared_ptr<const collision::World> world_;
  EdgeOptions options_;
  collision::TrajectoryChecker checker_;
  std::unique_ptr<optimization::RegionalOptimizer> optimizer_;
  EdgeCounters counters_;
};

}  // namespace ompl_kino_ro::planners
