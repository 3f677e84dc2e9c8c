#pragma once
// kRRT* with regional optimization (RO) and an optional refiner: an asymptotically optimizing tree
// search over the triple integrator whose edges are optimal-time BVP solutions; edges that collide
// are handed to a fast regional optimizer instead of being dropped, which finds first solutions
// through narrow passages much sooner. With RO off this is plain kRRT* (the paper's kRRT*-w/o).
//
// Per sample (paper Alg. 1): Sample (guide-biased, algorithm-notes §5) -> BackwardNear ->
// ChooseParent (Alg. 2, RO on colliding candidates) -> TryConnectGoal (RO too) -> ForwardNear ->
// Rewire (with cost propagation to descendants, notes §3.4). Near sets are cost-bounded reachable
// neighbourhoods (J* <= near_cost_bound·ρ, notes §2): a grid over node positions gives the
// candidates within v_max·bound, a lower bound ρ·max(|Δp|/v_max, |Δv|/a_max) prunes them, at most
// max_near_candidates get a steer call. Informed pruning (notes §3.5): a node is kept only if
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
struct Edge;
struct TreeNode;

class KinoRRTstar : public ::ompl::base::Planner {
 public:
  /// What the last solve() did (read after it returns).
  struct Statistics {
    unsigned long iterations = 0;        ///< samples drawn
    unsigned long steer_cost_calls = 0;  ///< J*-only steer calls
    unsigned long steer_calls = 0;       ///< full steer calls (coefficients, then limits and collision)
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

