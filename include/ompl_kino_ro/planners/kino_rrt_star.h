#pragma once
// kRRT* with regional optimization (RO) and an optional refiner: an asymptotically optimizing tree
// search over the triple integrator whose edges are optimal-time BVP solutions; edges that collide
// are handed to a fast regional optimizer instead of being dropped, which finds first solutions
// through narrow passages much sooner. With RO off this is plain kRRT* (the paper's kRRT*-w/o).
//
// Per sample (paper Alg. 1): Sample (guide-biased) -> BackwardNear ->
// ChooseParent (Alg. 2, RO on colliding candidates) -> TryConnectGoal (RO too) -> ForwardNear ->
// Rewire (with cost propagation to descendants). Near sets are cost-bounded reachable
// neighbourhoods (J* <= near_cost_bound·ρ): a grid over node positions gives the
// candidates within v_max·bound, a lower bound ρ·max(|Δp|/v_max, |Δv|/a_max) prunes them, at most
// max_near_candidates get a steer call. Informed pruning: a node is kept only if
// cost + J*(node -> goal) < the best goal cost; samples with J*(start -> x) + J*(x -> goal) >= best
// are rejected before any near-set work. Anytime: runs until the termination condition (or
// max_iterations), publishing every improvement that passes the independent check
// (evaluation/trajectory_validator.h, against the problem's limits): nothing unchecked is ever
// exact in the ProblemDefinition. Then optionally refines (back-end, paper §III-E) within a small
// time budget, and returns the refined trajectory if it passes the check too (docs/planner.md
// § Exact solutions, § Budgets and determinism).
//
// The problem must come from adapters::KinoSetup (or equivalent: the triple-integrator state space,
// a WorldValidityChecker). Goals: a GoalState or any GoalSampleableRegion (full goal states).
//
// @par External documentation
// H. Ye, T. Liu, C. Xu, F. Gao, "Integrating Fast Regional Optimization into Sampling-based
// Kinodynamic Planning for Multirotor Flight", §III-A/B, Alg. 1-2 (kRRT* with RO), §III-C/D
// (regional optimizer), §III-E (refinement). D. J. Webb, J. van den Berg, "Kinodynamic RRT*", 2013.

#include <ompl/base/Planner.h>
#include <ompl/control/SpaceInformation.h>
#include <atomic>
#include <chrono>
#include <limits>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "ompl_kino_ro/collision/trajectory_checker.h"
#include "ompl_kino_ro/collision/world.h"
#include "ompl_kino_ro/core/piecewise_trajectory.h"
#include "ompl_kino_ro/dynamics/trajectory_cost.h"
#include "ompl_kino_ro/dynamics/triple_integrator.h"
#include "ompl_kino_ro/planners/kino_rrt_star_options.h"

namespace ompl_kino_ro::adapters {
class TimeJerkObjective;
}
namespace ompl_kino_ro::evaluation {
class TrajectoryValidator;
}

