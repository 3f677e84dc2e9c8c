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
// check of collision::TrajectoryChecker. A popped node within goal_shot_distance of a goal tries the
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
// only after the independent check (evaluation::TrajectoryValidator).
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

#include "ompl_kino_ro/collision/world.h"
#include "ompl_kino_ro/core/piecewise_trajectory.h"
#include "ompl_kino_ro/dynamics/trajectory_cost.h"
#include "ompl_kino_ro/dynamics/triple_integrator.h"
#include "ompl_kino_ro/planners/kinodynamic_astar_options.h"

namespace ompl_kino_ro::adapters {
class TimeJerkObjective;
}

namespace ompl_kino_ro::planners {

struct FocalEntry;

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
    bool fell_back = false;          ///< the first phase found nothing in fallback_expansions: restarted greedier
    double proven_weight = std::numeric_limits<double>::infinity();  ///< bound of the last completed phase
    bool interrupted = false;  ///< the termination condition fired (or max_nodes or max_cpu_time was reached)
    double first_solution_time_s = -1.0;  ///< first incumbent, from the start of solve(); -1 if none
    double first_solution_cost = 0.0;
    double guidance_time_s = 0.0;  ///< building the geodesic field(s); part of the search time
    double search_time_s = 0.0;
    double validation_time_s = 0.0;
    bool validated = false;  ///< the returned exact solution passed the independent check
    std::string validation_message;
    double solve_time_s = 0.0;
    double solve_cpu_time_s = 0.0;  ///< CPU time of the solving thread (the wall time minus waiting for a core)
  };

  explicit KinodynamicAstar(const ::ompl::control::SpaceInformationPtr& si);
  ~KinodynamicAstar() override;

  ::ompl::base::PlannerStatus solve(const ::ompl::base::PlannerTerminationCondition& ptc) override;
  void clear() override;
  void setup() override;
  void getPlannerData(::ompl::base::PlannerData& data) const override;

  /// All options at once (validated: std::invalid_argument names the first one out of range).
  void setOptions(const KinodynamicAstarOptions& options);
  const KinodynamicAstarOptions& options() const { return options_; }
  /// One parameter by its OMPL name, from text (for the CLI). Throws std::invalid_argument for an
  /// unknown name (listing the valid names and ranges), a malformed value or a value outside the
  /// parameter's range. OMPL's params().setParam() runs the same check and returns false instead.
  void setParameter(const std::string& name, const std::string& value);

  // OMPL-style accessors; meaning, units and ranges: kinodynamicAstarParameters() (docs/planner.md).
  // Each setter throws std::invalid_argument for a value outside the parameter's range.
  void setRho(double rho) { set("rho", rho); }
  double getRho() const { return options_.rho; }
  void setVMax(double v) { set("v_max", v); }
  double getVMax() const { return options_.v_max; }
  void setAMax(double a) { set("a_max", a); }
  double getAMax() const { return options_.a_max; }
  void setJMax(double j) { set("j_max", j); }
  double getJMax() const { return options_.j_max; }
  void setJerkLevels(int n) { set("jerk_levels", n); }
  int getJerkLevels() const { return options_.primitives.jerk_levels; }
  void setPrimitiveJerk(double j) { set("primitive_jerk", j); }
  double getPrimitiveJerk() const { return options_.primitives.max_jerk; }
  void setPrimitiveJerkMin(double j) { set("primitive_jerk_min", j); }
  double getPrimitiveJerkMin() const { return options_.primitives.min_jerk; }
  void setPrimitiveDuration(double s) { set("primitive_duration", s); }
  double getPrimitiveDuration() const { return options_.primitives.duration_s; }
  void setDurationLevels(int n) { set("duration_levels", n); }
  int getDurationLevels() const { return options_.primitives.duration_levels; }
  void setPositionCell(double m) { set("position_cell", m); }
  double getPositionCell() const { return options_.closed_set.position_cell_m; }
  void setVelocityCell(double mps) { set("velocity_cell", mps); }
  double getVelocityCell() const { return options_.closed_set.velocity_cell_mps; }
  void setCellRefinementLevels(int n) { set("cell_refinement_levels", n); }
  int getCellRefinementLevels() const { return options_.closed_set.refinement_levels; }
  void setHeuristicWeight(double w) { set("heuristic_weight", w); }
  double getHeuristicWeight() const { return options_.bound.heuristic_weight; }
  void setInitialWeight(double w) { set("initial_weight", w); }
  double getInitialWeight() const { return options_.bound.initial_weight; }
  void setLimitAwareHeuristic(bool on) { set("limit_aware_heuristic", on); }
  bool getLimitAwareHeuristic() const { return options_.bound.limit_aware_heuristic; }
  void setGeodesicGuidance(bool on) { set("geodesic_guidance", on); }
  bool getGeodesicGuidance() const { return options_.bound.geodesic_guidance; }
  void setGeodesicCell(double m) { set("geodesic_cell", m); }
  double getGeodesicCell() const { return options_.bound.geodesic_cell_m; }
  void setGoalShotDistance(double m) { set("goal_shot_distance", m); }
  double getGoalShotDistance() const { return options_.goal_shot.distance_m; }
  void setTimeEnlargement(bool on) { set("time_enlargement", on); }
  bool getTimeEnlargement() const { return options_.goal_shot.time_enlargement; }
  void setMaxNodes(int n) { set("max_nodes", n); }
  int getMaxNodes() const { return options_.max_nodes; }
  void setFallbackWeight(double w) { set("fallback_weight", w); }
  double getFallbackWeight() const { return options_.bound.fallback_weight; }
  void setFallbackExpansions(int n) { set("fallback_expansions", n); }
  int getFallbackExpansions() const { return options_.bound.fallback_expansions; }
  void setMaxCpuTime(double s) { set("max_cpu_time", s); }
  double getMaxCpuTime() const { return options_.max_cpu_time_s; }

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
  /// max_cpu_time is set and this solve() has used more CPU time than that.
  bool cpuBudgetSpent() const;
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

  /// Sets one option through the parameter table (range check), then marks what it invalidates.
  template <class T>
  void set(const std::string& name, T value) {
    kinodynamicAstarParameters().set(options_, name, value);
    afterChange(name);
  }
  void afterChange(const std::string& name);
  void declareParameters();

  KinodynamicAstarOptions options_;

  // Resolved at setup() / solve().
  std::shared_ptr<const collision::World> world_;
  dynamics::DynamicLimits limits_;       // as configured
  dynamics::DynamicLimits edge_limits_;  // with the safety margin
  double rho_ = dynamics::kDefaultRho;
  std::shared_ptr<adapters::TimeJerkObjective> objective_;

  std::unique_ptr<Search> search_;
  core::PiecewiseTrajectory solution_;
  Statistics stats_;
  Clock::time_point solve_start_;
  double solve_start_cpu_s_ = 0.0;
  mutable std::vector<::ompl::base::State*> data_states_;  // getPlannerData()'s states

  // Progress properties (read by Benchmark from another thread).
  std::atomic<double> best_cost_{std::numeric_limits<double>::infinity()};
  std::atomic<unsigned long> expansions_{0};
  std::atomic<unsigned long> open_size_{0};
};

}  // namespace ompl_kino_ro::planners
