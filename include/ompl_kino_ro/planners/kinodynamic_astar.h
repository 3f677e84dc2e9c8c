#pragma once
// Kinodynamic A* (kA*): a best-first search over constant-jerk motion primitives of the triple
// integrator that returns the cheapest trajectory it can build from primitives plus one optimal
// steer to the goal, within a proven factor w of the cheapest such trajectory (w = 1: the
// cheapest; it is the optimal-cost reference for the sampling planners, up to the primitive set
// and the closed-set resolution).
//
// Search: a node is an exact state (p, v, a) reached by a chain of primitives (jerk levels per
// axis within the jerk limit, durations τ), propagated in closed form. g = J of the chain, with
// J = ∫(ρ + ½|j|²)dt; h is the limit-aware lower bound of dynamics/cost_lower_bound.h (>= the
// unconstrained steer cost J*, admissible). The open set is a focal search
// (planners/focal_open_set.h): among the open nodes with f = g + h <= w f_min it expands the one
// ranked first by the guidance, an obstacle-aware estimate that replaces the distance in h by a
// grid geodesic to the goal (planners/geodesic_field.h; a cell the goal cannot reach in that grid
// cannot reach it at all, so such nodes are dropped). A hashed closed set over (position,
// velocity) cells, finer near obstacles, keeps the cheapest node per cell; a primitive whose end
// stays in its start's cell is applied again (up to 4 times), so small jerks still move the
// search (the closed start cell would swallow them). Edges are checked
// lazily, when a node is popped: the exact |v| maximum of the cubic (|a| is linear in t, so its
// maximum is at an end; |j| is within the limit by construction) and the continuous collision
// check of world::TrajectoryChecker. A popped node within goal_shot_distance of a goal tries the
// one-shot optimal steer to the goal (time-enlarged on a limit violation, as KinoRRTstar's edges);
// the cheapest such connection is the incumbent.
//
// Phases: the first runs with bound initial_weight (greedy, a first solution early), each next
// one from scratch with a smaller bound, pruned by the incumbent, down to heuristic_weight. A
// phase ends when f_min >= incumbent / w (then the incumbent costs at most w times the optimum)
// or its open set is empty. The planner stops after the last phase, when the open set runs empty
// without a solution, or when the termination condition fires; it returns the incumbent, or,
// without one, the chain to the node closest to the goal as an approximate solution. The returned
// trajectory (primitives, consecutive equal jerks merged, plus the goal edge) is reported exact
// only after the independent check (adapters::TrajectoryValidator).
//
// No randomness: ties are broken by larger g, then by creation order, so the same problem and
// the same stopping point give the same trajectory.
//
// @par External documentation
// H. Ye, T. Liu, C. Xu, F. Gao, "Integrating Fast Regional Optimization into Sampling-based
// Kinodynamic Planning for Multirotor Flight", §IV-C (kA* with jerk input: 5 levels, 0.5 s).
// S. Liu, N. Atanasov, K. Mohta, V. Kumar, "Search-based Motion Planning for Quadrotors using
// Linear Quadratic Minimum Time Control", IROS 2017.

#include <ompl/base/Planner.h>
#include <ompl/control/SpaceInformation.h>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "ompl_kino_ro/core/piecewise_trajectory.h"
#include "ompl_kino_ro/dynamics/triple_integrator.h"
#include "ompl_kino_ro/world/world.h"

namespace ompl_kino_ro::adapters {
class TimeJerkObjective;
}