namespace ompl_kino_ro::planners {

// The search machinery lives in src/planners (not installed); the planner holds it by pointer.
class EdgeConnector;
class GuideSampler;
class KinoTree;
class PositionIndex;
class SolutionSampler;
class SolutionShortcutter;
struct Edge;
struct TreeNode;
enum class RegionalAttempt : int;

class KinoRRTstar : public ::ompl::base::Planner {
 public:
  /// What the last solve() did (read after it returns).
  struct Statistics {
    unsigned long iterations = 0;                 ///< samples drawn
    unsigned long samples_rejected_informed = 0;  ///< samples that cannot improve the best solution
    unsigned long samples_without_parent = 0;     ///< samples no near node reaches (feasibly, cheaply enough)
    unsigned long steer_cost_calls = 0;           ///< J*-only steer calls
    unsigned long steer_calls = 0;                ///< full steer calls (coefficients, then limits and collision)
    // Regional optimization (RO), per solve: ro_path_edges <= ro_edges <= pieces × ro_successes,
    // ro_nodes <= ro_edges, ro_successes <= ro_calls.
    unsigned long ro_eligible = 0;         ///< colliding edges that passed the gates (NeedOptimize)
    unsigned long ro_calls = 0;            ///< optimizer runs (ChooseParent and goal edges)
    unsigned long ro_successes = 0;        ///< runs that gave an edge passing every test of a direct edge
    unsigned long ro_goal_calls = 0;       ///< of ro_calls, on goal edges
    unsigned long ro_goal_successes = 0;   ///< goal edges attached through RO
    unsigned long ro_nodes = 0;            ///< nodes created with an RO edge (junction nodes included)
    unsigned long ro_edges = 0;            ///< RO edges attached to the tree (ro_nodes + goal re-attachments)
    unsigned long ro_path_edges = 0;       ///< RO edges on the returned tree solution (front end)
    unsigned long ro_qp_solves = 0;        ///< QP solves inside the regional optimizer
    unsigned long ro_skipped_budget = 0;   ///< eligible RO candidates not tried because the RO budget was spent
    double ro_time_s = 0.0;                ///< wall time inside regionalConnect()
    unsigned long improvements = 0;        ///< solutions published (each passed the independent check)
    unsigned long shortcut_attempts = 0;   ///< iterations spent on shortcutting the best solution
    unsigned long shortcut_successes = 0;  ///< shortcuts spliced into the tree (each made the best solution cheaper)
    double guide_time_s = 0.0;             ///< included in the planning time
    /// When the tree first reached the goal (before its independent check), from the start of
    /// solve(); -1 if never. The search time of the first solution.
    double first_solution_time_s = -1.0;
    double first_solution_cost = 0.0;
    /// When the first solution that passed the independent check was published (exact in the
    /// ProblemDefinition), from the start of solve(); -1 if none. The headline time.
    double first_exact_solution_time_s = -1.0;
    double front_end_cost = 0.0;              ///< best checked tree solution at the end of the loop
    double refine_time_s = 0.0;               ///< included in the planning time
    bool refined = false;                     ///< the returned trajectory is the refiner's
    optimization::ClearanceReport clearance;  ///< the refiner's clearance step (refine_clearance > 0)
    std::string refine_status;                ///< optimization::toString(RefineStatus) of the refiner's run, "" if none
    unsigned long checks = 0;                 ///< independent checks run (tree improvements and the refined trajectory)
    unsigned long checks_failed = 0;          ///< of those, rejected (a planner bug if a tree solution)
    double validation_time_s = 0.0;           ///< total time of the independent checks
    bool validated = false;                   ///< the returned exact solution passed the independent check
    std::string validation_message;           ///< the last failed check's reason, "" if none failed
    bool stopped_by_iterations = false;       ///< the search ended at max_iterations
    double finish_time_s = 0.0;               ///< from the end of the search to the return of solve() (refine, check)
    double solve_time_s = 0.0;
    double steerCallsPerSample() const {
      return iterations ? static_cast<double>(steer_cost_calls + steer_calls) / static_cast<double>(iterations) : 0.0;
    }
  };

  explicit KinoRRTstar(const ::ompl::control::SpaceInformationPtr& si);
  ~KinoRRTstar() override;

  ::ompl::base::PlannerStatus solve(const ::ompl::base::PlannerTerminationCondition& ptc) override;
  void clear() override;
  void setup() override;
  void getPlannerData(::ompl::base::PlannerData& data) const override;

  /// All options at once (validated: std::invalid_argument names the first one out of range).
  void setOptions(const KinoRRTstarOptions& options);
  const KinoRRTstarOptions& options() const { return options_; }
  /// One parameter by its OMPL name, from text (for the CLI). Throws std::invalid_argument for an
  /// unknown name (listing the valid names and ranges), a malformed value or a value outside the
  /// parameter's range. OMPL's params().setParam() runs the same check and returns false instead
  /// (OMPL 1.5 catches the exception and logs its message).
  void setParameter(const std::string& name, const std::string& value);