  /// ρ of J = ∫(ρ + ½|j|²)dt (cost units per second). 0 (default) = the problem's
  /// TimeJerkObjective's ρ, or 50 if the objective is another one. Range 1-1000.
  void setRho(double rho);
  double getRho() const { return rho_param_; }
  /// Dynamic limits (m/s, m/s², m/s³) on the Euclidean norms; 0 (default) = the
  /// WorldValidityChecker's limits. Planned edges respect them exactly (with a 1e-3 relative margin
  /// so the re-propagated PathControl stays valid).
  void setVMax(double v);
  double getVMax() const { return v_max_param_; }
  void setAMax(double a);
  double getAMax() const { return a_max_param_; }
  void setJMax(double j);
  double getJMax() const { return j_max_param_; }
  /// Regional optimization on colliding edges in ChooseParent and TryConnectGoal (true:
  /// kRRT*-w/, false: kRRT*-w/o).
  void setRegionalOptimization(bool on);
  bool getRegionalOptimization() const { return ro_; }
  /// RO: pieces j a colliding edge is split into (notes §13.3: 2). Range 2-4.
  void setRoPieces(int j);
  int getRoPieces() const { return ro_pieces_; }
  /// RO: optimizer calls allowed per sample in ChooseParent (candidates in ascending cost). 1-10.
  void setRoMaxAttempts(int n);
  int getRoMaxAttempts() const { return ro_max_attempts_; }
  /// RO: a successful j-piece edge enters the tree as j nodes, one per junction state (paper
  /// §III-D, notes §7.7: the midpoint node), and every one of them is a near-set candidate (the
  /// reference indexes only the end node, or none). The junction usually lies in the free
  /// passage the optimizer found, so later samples can grow the tree from there. false: one
  /// j-piece edge to the sample.
  void setRoJunctionNodes(bool on) { ro_junction_nodes_ = on; }
  bool getRoJunctionNodes() const { return ro_junction_nodes_; }
  /// RO time budget: a regional optimization is attempted only while the time spent in RO is at
  /// most this share of the elapsed solve time (0-1; 1 = no budget). RO calls cost ~1 ms and mostly
  /// fail in open scenes; the budget bounds the loss of iteration rate there, while in narrow gaps
  /// (where few samples get a direct parent anyway) RO still runs often. The share is scaled down
  /// by min(1, (successes + 1) / (0.1 calls + 1)): RO that keeps failing gets less time.
  void setRoTimeFraction(double f);
  double getRoTimeFraction() const { return ro_time_fraction_; }
  /// Near-set cost bound R in seconds of J/ρ: candidates are nodes with J* <= ρR (notes §2; the
  /// reference uses R = 4, a ~30 m ball). Range 0.5-5.
  void setNearCostBound(double seconds);
  double getNearCostBound() const { return near_cost_bound_s_; }
  /// At most this many near-set candidates get a steer call per query (smallest lower bound
  /// first). Range 5-200.
  void setMaxNearCandidates(int n);
  int getMaxNearCandidates() const { return max_near_candidates_; }
  /// Rewire after each insertion (RRT*); false gives a kinodynamic RRT with best-parent choice.
  void setRewire(bool on) { rewire_ = on; }
  bool getRewire() const { return rewire_; }
  /// Re-solve at longer durations when the optimal edge violates a limit (paper §III-A).
  void setTimeEnlargement(bool on);
  bool getTimeEnlargement() const { return time_enlargement_; }
  /// Post-process the best trajectory with the refiner (paper §III-E); the returned trajectory is
  /// the refined one when the refiner succeeds and its result passes the independent check.
  void setRefine(bool on) { refine_ = on; }
  bool getRefine() const { return refine_; }
  /// Seed of the planner's random numbers. 0 (default) = drawn from OMPL's RNG (reproducible via
  /// ompl::RNG::setSeed); non-zero = every solve after clear() repeats the same sequence.
  void setSeed(unsigned long seed);
  unsigned long getSeed() const { return seed_; }
  /// Compute a geometric guide path (A* on a coarse grid) to bias the sampler (notes §5.2a).
  void setGuide(bool on) { guide_ = on; }
  bool getGuide() const { return guide_; }
  /// Guide grid cell (m). Range 0.1-1.
  void setGuideCellSize(double m);
  double getGuideCellSize() const { return guide_options_.cell_size_m; }
  /// Sampler (guide_sampler.h): probability of a uniform sample (keeps probabilistic
  /// completeness), mean speed, speed / lateral / vertical / heading standard deviations.
  void setUniformFraction(double f);
  double getUniformFraction() const { return sampler_options_.uniform_fraction; }
  void setSampleSpeedMean(double v);
  double getSampleSpeedMean() const { return sampler_options_.speed_mean; }
  void setSampleSpeedSigma(double s);
  double getSampleSpeedSigma() const { return sampler_options_.speed_sigma; }
  void setSampleLateralSigma(double s);
  double getSampleLateralSigma() const { return sampler_options_.lateral_sigma; }
  void setSampleVerticalSigma(double s);
  double getSampleVerticalSigma() const { return sampler_options_.vertical_sigma; }
  void setSampleHeadingSigma(double s);
  double getSampleHeadingSigma() const { return sampler_options_.heading_sigma; }
  /// Before the first solution, this share of guided samples comes from ±window m around the
  /// tree's progress along the guide (guide_sampler.h). Fraction in [0, 1], window 1-50 m.
  void setSampleFrontierFraction(double f);
  double getSampleFrontierFraction() const { return sampler_options_.frontier_fraction; }
  void setSampleFrontierWindow(double m);
  double getSampleFrontierWindow() const { return sampler_options_.frontier_window_m; }
  /// After this many guided samples without progress along the guide the frontier window is
  /// dropped (whole guide sampled) until the progress advances; 0 = never (guide_sampler.h).
  void setSampleFrontierStall(int n);
  int getSampleFrontierStall() const { return sampler_options_.frontier_stall_samples; }
  /// Stop growing the tree at this many nodes (memory bound). Range 1e3-1e6.
  void setMaxTreeSize(int n);
  int getMaxTreeSize() const { return max_tree_size_; }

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

  // Parameters.
  double rho_param_ = 0, v_max_param_ = 0, a_max_param_ = 0, j_max_param_ = 0;
  bool ro_ = true;
  int ro_pieces_ = 2, ro_max_attempts_ = 1;
  bool ro_junction_nodes_ = true;
  double ro_time_fraction_ = 0.25;
  double near_cost_bound_s_ = 3.0;
  int max_near_candidates_ = 30;
  bool rewire_ = true, time_enlargement_ = true, refine_ = false, guide_ = true;
  unsigned long seed_ = 0;
  GuideOptions guide_options_;
  GuideSamplerOptions sampler_options_;
  int max_tree_size_ = 200000;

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