namespace ompl_kino_ro::planners {

struct FocalEntry;

/// Every tunable of KinodynamicAstar with its default (one place); the planner's setters check
/// the ranges listed in kinodynamic_astar.cpp's parameter table.
struct KinodynamicAstarOptions {
  double rho = 0.0;  ///< ρ of J; 0 = the problem's TimeJerkObjective's (50 for another objective)
  double v_max = 0.0, a_max = 0.0, j_max = 0.0;  ///< limits (m/s, m/s², m/s³); 0 = the problem's
  int jerk_levels = 5;                           ///< jerk values per axis, evenly spaced in [-J, J]
  double primitive_jerk = 5.0;                   ///< J (m/s³), the largest level per axis; 0 = j_max
  double primitive_jerk_min = 0.0;               ///< smallest non-zero level (m/s³); 0 = even spacing
  double primitive_duration = 0.5;               ///< τ (s) of the longest primitive
  int duration_levels = 2;                       ///< durations τ k / n, k = 1..n
  double position_cell = 0.5;                    ///< closed-set cell edge in position (m)
  double velocity_cell = 1.0;                    ///< closed-set cell edge in velocity (m/s)
  int cell_refinement_levels = 3;                ///< halvings of both cell edges near obstacles
  double heuristic_weight = 1.5;                 ///< final suboptimality bound w; 1 = optimal
  double initial_weight = 1.5;                   ///< bound of the first search phase (<= w: one phase)
  bool limit_aware_heuristic = true;             ///< h = the limit-aware bound; false: h = J*
  bool geodesic_guidance = true;                 ///< order the search by an obstacle-aware estimate
  double geodesic_cell = 0.5;                    ///< grid cell (m) of that estimate's distance field
  double goal_shot_distance = 15.0;              ///< one-shot steer to the goal within this (m)
  bool time_enlargement = true;                  ///< re-solve a limit-violating goal edge at longer T
  int max_nodes = 5'000'000;                     ///< memory bound: open entries + expanded nodes
};

class KinodynamicAstar : public ::ompl::base::Planner {
 public:
  /// What the last solve() did (read after it returns).
  struct Statistics {
    unsigned long expansions = 0;          ///< nodes popped, checked valid and expanded
    unsigned long generated = 0;           ///< children that entered the open set
    unsigned long pruned_closed = 0;       ///< children whose cell was already expanded
    unsigned long pruned_cell = 0;         ///< children no cheaper than their cell's best
    unsigned long pruned_bound = 0;        ///< children whose key could not beat the incumbent
    unsigned long rejected_cheap = 0;      ///< children rejected by the end-state tests
    unsigned long rejected_limits = 0;     ///< popped children whose primitive exceeds |v|
    unsigned long rejected_collision = 0;  ///< popped children whose primitive collides
    unsigned long goal_shots = 0;          ///< one-shot steers to the goal tried
    unsigned long goal_shot_successes = 0;
    unsigned long improvements = 0;  ///< incumbent improvements
    std::size_t open_entries = 0;    ///< entries ever queued (live and done)
    std::size_t nodes = 0;           ///< expanded nodes (and roots)
    bool exhausted = false;          ///< the open set ran empty
    bool converged = false;          ///< the final phase proved its bound (nothing open could beat the result)
    unsigned phases = 0;             ///< search phases started
    double proven_weight = std::numeric_limits<double>::infinity();  ///< bound of the last completed phase
    bool interrupted = false;             ///< the termination condition fired (or max_nodes was reached)
    double first_solution_time_s = -1.0;  ///< first incumbent, from the start of solve(); -1 if none
    double first_solution_cost = 0.0;
    double guidance_time_s = 0.0;  ///< building the geodesic field(s); part of the search time
    double search_time_s = 0.0;
    double validation_time_s = 0.0;
    bool validated = false;  ///< the returned exact solution passed the independent check
    std::string validation_message;
    double solve_time_s = 0.0;
  };

  explicit KinodynamicAstar(const ::ompl::control::SpaceInformationPtr& si);
  ~KinodynamicAstar() override;

  ::ompl::base::PlannerStatus solve(const ::ompl::base::PlannerTerminationCondition& ptc) override;
  void clear() override;
  void setup() override;
  void getPlannerData(::ompl::base::PlannerData& data) const override;