  // OMPL-style accessors; meaning, units and ranges: kinoRRTstarParameters() (docs/planner.md).
  // Each setter throws std::invalid_argument for a value outside the parameter's range.
  void setRho(double rho) { set("rho", rho); }
  double getRho() const { return options_.rho; }
  void setVMax(double v) { set("v_max", v); }
  double getVMax() const { return options_.v_max; }
  void setAMax(double a) { set("a_max", a); }
  double getAMax() const { return options_.a_max; }
  void setJMax(double j) { set("j_max", j); }
  double getJMax() const { return options_.j_max; }
  void setRegionalOptimization(bool on) { set("regional_optimization", on); }
  bool getRegionalOptimization() const { return options_.regional.enabled; }
  void setRoPieces(int j) { set("ro_pieces", j); }
  int getRoPieces() const { return options_.regional.optimizer.pieces; }
  void setRoMaxAttempts(int n) { set("ro_max_attempts", n); }
  int getRoMaxAttempts() const { return options_.regional.max_attempts; }
  void setRoJunctionNodes(bool on) { set("ro_junction_nodes", on); }
  bool getRoJunctionNodes() const { return options_.regional.junction_nodes; }
  void setRoTimeFraction(double f) { set("ro_time_fraction", f); }
  double getRoTimeFraction() const { return options_.regional.time_fraction; }
  void setNearCostBound(double seconds) { set("near_cost_bound", seconds); }
  double getNearCostBound() const { return options_.near_cost_bound_s; }
  void setMaxNearCandidates(int n) { set("max_near_candidates", n); }
  int getMaxNearCandidates() const { return options_.max_near_candidates; }
  void setRewire(bool on) { set("rewire", on); }
  bool getRewire() const { return options_.rewire; }
  void setTimeEnlargement(bool on) { set("time_enlargement", on); }
  bool getTimeEnlargement() const { return options_.time_enlargement; }
  void setRefine(bool on) { set("refine", on); }
  bool getRefine() const { return options_.refine; }
  void setRefineClearance(double m) { set("refine_clearance", m); }
  double getRefineClearance() const { return options_.refine_clearance.target_margin_m; }
  void setSeed(unsigned long seed) { set("seed", seed); }
  unsigned long getSeed() const { return options_.seed; }
  void setGuide(bool on) { set("guide", on); }
  bool getGuide() const { return options_.guide; }
  void setGuideCellSize(double m) { set("guide_cell_size", m); }
  double getGuideCellSize() const { return options_.guide_path.cell_size_m; }
  void setUniformFraction(double f) { set("uniform_fraction", f); }
  double getUniformFraction() const { return options_.sampler.uniform_fraction; }
  void setSampleSpeedMean(double v) { set("sample_speed_mean", v); }
  double getSampleSpeedMean() const { return options_.sampler.speed_mean; }
  void setSampleSpeedSigma(double s) { set("sample_speed_sigma", s); }
  double getSampleSpeedSigma() const { return options_.sampler.speed_sigma; }
  void setSampleLateralSigma(double s) { set("sample_lateral_sigma", s); }
  double getSampleLateralSigma() const { return options_.sampler.lateral_sigma; }
  void setSampleVerticalSigma(double s) { set("sample_vertical_sigma", s); }
  double getSampleVerticalSigma() const { return options_.sampler.vertical_sigma; }
  void setSampleHeadingSigma(double s) { set("sample_heading_sigma", s); }
  double getSampleHeadingSigma() const { return options_.sampler.heading_sigma; }
  void setSampleFrontierFraction(double f) { set("sample_frontier_fraction", f); }
  double getSampleFrontierFraction() const { return options_.sampler.frontier_fraction; }
  void setSampleFrontierWindow(double m) { set("sample_frontier_window", m); }
  double getSampleFrontierWindow() const { return options_.sampler.frontier_window_m; }
  void setSampleFrontierStall(int n) { set("sample_frontier_stall", n); }
  int getSampleFrontierStall() const { return options_.sampler.frontier_stall_samples; }
  void setMaxTreeSize(int n) { set("max_tree_size", n); }
  int getMaxTreeSize() const { return options_.max_tree_size; }

  void setDeterministic(bool on) { set("deterministic", on); }
  bool getDeterministic() const { return options_.budget.deterministic; }
  void setMaxIterations(unsigned long n) { set("max_iterations", n); }
  unsigned long getMaxIterations() const { return options_.budget.max_iterations; }
  void setRefineTimeBudget(double s) { set("refine_time_budget", s); }
  double getRefineTimeBudget() const { return options_.budget.refine_time_s; }

