#pragma once
// The options of KinodynamicAstar, one nested struct per component, each default written once here.
// The ranges and the documentation of the user-settable ones are in the planner's parameter table
// (kinodynamicAstarParameters(), printed in docs/planner.md).

#include "ompl_kino_ro/planners/parameter_table.h"

namespace ompl_kino_ro::planners {

/// The constant-jerk motion primitives: the product of `jerk_levels` values per axis and
/// `duration_levels` durations; combinations with |j| above the jerk limit are left out.
struct JerkPrimitiveOptions {
  int jerk_levels = 5;      ///< jerk values per axis (the paper: 5)
  double max_jerk = 5.0;    ///< J (m/s³), the largest level per axis; 0 = the jerk limit (capped by it)
  double min_jerk = 0.0;    ///< smallest non-zero level (m/s³): > 0 = geometric levels; 0 = even spacing
  double duration_s = 0.5;  ///< τ (s) of the longest primitive (the paper: 0.5 s)
  int duration_levels = 2;  ///< durations τ k / n, k = 1..n
};

/// The hashed closed set over (position, velocity) cells, finer near obstacles.
struct ClosedSetOptions {
  double position_cell_m = 0.5;    ///< cell edge in position (m)
  double velocity_cell_mps = 1.0;  ///< cell edge in velocity (m/s)
  int refinement_levels = 3;       ///< halvings of both cell edges near obstacles (0 = uniform)
};

/// The search order and its proven bound.
struct SearchBoundOptions {
  double heuristic_weight = 1.5;      ///< final suboptimality bound w; 1 = optimal in the search space
  double initial_weight = 1.5;        ///< bound of the first search phase (<= w: one phase)
  bool limit_aware_heuristic = true;  ///< h = the limit-aware bound; false: h = J*
  bool geodesic_guidance = true;      ///< order the focal set by an obstacle-aware estimate
  double geodesic_cell_m = 0.5;       ///< grid cell (m) of that estimate's distance field
  double fallback_weight = 3.0;       ///< bound of the restart after a fruitless first phase (<= w: none)
  int fallback_expansions = 60'000;   ///< expansions without a solution that make the first phase fruitless
};

/// The one-shot optimal steer to the goal.
struct GoalShotOptions {
  double distance_m = 15.0;      ///< a popped node within this distance of a goal tries it
  bool time_enlargement = true;  ///< re-solve a limit-violating goal edge at longer durations
};

struct KinodynamicAstarOptions {
  double rho = 0.0;  ///< ρ of J = ∫(ρ + ½|j|²)dt; 0 = the problem's TimeJerkObjective's
  /// Dynamic limits (m/s, m/s², m/s³); 0 = the WorldValidityChecker's (KinoSetup: 7 / 5 / 15).
  double v_max = 0.0, a_max = 0.0, j_max = 0.0;
  JerkPrimitiveOptions primitives;
  ClosedSetOptions closed_set;
  SearchBoundOptions bound;
  GoalShotOptions goal_shot;
  int max_nodes = 5'000'000;    ///< memory bound: open entries + expanded nodes
  double max_cpu_time_s = 0.0;  ///< stop after this CPU time of the solving thread (s); 0 = no CPU bound

  /// Throws std::invalid_argument naming the first option outside its range (the parameter table).
  void validate() const;
};

/// KinodynamicAstar's parameter table: OMPL names, ranges and docs of every option above.
const ParameterTable<KinodynamicAstarOptions>& kinodynamicAstarParameters();

}  // namespace ompl_kino_ro::planners
