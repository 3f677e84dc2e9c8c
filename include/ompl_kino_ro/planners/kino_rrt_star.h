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
// are rejected before any near-set work. Anytime: runs until the termination condition, publishing
// every improvement; then optionally refines (back-end, paper §III-E) and validates the result
// independently (ompl/trajectory_validator.h) before calling it exact.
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

#include "ompl_kino_ro/collision/world.h"
#include "ompl_kino_ro/core/piecewise_trajectory.h"
#include "ompl_kino_ro/dynamics/trajectory_cost.h"
#include "ompl_kino_ro/dynamics/triple_integrator.h"
#include "ompl_kino_ro/planners/kino_rrt_star_options.h"

namespace ompl_kino_ro::adapters {
class TimeJerkObjective;
}

namespace ompl_kino_ro::planners {

// The search machinery lives in src/planners (not installed); the planner holds it by pointer.
class EdgeConnector;
class GuideSampler;
class KinoTree;
class PositionIndex;
class SolutionSampler;
struct Edge;
struct TreeNode;

class KinoRRTstar : public ::ompl::base::Planner {
 public:
  /// What the last solve() did (read after it returns).
  struct Statistics {
    unsigned long iterations = 0;                 ///< samples drawn
    unsigned long samples_rejected_informed = 0;  ///< samples that cannot improve the best solution
    unsigned long samples_without_parent = 0;     ///< samples no near node reaches (feasibly, cheaply enough)
    unsigned long steer_cost_calls = 0;           ///< J*-only steer calls
    unsigned long steer_calls = 0;                ///< full steer calls (coefficients, then limits and collision)
    unsigned long ro_calls = 0, ro_successes = 0;
    unsigned long ro_skipped_budget = 0;  ///< RO candidates not tried because the RO time budget was spent
    double ro_time_s = 0.0;               ///< wall time inside regionalConnect()
    unsigned long improvements = 0;       ///< published solutions
    double guide_time_s = 0.0;            ///< included in the planning time
    double first_solution_time_s = -1.0;  ///< from the start of solve(); -1 if none
    double first_solution_cost = 0.0;
    double front_end_cost = 0.0;  ///< best tree solution at the end of the loop
    double refine_time_s = 0.0;   ///< included in the planning time
    bool refined = false;         ///< the returned trajectory is the refiner's
    double validation_time_s = 0.0;
    bool validated = false;  ///< the returned exact solution passed the independent check
    std::string validation_message;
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

  void freeMemory();
  void resolveProblemSettings();
  bool initialize(const ::ompl::base::PlannerTerminationCondition& ptc, ::ompl::base::PlannerStatus& status);
  double lowerBound(const dynamics::KinoState& a, const dynamics::KinoState& b) const;
  double costToGoBound(const dynamics::KinoState& x);
  double costFromStartBound(const dynamics::KinoState& x);
  TreeNode* insert(const dynamics::KinoState& x, TreeNode* parent, Edge edge);
  /// For an RO edge with junction nodes on: inserts the nodes of all but its last piece under
  /// `parent` and returns the last of them with the last piece in `edge`; else returns `parent`.
  TreeNode* insertJunctionNodes(TreeNode* parent, Edge& edge);
  /// The next sample: near the best solution (share solution_sampler.fraction once one exists), else
  /// from the guide sampler (guided or uniform).
  bool sampleState(dynamics::KinoState& x);
  /// After an improvement: the solution sampler follows the new best trajectory.
  void followBestSolution();
  /// K(n) of the near sets for the current tree size.
  std::size_t nearCandidates() const;
  TreeNode* chooseParent(const dynamics::KinoState& x, double upper);
  void tryConnectGoal(TreeNode* node);
  /// connector_->regionalConnect() within the RO time budget, timed.
  bool tryRegional(const core::PolySegment& colliding, Edge& out);
  void rewire(TreeNode* node);
  void noteClosest(TreeNode* node);
  TreeNode* bestGoal() const;
  void publishIfImproved();
  void attachGoal(GoalTarget& g, TreeNode* parent, Edge edge);
  bool validateAndPublish(const core::PiecewiseTrajectory& t, const TreeNode* goal);
  void publish(const core::PiecewiseTrajectory& t, double cost, bool approximate, double difference);
  ::ompl::base::PlannerStatus finish();
  double elapsed() const;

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
  dynamics::DynamicLimits limits_;       // as configured (validity checker or parameters)
  dynamics::DynamicLimits edge_limits_;  // with the safety margin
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
  std::unique_ptr<KinoTree> tree_;
  std::vector<TreeNode*> roots_;
  std::vector<GoalTarget> goals_;
  std::vector<Eigen::Vector3d> guide_path_;
  TreeNode* closest_ = nullptr;
  double closest_distance_ = std::numeric_limits<double>::infinity();
  double published_cost_ = std::numeric_limits<double>::infinity();
  core::PiecewiseTrajectory front_end_, solution_;
  Clock::time_point solve_start_;
  Statistics stats_;
  std::vector<Candidate> candidates_;  // scratch
  bool initialized_ = false;

  // Progress properties (read by Benchmark from another thread).
  std::atomic<double> best_cost_{std::numeric_limits<double>::infinity()};
  std::atomic<unsigned long> iterations_{0}, tree_size_{0}, ro_calls_{0}, ro_successes_{0};
};

}  // namespace ompl_kino_ro::planners
