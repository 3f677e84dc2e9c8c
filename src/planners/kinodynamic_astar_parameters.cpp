// KinodynamicAstar's parameter table: the one place of every parameter's OMPL name, range and doc.
#include "ompl_kino_ro/planners/kinodynamic_astar_options.h"

namespace ompl_kino_ro::planners {

namespace {

using Options = KinodynamicAstarOptions;
using Table = ParameterTable<Options>;

Table makeTable() {
  // A change of the search space or of the costs starts a new search at the next solve(); only
  // max_nodes applies to a search in progress.
  constexpr bool kNewSearch = true;
  return Table(
      "KinodynamicAstar",
      {
          Table::row<double>(
              "rho", [](Options& o) -> double& { return o.rho; }, "0.:1.:1000.",
              "ρ of J = ∫(ρ + ½\\|j\\|²)dt (cost units per second); 0 = the problem's TimeJerkObjective's ρ, "
              "or 50 if the objective is another one",
              kNewSearch),
          Table::row<double>(
              "v_max", [](Options& o) -> double& { return o.v_max; }, "0.:0.5:50.",
              "speed limit (m/s) on the Euclidean norm; 0 = the WorldValidityChecker's (7 from KinoSetup). "
              "Planned edges keep a 1e-3 relative margin",
              kNewSearch),
          Table::row<double>(
              "a_max", [](Options& o) -> double& { return o.a_max; }, "0.:0.5:50.",
              "acceleration limit (m/s²); 0 = the WorldValidityChecker's (5 from KinoSetup)", kNewSearch),
          Table::row<double>(
              "j_max", [](Options& o) -> double& { return o.j_max; }, "0.:0.5:200.",
              "jerk limit (m/s³) of the primitives and the goal edge; 0 = the WorldValidityChecker's (15 from "
              "KinoSetup). 2.5 is the limit the authors' released kA* used",
              kNewSearch),
          Table::row<int>(
              "jerk_levels", [](Options& o) -> int& { return o.primitives.jerk_levels; }, "2:1:9",
              "jerk values per axis in [-J, J] (J = primitive_jerk); combinations whose norm exceeds the jerk "
              "limit are left out. The paper: 5",
              kNewSearch),
          Table::row<double>(
              "primitive_jerk", [](Options& o) -> double& { return o.primitives.max_jerk; }, "0.:0.5:200.",
              "J (m/s³), the largest jerk per axis of a primitive, capped by the jerk limit; 0 = the jerk "
              "limit. It caps the primitives only: the goal edge may use the whole limit",
              kNewSearch),
          Table::row<double>(
              "primitive_jerk_min", [](Options& o) -> double& { return o.primitives.min_jerk; }, "0.:0.5:200.",
              "smallest non-zero jerk level (m/s³): > 0 makes the levels geometric from it to J (5 levels, 5 "
              "and J = 15: 0, ±5, ±15); 0 = evenly spaced in [-J, J]",
              kNewSearch),
          Table::row<double>(
              "primitive_duration", [](Options& o) -> double& { return o.primitives.duration_s; }, "0.05:0.05:2.",
              "τ (s), the longest primitive duration (the paper: 0.5 s)", kNewSearch),
          Table::row<int>(
              "duration_levels", [](Options& o) -> int& { return o.primitives.duration_levels; }, "1:1:4",
              "n: the primitives last τk/n, k = 1..n (1: only τ)", kNewSearch),
          Table::row<double>(
              "position_cell", [](Options& o) -> double& { return o.closed_set.position_cell_m; }, "0.05:0.05:5.",
              "closed-set cell edge in position (m); smaller cells keep more distinct nodes (closer to "
              "optimal, slower)",
              kNewSearch),
          Table::row<double>(
              "velocity_cell", [](Options& o) -> double& { return o.closed_set.velocity_cell_mps; }, "0.05:0.05:5.",
              "closed-set cell edge in velocity (m/s)", kNewSearch),
          Table::row<int>(
              "cell_refinement_levels", [](Options& o) -> int& { return o.closed_set.refinement_levels; }, "0:1:6",
              "near obstacles the cells shrink: a state with clearance c < position_cell uses cells halved l "
              "times, the smallest l with position_cell / 2^l <= c, at most this many (0: uniform cells)",
              kNewSearch),
          Table::row<double>(
              "heuristic_weight", [](Options& o) -> double& { return o.bound.heuristic_weight; }, "1.:0.1:10.",
              "w, the suboptimality bound of the final phase: the result costs at most w times the cheapest "
              "solution in the search space (1: the cheapest). A phase expands, among the open nodes with f = "
              "g + h <= w f_min, the one the guidance ranks first (focal search)",
              kNewSearch),
          Table::row<double>(
              "initial_weight", [](Options& o) -> double& { return o.bound.initial_weight; }, "1.:0.1:10.",
              "the first phase's bound w0 (<= w: one phase): phases run with w0, then 1 + (w_k - 1)/2, ... "
              "down to w, each from scratch but pruned by the best solution so far",
              kNewSearch),
          Table::row<double>(
              "fallback_weight", [](Options& o) -> double& { return o.bound.fallback_weight; }, "1.:0.1:10.",
              "when a phase has expanded fallback_expansions nodes without any solution, the search restarts "
              "once with this (greedier) bound, then continues down to w as after a first phase; <= the "
              "current bound: no fallback. It trades cost for success where the guidance leads into a pocket",
              kNewSearch),
          Table::row<int>(
              "fallback_expansions", [](Options& o) -> int& { return o.bound.fallback_expansions; },
              "1000:1000:50000000",
              "expansions without a solution after which a phase falls back (see fallback_weight)", kNewSearch),
          Table::row<bool>(
              "limit_aware_heuristic", [](Options& o) -> bool& { return o.bound.limit_aware_heuristic; }, "0,1",
              "1: h = min over T >= T_lb of J(T) (the limit-aware bound); 0: h = J* (the unconstrained steer "
              "cost). Both are admissible",
              kNewSearch),
          Table::row<bool>(
              "geodesic_guidance", [](Options& o) -> bool& { return o.bound.geodesic_guidance; }, "0,1",
              "order the focal set by an obstacle-aware estimate (the limit-aware bound with the distance "
              "replaced by a grid geodesic to the goal)",
              kNewSearch),
          Table::row<double>(
              "geodesic_cell", [](Options& o) -> double& { return o.bound.geodesic_cell_m; }, "0.1:0.05:2.",
              "grid cell (m) of the geodesic distance field", kNewSearch),
          Table::row<double>(
              "goal_shot_distance", [](Options& o) -> double& { return o.goal_shot.distance_m; }, "0.:1.:1000.",
              "a popped node within this distance (m) of a goal tries the optimal steer to it", kNewSearch),
          Table::row<bool>(
              "time_enlargement", [](Options& o) -> bool& { return o.goal_shot.time_enlargement; }, "0,1",
              "re-solve a goal edge that violates a limit at longer durations (paper §III-A)", kNewSearch),
          Table::row<int>(
              "max_nodes", [](Options& o) -> int& { return o.max_nodes; }, "1000:1000:50000000",
              "stop the search when the open entries (32 bytes each) plus the expanded nodes (~160 bytes each "
              "with their closed cells) reach this many"),
          Table::row<double>(
              "max_cpu_time", [](Options& o) -> double& { return o.max_cpu_time_s; }, "0.:1.:3600.",
              "stop the search when the solving thread has used this much CPU time in one solve() (s), as when "
              "the termination condition fires; 0 = no CPU bound. On a shared, loaded machine a wall-time "
              "budget mostly measures waiting for a core"),
      });
}

}  // namespace

const ParameterTable<KinodynamicAstarOptions>& kinodynamicAstarParameters() {
  static const Table table = makeTable();
  return table;
}

void KinodynamicAstarOptions::validate() const { kinodynamicAstarParameters().validate(*this); }

}  // namespace ompl_kino_ro::planners