  /// The limits the problem promises (its WorldValidityChecker's, i.e. KinoSetup's SetupOptions),
  /// against which every exact solution is checked; valid after setup().
  const dynamics::DynamicLimits& problemLimits() const { return problem_limits_; }
  /// The limits the search plans with: the problem's, tightened by v_max/a_max/j_max where those
  /// are set and smaller (a larger value is clamped to the problem's, with a warning).
  const dynamics::DynamicLimits& planningLimits() const { return limits_; }

  const Statistics& statistics() const { return stats_; }
  /// The best front-end (tree) trajectory of the last solve; empty if none.
  const core::PiecewiseTrajectory& frontEndTrajectory() const { return front_end_; }
  /// The returned trajectory (refined or front-end); empty if none.
  const core::PiecewiseTrajectory& solutionTrajectory() const { return solution_; }
  const std::vector<Eigen::Vector3d>& guidePath() const { return guide_path_; }
  /// Every node's cost equals its parent's plus its edge's stored cost (1e-9 relative), which is
  /// the edge's own ρT + ½∫|j|² (1e-6 relative); every edge starts at the parent's state and ends
  /// at the node's (1e-6); parent/child links agree. For tests.
  bool treeIsConsistent() const;
  /// Tree edges that came from the regional optimizer (for tests of the RO counters).
  unsigned long regionalEdgesInTree() const;

 private:
  using Clock = std::chrono::steady_clock;
  struct GoalTarget {
    dynamics::KinoState x;
    TreeNode* node = nullptr;  ///< in the tree once connected
  };
  struct Candidate {
    TreeNode* node;
    double bound;  ///< lower bound or exact total, depending on the phase
    double steer;  ///< J* of the steer (or the lower bound before it is computed)
  };
  struct RoCandidate {
    TreeNode* node;
    double bound;               ///< node cost + J*: a lower bound on the cost through an RO edge
    core::PolySegment segment;  ///< the colliding optimal edge
  };

  void freeMemory();
  /// Seeds the sampler's generator from `seed` (0: from OMPL's RNG); clear() and the first solve
  /// after a seed change call it.
  void seedRng();
  void resolveProblemSettings();
  bool initialize(const ::ompl::base::PlannerTerminationCondition& ptc, ::ompl::base::PlannerStatus& status);
  double lowerBound(const dynamics::KinoState& a, const dynamics::KinoState& b) const;
  double costToGoBound(const dynamics::KinoState& x);
  double costFromStartBound(const dynamics::KinoState& x);
  TreeNode* insert(const dynamics::KinoState& x, TreeNode* parent, Edge edge);
  /// For an RO edge with junction nodes on: inserts the nodes of all but its last piece under
  /// `parent` and returns the last of them with the last piece in `edge`; else returns `parent`.
  TreeNode* insertJunctionNodes(TreeNode* parent, Edge& edge);
  void backwardNear(const dynamics::KinoState& x, double upper);
  /// The next sample: near the best solution (share solution_sampler.fraction once one exists), else
  /// from the guide sampler (guided or uniform).
  bool sampleState(dynamics::KinoState& x);
  /// After an improvement: the solution sampler follows the new best trajectory.
  void followBestSolution();
  /// Whether this iteration is a shortcut attempt (count-based share shortcut.fraction of the
  /// iterations once a solution exists).
  bool shortcutDue();
  /// One shortcut attempt on the best solution (solution_shortcut.h); splices a success into the
  /// tree, then publishes the improvement.
  void shortcutBestSolution();
  /// K(n) of the near sets for the current tree size.
  std::size_t nearCandidates() const;
  TreeNode* chooseParent(const dynamics::KinoState& x, double upper);
  void tryConnectGoal(TreeNode* node);
  /// The full NeedOptimize test with `gates`, then connector_->regionalConnect() within the RO
  /// time budget, timed.
  RegionalAttempt tryRegional(const core::PolySegment& colliding, const optimization::NeedOptimizeOptions& gates,
                              Edge& out);
  /// RO edges on the tree path from the root to `goal`.
  unsigned long regionalEdgesOnPath(const TreeNode* goal) const;
  /// Counts an RO edge attached to the tree (and a node, if it made one).
  void noteRegionalEdge(bool new_node);
  void rewire(TreeNode* node);
  void noteClosest(TreeNode* node);
  TreeNode* bestGoal() const;
  void publishIfImproved();
  void attachGoal(GoalTarget& g, TreeNode* parent, Edge edge);
  /// The independent check (evaluation::TrajectoryValidator, the problem's limits, start and goal
  /// states); counts and times it.
  bool passesCheck(const core::PiecewiseTrajectory& t, const dynamics::KinoState& start,
                   const dynamics::KinoState& goal);
  void publish(const core::PiecewiseTrajectory& t, double cost, bool approximate, double difference);
  void reportIntermediate(const TreeNode* goal);
  ::ompl::base::PlannerStatus finish();
  /// The refiner on the checked front-end, within the refine budget; publishes its result if it
  /// passes the check.
  void refineFrontEnd();
  double elapsed() const;
  /// The RO budget runs on the work clock (ro_budget_clock = work, or deterministic mode).
  bool roBudgetOnWorkClock() const;
  bool searchBudgetLeft(const ::ompl::base::PlannerTerminationCondition& ptc);
  /// The running solve()'s termination condition answers true. Polled within a sample (each
  /// candidate edge, each RO attempt, each rewiring), so the deadline ends a long sample early.
  bool stopRequested() const;

