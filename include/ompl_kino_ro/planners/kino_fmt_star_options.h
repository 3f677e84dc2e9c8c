#pragma once
// The options of KinoFMTstar, one nested struct per component, each default written once here (the
// guide and the sampler are KinoRRTstar's own structs: both planners draw from the same sampler).
// The ranges and the documentation of the user-settable ones are in the planner's parameter table
// (kinoFMTstarParameters(), printed in docs/planner.md).

#include "ompl_kino_ro/optimization/regional_optimizer.h"
#include "ompl_kino_ro/planners/kino_rrt_star_options.h"
#include "ompl_kino_ro/planners/parameter_table.h"

namespace ompl_kino_ro::planners {

/// The batch of samples the dynamic programming runs over, and how it grows when it fails.
struct SampleBatchOptions {
  /// Samples of the first batch (each failed batch grows by as many as drawn so far); 0 = samples_per_meter ×
  /// the guide's length, clamped to [min_auto_size, max_auto_size].
  int size = 0;
  double samples_per_meter = 3.0;  ///< the automatic size's density along the guide (the authors' code: 3)
  int min_auto_size = 200;         ///< the automatic size at least
  int max_auto_size = 2000;        ///< the automatic size at most (the authors' sample pool)
};

/// Regional optimization of the lazily checked colliding edge (paper Alg. 3 in a batch planner).
struct BatchRegionalOptions {
  bool enabled = true;                               ///< kFMT*-w/ (true) or kFMT*-w/o (false)
  optimization::RegionalOptimizerOptions optimizer;  ///< pieces j, iterations, weights, local A*
  /// Optimizer calls per batch at most: a count, so the budget is the same in deterministic mode.
  /// The authors' code bounds RO by a pool of 100 intermediate nodes; 100 calls (~1-3 ms each) took
  /// most of a 1 s budget in the cave without connecting more states, 20 did better there.
  int max_calls_per_batch = 20;
};

/// KinoRRTstar's sampler with half its lateral spread: a batch's states must connect among
/// themselves through narrow gaps without a growing tree's frontier or RO on every sample, and
/// 0.5 m found first solutions in cave and corridor where 1 m did not within the same samples
/// (docs/planner.md § kFMT*). No fast speed prior: kRRT*'s switches to it once a solution exists,
/// a batch is drawn before any; with a quarter of fast (7 m/s) states a 2000-sample forest batch
/// connected 120 states and no goal (test KinoFMTstarOracle, forest seed 2).
inline GuideSamplerOptions batchSamplerOptions() {
  GuideSamplerOptions o;
  o.lateral_sigma = 0.5;
  o.fast_speed_fraction = 0.0;
  return o;
}

struct KinoFMTstarOptions {
  double rho = 0.0;  ///< ρ of J = ∫(ρ + ½|j|²)dt; 0 = the problem's TimeJerkObjective's
  /// Dynamic limits (m/s, m/s², m/s³); 0 = the WorldValidityChecker's; they only tighten the problem's.
  double v_max = 0.0, a_max = 0.0, j_max = 0.0;
  SampleBatchOptions batch;
  BatchRegionalOptions regional;
  double near_cost_bound_s = 3.0;  ///< neighbourhood cost bound R in seconds of J/ρ (KinoRRTstar's default)
  /// Steer calls per neighbourhood at most (smallest lower bound first); twice KinoRRTstar's 30:
  /// each state is reached by one lazy check per expansion of a neighbour, not by a stream of samples.
  int max_near_candidates = 60;
  bool time_enlargement = true;
  /// A goal within this distance (m) of a newly connected state gets a direct edge try from it, as
  /// in the authors' kFMT* (10 m); 0 = goals only through the neighbourhoods.
  double goal_shot_distance_m = 10.0;
  unsigned long seed = 0;  ///< 0 = drawn from OMPL's RNG
  bool guide = true;       ///< compute a guide path to bias the sampler
  GuideOptions guide_path;
  GuideSamplerOptions sampler = batchSamplerOptions();  ///< its frontier window is unused: a batch has no tree progress
  /// Count-based budgets only (guide and local A* by their expansion caps): with a seed and
  /// max_samples (or a termination that reads no clock) the trajectory is bit-identical across runs.
  bool deterministic = false;
  unsigned long max_samples = 0;  ///< no new batch once this many samples are drawn (0 = no limit)

  /// Throws std::invalid_argument naming the first option outside its range (the parameter table).
  void validate() const;
};

/// KinoFMTstar's parameter table: OMPL names, ranges and docs of every option above that a user can set.
const ParameterTable<KinoFMTstarOptions>& kinoFMTstarParameters();

}  // namespace ompl_kino_ro::planners
