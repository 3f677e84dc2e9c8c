#pragma once
// The options of KinoRRTstar, one nested struct per component, each default written once here.
// The ranges and the documentation of the user-settable ones are in the planner's parameter table
// (kinoRRTstarParameters(), printed in docs/planner.md).

#include "ompl_kino_ro/optimization/regional_optimizer.h"
#include "ompl_kino_ro/planners/parameter_table.h"

namespace ompl_kino_ro::planners {

/// The geometric guide path (A* on a coarse grid) that biases the sampler.
struct GuideOptions {
  double cell_size_m = 0.25;      ///< grid cell (m); 0.1-0.5 is sensible
  double heuristic_weight = 2.0;  ///< weighted A* (>= 1; 1 = optimal on the grid)
  double min_clearance_m =
      0.0;  ///< a cell is passable if its centre has at least this clearance (m, robot radius excluded)
  double max_time_s = 0.25;  ///< give up after this (the planner then samples without a guide)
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

/// Regional optimization of colliding edges (paper Alg. 2, Alg. 3).
struct RegionalEdgeOptions {
  bool enabled = true;                               ///< kRRT*-w/ (true) or kRRT*-w/o (false)
  optimization::RegionalOptimizerOptions optimizer;  ///< pieces j, iterations, weights, local A*
  int max_attempts = 1;                              ///< optimizer calls per sample in ChooseParent
  bool junction_nodes = true;                        ///< a successful j-piece edge enters the tree as j nodes
  double time_fraction = 0.25;  ///< RO time budget: share of the elapsed solve time (1 = no budget)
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
  bool refine = false;     ///< back-end refiner (ProposedRefiner) after the search
  unsigned long seed = 0;  ///< 0 = drawn from OMPL's RNG
  bool guide = true;       ///< compute a guide path to bias the sampler
  GuideOptions guide_path;
  GuideSamplerOptions sampler;
  SolutionSamplerOptions solution_sampler;
  int max_tree_size = 200000;  ///< node cap (memory bound)

  /// Throws std::invalid_argument naming the first option outside its range (the parameter table).
  void validate() const;
};

/// KinoRRTstar's parameter table: OMPL names, ranges and docs of every option above that a user
/// can set.
const ParameterTable<KinoRRTstarOptions>& kinoRRTstarParameters();

}  // namespace ompl_kino_ro::planners
