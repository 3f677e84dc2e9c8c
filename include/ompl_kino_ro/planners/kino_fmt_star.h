#pragma once
// Kinodynamic FMT* (kFMT*) with optional regional optimization (RO): a batch planner over the
// triple integrator whose edges are optimal-time BVP solutions, with the same sampler, the same
// cost-bounded neighbourhoods and the same edge tests as KinoRRTstar. With RO on this is the
// paper's kFMT*-w/, with RO off kFMT*-w/o: one planner, one parameter.
//
// Per batch (Janson et al.'s FMT*, with the kinodynamic neighbourhoods of KinoRRTstar): n states are
// drawn from the guide-biased sampler; the start is the only open node. Repeatedly the open node z
// of least cost-to-come is taken; for every unvisited state x among z's forward neighbours (the
// states z reaches with J* <= ρR), the open state y among x's backward neighbours (and z) minimising
// cost(y) + J*(y -> x) is found, and only that one edge is checked (lazily: limits with time
// enlargement, then continuous collision). A free edge opens x with y as parent. A colliding one is,
// with RO on, handed to the regional optimizer (within a per-batch call budget); a successful
// optimized edge opens x too. A state opened within goal_shot_distance of a goal tries the goal edge
// directly (the authors' shot). Then z is closed. The batch succeeds when a goal state is taken from
// the open set (its cost is then the least of any path in the batch's graph, up to the lazy
// checks); it fails when the open set runs empty. A failed batch grows by as many more samples as
// drawn so far: the tree is kept, its states are opened again, edges that failed are not checked
// again; so the planner stays probabilistically complete. It stops at the first solution, at
// max_samples or when the termination condition fires.
//
// The solution is reported exact only after the independent check (evaluation/trajectory_validator.h,
// against the problem's limits and its start and goal states); without one, the path to the
// connected state closest to the goal is reported as approximate.
//
// Neighbourhoods are computed lazily: a state's forward neighbours (over the unvisited states) when
// it is taken from the open set, its backward neighbours (cached) the first time it is considered.
//
// @par External documentation
// H. Ye, T. Liu, C. Xu, F. Gao, "Integrating Fast Regional Optimization into Sampling-based
// Kinodynamic Planning for Multirotor Flight", §IV-C (kFMT* with and without RO).
// L. Janson, E. Schmerling, A. Clark, M. Pavone, "Fast Marching Tree: a Fast Marching Sampling-Based
// Method for Optimal Motion Planning in Many Dimensions", IJRR 2015.
// E. Schmerling, L. Janson, M. Pavone, "Optimal Sampling-Based Motion Planning under Differential
// Constraints: the Drift Case with Linear Affine Dynamics", CDC 2015.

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
#include "ompl_kino_ro/planners/kino_fmt_star_options.h"

namespace ompl_kino_ro::adapters {
class TimeJerkObjective;
}

namespace ompl_kino_ro::planners {

class EdgeConnector;
class KinoTree;
struct Edge;
struct TreeNode;

class KinoFMTstar : public ::ompl::base::Planner {
 public:
  /// What the last solve() did (read after it returns).
  struct Statistics {
    unsigned long batches = 0;              ///< batches run (a failed batch is followed by a larger one)
    unsigned long samples = 0;              ///< samples drawn, all batches
    unsigned long sample_failures = 0;      ///< draws whose positions all collided (sampler max_tries)
    unsigned long expansions = 0;           ///< open states taken, all batches
    unsigned long edge_checks = 0;          ///< lazy edge checks (one per considered state and expansion)
    unsigned long edge_checks_skipped = 0;  ///< the edge had failed before (a batch grown from a failed one)
    unsigned long goal_shots = 0;           ///< direct goal edges tried (goal_shot_distance)
    unsigned long steer_cost_calls = 0;     ///< J*-only steer calls
    unsigned long steer_calls = 0;          ///< full steer calls
    unsigned long ro_calls = 0, ro_successes = 0;
    unsigned long ro_skipped_budget = 0;  ///< colliding edges not optimized because the batch's RO budget was spent
    double guide_time_s = 0.0;            ///< included in the planning time
    /// Where the solve's time went (s, steady clock): neighbourhood queries (J* steers included),
    /// lazy edge checks (steer, limits, collision), regional optimization, sampling.
    double near_time_s = 0.0, check_time_s = 0.0, ro_time_s = 0.0, sample_time_s = 0.0;
    std::size_t tree_size = 0;            ///< connected states when the search ended
    double first_solution_time_s = -1.0;  ///< when a batch reached the goal (before its check); -1 if never
    double solution_cost = 0.0;           ///< J of the returned solution (exact or approximate)
    bool validated = false;               ///< the returned exact solution passed the independent check
    std::string validation_message;       ///< the failed check's reason, "" if none failed
    double validation_time_s = 0.0;
    bool stopped_by_samples = false;  ///< the search ended at max_samples
    double solve_time_s = 0.0;
  };

  explicit KinoFMTstar(const ::ompl::control::SpaceInformationPtr& si);
  ~KinoFMTstar() override;

  ::ompl::base::PlannerStatus solve(const ::ompl::base::PlannerTerminationCondition& ptc) override;
  void clear() override;
  void setup() override;
  void getPlannerData(::ompl::base::PlannerData& data) const override;

