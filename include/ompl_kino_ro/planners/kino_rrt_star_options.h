#pragma once
// The options of KinoRRTstar, one nested struct per component, each default written once here.
// The ranges and the documentation of the user-settable ones are in the planner's parameter table
// (kinoRRTstarParameters(), printed in docs/planner.md).

#include "ompl_kino_ro/optimization/clearance_options.h"
#include "ompl_kino_ro/optimization/regional_optimizer.h"
#include "ompl_kino_ro/planners/parameter_table.h"

#include <string>
#include <vector>

namespace ompl_kino_ro::planners {

/// The geometric guide path (A* on a coarse grid) that biases the sampler.
struct GuideOptions {
  double cell_size_m = 0.25;      ///< grid cell (m); 0.1-0.5 is sensible
  double heuristic_weight = 2.0;  ///< weighted A* (>= 1; 1 = optimal on the grid)
  double min_clearance_m =
      0.0;  ///< a cell is passable if its centre has at least this clearance (m, robot radius excluded)
  double max_time_s =
      0.25;  ///< give up after this (the planner then samples without a guide); not in deterministic mode
  /// Node expansions at most, both passes together: the count-based equivalent of max_time_s
  /// (~3 µs an expansion in the cave, so ~0.3 s), the only limit in deterministic mode.
  int max_expansions = 100000;
};

/// The guide-biased state sampler.
struct GuideSamplerOptions {
  double uniform_fraction = 0.1;     ///< probability of a uniform sample, in [0, 1]
  double speed_mean = 4.0;           ///< μ (m/s)
  double speed_sigma = 1.5;          ///< σ_s (m/s)
  double lateral_sigma = 1.0;        ///< σ_h (m)
  double vertical_sigma = 0.5;       ///< σ_v (m)
  double heading_sigma = 0.3;        ///< σ_ψ (rad)
  double frontier_fraction = 0.7;    ///< share of guided samples near the tree's progress, in [0, 1]
  double frontier_window_m = 7.0;    ///< half-width of that window along the guide (m)
  int frontier_stall_samples = 300;  ///< guided samples without progress before the window is dropped (0 = never)
  double fast_speed_fraction = 1.0;  ///< μ_fast = this·v_max (used if larger than μ; 0 = never)
  double fast_share = 0.25;          ///< share of guided samples with μ_fast before the first solution (all after)
  int max_tries = 50;
};

/// Informed sampling once a solution exists: full states (p, v, a) near the best trajectory.
struct SolutionSamplerOptions {
  double fraction = 0.5;            ///< share of samples drawn near the best solution once one exists, in [0, 1]
  double position_sigma_m = 1.0;    ///< σ_p per axis (m), before the scale k
  double velocity_sigma = 1.0;      ///< σ_v per axis (m/s), before k
  double acceleration_sigma = 0.5;  ///< σ_a per axis (m/s²), before k
  double min_scale = 0.1;           ///< k is log-uniform in [min_scale, max_scale]
  double max_scale = 1.0;
  double max_speedup = 1.3;  ///< the best path's (v, a) are sped up by λ, log-uniform in [1, max_speedup]
  int max_tries = 20;
};

/// Kinodynamic shortcutting of the best solution once one exists (src/planners/solution_shortcut.h):
/// two states on the best trajectory joined by the optimal steer, spliced into the tree if the
/// edge is feasible and cheaper than the stretch it replaces.
struct SolutionShortcutOptions {
  /// Share of the iterations spent on one shortcut attempt instead of a sample once a solution
  /// exists, in [0, 1): count-based (every 1/fraction-th iteration), so deterministic runs stay
  /// deterministic; 0 = off.
  double fraction = 0.3;
  double min_span_s = 0.5;  ///< shortest stretch of the path a shortcut replaces (s)
  double node_snap_probability =
      0.5;  ///< each end is the nearest path node (else an interior state) with this probability
  /// Clearance (m) every shortcut edge keeps from the obstacles (robot radius excluded), at least
  /// kRefinerShortcutClearanceM when the planner refines (src/planners/solution_shortcut.h). 1 cm:
  /// against 5 cm, the median cost at 1 s drops 2-12 % in every scene (docs/planner.md § Measured).
  double min_clearance_m = 0.01;
};

/// The shortcut clearance (m) a front end for the back-end refiners needs: with 1 cm (and 2 mm)
/// the paper's refiner failed on taut forest front ends of `bench --suite backend`, with 5 cm not
/// (docs/planner.md § Measured). The planner uses at least this with `refine` on, and the backend
/// suite's front end sets it.
inline constexpr double kRefinerShortcutClearanceM = 0.05;

/// Regional optimization of colliding edges (paper Alg. 2, Alg. 3).
struct RegionalEdgeOptions {
  /// kRRT*-w/ (true) or kRRT*-w/o (false). Off by default: in the issue 10 study RO raised
  /// neither success nor the cost at 1 s in any scene or preset and slowed the first solution
  /// 1.2-2.3× (docs/planner.md § Measured).
  bool enabled = false;
  /// The repair method by name (optimization::toString(RegionalMethod)); setup() writes it into
  /// optimizer.method.
  std::string method = "paper";
  optimization::RegionalOptimizerOptions optimizer;  ///< pieces j, iterations, weights, local A*
  /// Optimizer calls per sample in ChooseParent: the colliding candidates that pass `gates`, in
  /// ascending cost, until the first success; 0 = no limit (the authors' rule; the RO budget
  /// bounds the work).
  int max_attempts = 0;
  bool junction_nodes = true;  ///< a successful j-piece edge enters the tree as j nodes
  /// RO budget: a call is made only while the RO share of the solve is at most this (1 = no
  /// budget), measured on `budget_clock`.
  double time_fraction = 0.25;
  /// The budget also shrinks with the observed success rate: × min(1, (successes + 1) / (0.1 calls + 1)).
  bool budget_adapts = true;
  /// What the budget's share is measured in: "work" (deterministic: samples drawn, an RO call
  /// counting as `call_cost_samples` samples; the local A* of RO then has no wall-clock limit
  /// either, only its expansion cap) or "wall" (wall-clock time inside RO against the elapsed
  /// solve time, machine- and load-dependent).
  std::string budget_clock = "work";
  /// The work clock's price of one RO call, in samples (docs/planner.md § RO budget: measured
  /// ~13-15 on forest, corridor and walls).
  double call_cost_samples = 14.0;
  /// NeedOptimize of a ChooseParent candidate (the paper's version: one re-emerging interval,
  /// 2-5 m, <= 0.5 s colliding; progress > 3 m in the paper preset, measured from the start).
  optimization::NeedOptimizeOptions gates;
  /// true: the goal edge passes `gates` too (before issue 10); false: only the collision shape
  /// (optimization::collisionShapeGates(), as both versions of the authors' code).
  bool goal_uses_gates = false;
};

/// Budgets: how the search ends and what may read a clock. Every budget that reads a clock (the RO
/// budget on the wall clock, the guide's 0.25 s, the refiner's deadline) has a count-based
/// equivalent that deterministic mode uses instead (the RO budget then runs on the work clock).
struct BudgetOptions {
  /// Count-based budgets only: with a seed and a termination that does not read a clock
  /// (max_iterations), the trajectory is bit-identical across runs and processes.
  bool deterministic = false;
  unsigned long max_iterations = 0;  ///< end the search after this many samples (0 = no limit)
  /// Wall time (s) the refiner may take after the termination condition (not in deterministic
  /// mode, where its QP solve cap alone bounds it); when it runs out the front-end is returned.
  double refine_time_s = 0.004;
};

struct KinoRRTstarOptions {
  double rho = 0.0;  ///< ρ of J = ∫(ρ + ½|j|²)dt; 0 = the problem's TimeJerkObjective's
  /// Dynamic limits (m/s, m/s², m/s³); 0 = the WorldValidityChecker's.
  double v_max = 0.0, a_max = 0.0, j_max = 0.0;
  RegionalEdgeOptions regional;
  double near_cost_bound_s = 3.0;  ///< near-set bound R in seconds of J/ρ
  int max_near_candidates = 30;    ///< steer calls per near-set query at most (the floor of K(n))
  /// K(n) = max(max_near_candidates, ⌈near_log_factor·ln n⌉) for a tree of n nodes (RRT*'s k_n ∝ log n)
  double near_log_factor = 3.5;
  bool rewire = true;
  bool rewire_goal = true;  ///< a node made cheaper by a rewire tries the goal again
  bool time_enlargement = true;
  bool refine = false;                              ///< back-end refiner (ProposedRefiner) after the search
  optimization::ClearanceOptions refine_clearance;  ///< the refiner's clearance step (off by default)
  unsigned long seed = 0;                           ///< 0 = drawn from OMPL's RNG
  bool guide = true;                                ///< compute a guide path to bias the sampler
  GuideOptions guide_path;
  GuideSamplerOptions sampler;
  SolutionSamplerOptions solution_sampler;
  SolutionShortcutOptions shortcut;
  int max_tree_size = 200000;  ///< node cap (memory bound)
  BudgetOptions budget;
  /// > 0: near sets are the authors' fixed Euclidean balls of this radius (m) around the state
  /// extrapolated by 0.25 R backwards (parents) or 0.75 R forwards (rewiring), R = near_cost_bound_s,
  /// with no cost filter and no candidate cap (docs/reference.md §2); 0: the cost-bounded set.
  double near_ball_radius_m = 0.0;
  /// The preset last applied ("default" or "paper"; see applyPreset()).
  std::string preset = "default";

  /// Throws std::invalid_argument naming the first option outside its range (the parameter table).
  void validate() const;
};

/// The presets: "default" (the defaults above) and "paper" (the authors' benchmark front end:
/// their sampler widths and speed prior, no uniform samples, no frontier window, fixed 29.9 m
/// neighbour balls at R = 4 without a candidate cap, no time enlargement in the steer, their
/// NeedOptimize gates with the progress test, every eligible candidate tried, no RO budget, 29 RO
/// solves; docs/planner.md § Presets).
const std::vector<std::string>& presetNames();
/// Sets every option a preset covers to the values of preset `options.preset` and leaves the others
/// (ρ, limits, seed, refine, regional_optimization, guide, max_tree_size) alone. Throws
/// std::invalid_argument for an unknown preset name.
void applyPreset(KinoRRTstarOptions& options);

/// KinoRRTstar's parameter table: OMPL names, ranges and docs of every option above that a user
/// can set.
const ParameterTable<KinoRRTstarOptions>& kinoRRTstarParameters();

}  // namespace ompl_kino_ro::planners