  /// ρ of J = ∫(ρ + ½|j|²)dt; 0 (default) = the problem's. Range 0-1000.
  void setRho(double rho);
  double getRho() const { return options_.rho; }
  /// Dynamic limits on the Euclidean norms (m/s, m/s², m/s³); 0 (default) = the problem's (the
  /// WorldValidityChecker's; the paper's 7 / 5 / 15).
  void setVMax(double v);
  double getVMax() const { return options_.v_max; }
  void setAMax(double a);
  double getAMax() const { return options_.a_max; }
  void setJMax(double j);
  double getJMax() const { return options_.j_max; }
  /// Jerk values per axis in [-J, J] (J = primitive_jerk; spacing: primitive_jerk_min);
  /// combinations whose norm exceeds the jerk limit are left out. The paper: 5. Range 2-9.
  void setJerkLevels(int n);
  int getJerkLevels() const { return options_.jerk_levels; }
  /// J (m/s³), the largest jerk per axis of a primitive; 0 = the jerk limit. It caps the
  /// primitives only: the limit stays the problem's (15 by default) and the goal edge may use it.
  /// Default 5: with ρ = 50 a jerk of 15 costs 3.25 times as much per second as none, so the
  /// limit's levels (0, ±7.5, ±15) gave costs 12-25 % above the 5 m/s³ levels (0, ±2.5, ±5) in
  /// forest and corridor (seeds 1-2; they solved the walls box, which these do not). Smaller caps (e.g. 2.5) give gentler, slower primitives. Range 0-200.
  void setPrimitiveJerk(double j);
  double getPrimitiveJerk() const { return options_.primitive_jerk; }
  /// The smallest non-zero jerk level (m/s³): > 0 makes the levels geometric from it to J (5
  /// levels, 5 and J = 15: 0, ±5, ±15); 0 (default) = evenly spaced in [-J, J]. Range 0-200.
  void setPrimitiveJerkMin(double j);
  double getPrimitiveJerkMin() const { return options_.primitive_jerk_min; }
  /// τ (s), the longest primitive duration (the paper: 0.5 s). Range 0.05-2.
  void setPrimitiveDuration(double s);
  double getPrimitiveDuration() const { return options_.primitive_duration; }
  /// n: the primitives last τ k / n, k = 1..n (1: only τ). Range 1-4.
  void setDurationLevels(int n);
  int getDurationLevels() const { return options_.duration_levels; }
  /// Closed-set cell edges: position (m, range 0.05-5) and velocity (m/s, range 0.05-5). Smaller
  /// cells keep more distinct nodes (closer to optimal, slower).
  void setPositionCell(double m);
  double getPositionCell() const { return options_.position_cell; }
  void setVelocityCell(double mps);
  double getVelocityCell() const { return options_.velocity_cell; }
  /// Near obstacles the cells shrink: a state whose clearance c is below position_cell uses cells
  /// halved l times, the smallest l with position_cell / 2^l <= c, at most this many (0: uniform
  /// cells). Two states merged in one cell then differ by less than the free space around them,
  /// which is what lets the search thread narrow gaps. Range 0-6.
  void setCellRefinementLevels(int n);
  int getCellRefinementLevels() const { return options_.cell_refinement_levels; }
  /// w, the suboptimality bound of the final search phase: the result costs at most w times the
  /// cheapest solution in the search space (1: the cheapest; the admissible heuristic bounds it).
  /// A phase expands, among the open nodes with f = g + h <= w f_min, the one the guidance ranks
  /// first (focal search). Range 1-10.
  void setHeuristicWeight(double w);
  double getHeuristicWeight() const { return options_.heuristic_weight; }
  /// The first phase's bound w0 (>= w, else w is used): phases run with w0, then 1 + (w_k - 1)/2,
  /// ... down to w, each from scratch but pruned by the best solution so far, so a first solution
  /// comes early (a large bound searches greedily) and improves while the budget lasts. Range 1-10.
  void setInitialWeight(double w);
  double getInitialWeight() const { return options_.initial_weight; }
  /// true (default): h = min over T >= T_lb of J(T) (limit-aware); false: h = J* (the
  /// unconstrained steer cost). Both are admissible.
  void setLimitAwareHeuristic(bool on) { options_.limit_aware_heuristic = on; }
  bool getLimitAwareHeuristic() const { return options_.limit_aware_heuristic; }
  /// Guidance: an obstacle-aware cost-to-go estimate (the limit-aware bound with the distance
  /// replaced by a grid geodesic to the goal, planners/geodesic_field.h) orders the search.
  void setGeodesicGuidance(bool on);
  bool getGeodesicGuidance() const { return options_.geodesic_guidance; }
  /// Cell (m) of the geodesic distance field. Range 0.1-2.
  void setGeodesicCell(double m);
  double getGeodesicCell() const { return options_.geodesic_cell; }
  /// A popped node within this distance (m) of a goal tries the optimal steer to it. Range 0-1000.
  void setGoalShotDistance(double m);
  double getGoalShotDistance() const { return options_.goal_shot_distance; }
  /// Re-solve a goal edge that violates a limit at longer durations (paper §III-A).
  void setTimeEnlargement(bool on) { options_.time_enlargement = on; }
  bool getTimeEnlargement() const { return options_.time_enlargement; }
  /// Stop the search when the open entries (32 bytes each) plus the expanded nodes (~80 bytes
  /// each, plus ~80 bytes of closed cells) reach this many. Range 1e3-5e7.
  void setMaxNodes(int n);
  int getMaxNodes() const { return options_.max_nodes; }