  /// All options at once (validated: std::invalid_argument names the first one out of range).
  void setOptions(const KinoFMTstarOptions& options);
  const KinoFMTstarOptions& options() const { return options_; }
  /// One parameter by its OMPL name, from text (for the CLI); std::invalid_argument for an unknown
  /// name (listing the valid ones), a malformed value or a value outside the parameter's range.
  void setParameter(const std::string& name, const std::string& value);

  // OMPL-style accessors; meaning, units and ranges: kinoFMTstarParameters() (docs/planner.md).
  void setRegionalOptimization(bool on) { set("regional_optimization", on); }
  bool getRegionalOptimization() const { return options_.regional.enabled; }
  void setBatchSize(int n) { set("batch_size", n); }
  int getBatchSize() const { return options_.batch.size; }
  void setNearCostBound(double seconds) { set("near_cost_bound", seconds); }
  double getNearCostBound() const { return options_.near_cost_bound_s; }
  void setMaxNearCandidates(int n) { set("max_near_candidates", n); }
  int getMaxNearCandidates() const { return options_.max_near_candidates; }
  void setSeed(unsigned long seed) { set("seed", seed); }
  unsigned long getSeed() const { return options_.seed; }
  void setDeterministic(bool on) { set("deterministic", on); }
  bool getDeterministic() const { return options_.deterministic; }
  void setMaxSamples(unsigned long n) { set("max_samples", n); }
  unsigned long getMaxSamples() const { return options_.max_samples; }

  /// The limits exact solutions are checked against (the problem's); valid after setup().
  const dynamics::DynamicLimits& problemLimits() const { return problem_limits_; }
  /// The limits the search plans with (the problem's, tightened by v_max/a_max/j_max).
  const dynamics::DynamicLimits& planningLimits() const { return limits_; }
  const Statistics& statistics() const { return stats_; }
  /// The returned trajectory of the last solve (exact or approximate); empty if none.
  const core::PiecewiseTrajectory& solutionTrajectory() const { return solution_; }

 private:
  struct Batch;  // samples, neighbourhoods, open set, tree of one batch (kino_fmt_star_search.cpp)
  using Clock = std::chrono::steady_clock;

  bool initialize(const ::ompl::base::PlannerTerminationCondition& ptc, ::ompl::base::PlannerStatus& status);
  /// Draws `n` more samples into the sample set (stops early when the termination condition fires).
  void drawSamples(std::size_t n, const ::ompl::base::PlannerTerminationCondition& ptc);
  /// The batch size: the option, or the automatic size from the guide's length.
  std::size_t batchSize() const;
  /// Adds the samples drawn since the last call to the batch (the first call builds it: starts,
  /// goals, the roots); after a failed batch the tree is kept and its states are opened again.
  void growBatch();
  /// The dynamic programming until a goal is taken from the open set (true) or it runs empty.
  bool runBatch(const ::ompl::base::PlannerTerminationCondition& ptc);
  /// The states `center` reaches (forward) or that reach it (backward) with J* <= ρR: the
  /// max_near_candidates with the smallest lower bound, plus every goal within the bound
  /// (forward: only unvisited states and unreached goals; backward: no goals).
  template <class Out>
  void nearStates(std::uint32_t center, bool forward, Out& out);
  /// The lazy check of parent -> child (limits, collision; on a collision, with RO on, its regional
  /// optimization within the batch's call budget); a failure is remembered and not checked again.
  bool tryEdge(std::uint32_t parent, std::uint32_t child, Edge& e);
  /// Gives a new tree node its OMPL state and notes it if it is the closest to the goal so far.
  void noteConnected(TreeNode* node);
  /// Connects `child` under `parent` (a goal already connected moves to the cheaper parent).
  void attach(std::uint32_t child, std::uint32_t parent, Edge e);
  /// The authors' direct shot: a goal within goal_shot_distance of a new state tries its edge.
  void tryGoalShots(std::uint32_t from);
  ::ompl::base::PlannerStatus finish();
  void freeBatch();
  double elapsed() const;

  template <class T>
  void set(const std::string& name, T value) {
    kinoFMTstarParameters().set(options_, name, value);
    afterChange(name);
  }
  void afterChange(const std::string& name);
  void declareParameters();

  KinoFMTstarOptions options_;

  // Resolved at setup().
  std::shared_ptr<const collision::World> world_;
  dynamics::DynamicLimits problem_limits_, limits_, edge_limits_;
  double rho_ = dynamics::kDefaultRho;
  std::shared_ptr<adapters::TimeJerkObjective> objective_;
  std::unique_ptr<EdgeConnector> connector_;
  std::vector<collision::CollisionInterval> intervals_;  // scratch of the RO eligibility test

  // The problem and the samples of the current solve.
  std::mt19937_64 rng_;
  bool rng_seeded_ = false;
  std::vector<dynamics::KinoState> starts_, goals_, samples_;
  std::vector<Eigen::Vector3d> guide_path_;
  std::unique_ptr<Batch> batch_;
  core::PiecewiseTrajectory solution_;
  Statistics stats_;
  Clock::time_point solve_start_;

  // Progress properties (read by Benchmark from another thread).
  std::atomic<double> best_cost_{std::numeric_limits<double>::infinity()};
  std::atomic<unsigned long> samples_count_{0}, batches_count_{0}, ro_calls_{0}, ro_successes_{0};
};

}  // namespace ompl_kino_ro::planners