  /// Sets one option through the parameter table (range check), then marks what it invalidates.
  template <class T>
  void set(const std::string& name, T value) {
    kinoRRTstarParameters().set(options_, name, value);
    afterChange(name);
  }
  void afterChange(const std::string& name);
  void declareParameters();

  KinoRRTstarOptions options_;

  // Resolved at setup().
  const ::ompl::control::SpaceInformation* siC_;
  std::shared_ptr<const collision::World> world_;
  dynamics::DynamicLimits problem_limits_;  // the WorldValidityChecker's: what "exact" promises
  dynamics::DynamicLimits limits_;          // planning limits: the problem's, tightened by the parameters
  dynamics::DynamicLimits edge_limits_;     // with the safety margin
  std::unique_ptr<evaluation::TrajectoryValidator> validator_;
  double rho_ = dynamics::kDefaultRho;
  std::shared_ptr<adapters::TimeJerkObjective> objective_;

  // Search state.
  std::mt19937_64 rng_;
  bool rng_seeded_ = false;
  std::unique_ptr<EdgeConnector> connector_;
  std::unique_ptr<PositionIndex> index_;
  std::unique_ptr<GuideSampler> sampler_;
  std::unique_ptr<SolutionSampler> solution_sampler_;
  double sampled_solution_cost_ = std::numeric_limits<double>::infinity();  // the solution solution_sampler_ holds
  std::unique_ptr<SolutionShortcutter> shortcutter_;
  double shortcut_credit_ = 0.0;  // accumulated share of iterations owed to shortcutting
  std::unique_ptr<KinoTree> tree_;
  std::vector<TreeNode*> roots_;
  std::vector<GoalTarget> goals_;
  std::vector<Eigen::Vector3d> guide_path_;
  TreeNode* closest_ = nullptr;
  double closest_distance_ = std::numeric_limits<double>::infinity();
  double published_cost_ = std::numeric_limits<double>::infinity();  // last tree cost checked
  double checked_cost_ = std::numeric_limits<double>::infinity();    // best tree solution that passed
  core::PiecewiseTrajectory checked_;
  dynamics::KinoState checked_start_, checked_goal_;  // the end states checked_ was checked against
  core::PiecewiseTrajectory front_end_, solution_;
  Clock::time_point solve_start_;
  const ::ompl::base::PlannerTerminationCondition* ptc_ = nullptr;  // while solve() runs
  Statistics stats_;
  std::vector<Candidate> candidates_;                     // scratch
  std::vector<RoCandidate> ro_list_;                      // scratch
  std::vector<collision::CollisionInterval> intervals_;   // scratch
  optimization::NeedOptimizeOptions gates_, goal_gates_;  // resolved at initialization
  bool initialized_ = false;

  // Progress properties (read by Benchmark from another thread).
  std::atomic<double> best_cost_{std::numeric_limits<double>::infinity()};
  std::atomic<unsigned long> iterations_{0}, tree_size_{0}, ro_calls_{0}, ro_successes_{0}, ro_nodes_{0},
      ro_path_edges_{0};
};

}  // namespace ompl_kino_ro::planners