  const KinodynamicAstarOptions& options() const { return options_; }
  const Statistics& statistics() const { return stats_; }
  /// The returned trajectory of the last solve (exact or approximate); empty if none.
  const core::PiecewiseTrajectory& solutionTrajectory() const { return solution_; }
  /// The heuristic h(x) (before the weight) the search uses: a lower bound on the cost of every
  /// trajectory from x to the nearest goal within the limits. Valid after a solve() has started.
  double heuristic(const dynamics::KinoState& x) const;

 private:
  struct Search;  // nodes, open set, closed cells, primitives (kinodynamic_astar_search.cpp)
  using Clock = std::chrono::steady_clock;

  void freeMemory();
  bool initialize(const ::ompl::base::PlannerTerminationCondition& ptc, ::ompl::base::PlannerStatus& status);
  void runSearch(const ::ompl::base::PlannerTerminationCondition& ptc);
  /// h to goal state `goal` (unweighted).
  double goalBound(const dynamics::KinoState& x, std::size_t goal) const;
  /// The obstacle-aware estimate to goal state `goal` (+inf where the goal cannot be reached).
  double guidanceEstimate(const dynamics::KinoState& x, std::size_t goal) const;
  /// The state an open entry stands for (its primitive applied to its parent).
  dynamics::KinoState entryState(const FocalEntry& e) const;
  /// The lazy test of a popped node's primitive: exact |v| maximum, then continuous collision.
  bool primitiveValid(std::uint32_t parent, std::uint16_t primitive, int repeat);
  /// Children of an expanded node into the open set; false when max_nodes is reached.
  bool expand(std::uint32_t node);
  void tryGoalShots(std::uint32_t node);
  void noteClosest(std::uint32_t node);
  /// The closed-set refinement level of a state at p (from its clearance).
  int cellLevel(const Eigen::Vector3d& p) const;
  /// Starts a search phase with bound w: empty open set and cells, the roots queued.
  void startPhase(double w);
  /// The root -> node primitives as cubics, consecutive equal jerks merged.
  core::PiecewiseTrajectory chainTo(std::uint32_t node) const;
  ::ompl::base::PlannerStatus finish();
  double elapsed() const;

  KinodynamicAstarOptions options_;

  // Resolved at setup() / solve().
  std::shared_ptr<const world::World> world_;
  dynamics::DynamicLimits limits_;       // as configured
  dynamics::DynamicLimits edge_limits_;  // with the safety margin
  double rho_ = 50.0;
  std::shared_ptr<adapters::TimeJerkObjective> objective_;

  std::unique_ptr<Search> search_;
  core::PiecewiseTrajectory solution_;
  Statistics stats_;
  Clock::time_point solve_start_;
  mutable std::vector<::ompl::base::State*> data_states_;  // getPlannerData()'s states

  // Progress properties (read by Benchmark from another thread).
  std::atomic<double> best_cost_{std::numeric_limits<double>::infinity()};
  std::atomic<unsigned long> expansions_{0};
  std::atomic<unsigned long> open_size_{0};
};

}  // namespace ompl_kino_ro::planners
