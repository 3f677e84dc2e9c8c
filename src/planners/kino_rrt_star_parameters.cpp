// KinoRRTstar's parameter table: the one place of every parameter's OMPL name, range and doc.
#include "ompl_kino_ro/planners/kino_rrt_star_options.h"

namespace ompl_kino_ro::planners {

namespace {

using Options = KinoRRTstarOptions;
using Table = ParameterTable<Options>;

template <class T, class... Args>
Table::Parameter row(Args&&... args) {
  return Table::row<T>(std::forward<Args>(args)...);
}

std::string wordList(const std::vector<std::string>& words) {
  std::string s;
  for (const std::string& w : words) s += (s.empty() ? "" : ",") + w;
  return s;
}

Table makeTable() {
  constexpr bool kSetup = true;  // the change takes effect at the next setup()
  return Table(
      "KinoRRTstar",
      {
          row<std::string>(
              "preset", [](Options& o) -> std::string& { return o.preset; }, wordList(presetNames()),
              "sets every option it covers at once (applied when set; later settings override it): "
              "`default`, or `paper` = the authors' benchmark front end (sampler widths, speed prior, fixed "
              "29.9 m neighbour balls, their NeedOptimize gates; docs/planner.md § Presets)",
              kSetup, applyPreset),
          row<double>(
              "rho", [](Options& o) -> double& { return o.rho; }, "0.:1.:1000.",
              "ρ of J = ∫(ρ + ½\\|j\\|²)dt (cost units per second); 0 = the problem's TimeJerkObjective's ρ, "
              "or 50 if the objective is another one",
              kSetup),
          row<double>(
              "v_max", [](Options& o) -> double& { return o.v_max; }, "0.:0.5:50.",
              "speed limit (m/s) on the Euclidean norm; 0 = the problem's (WorldValidityChecker's). It may only "
              "tighten the problem's limit: a larger value is clamped to it (with a warning), since exact "
              "solutions are checked against the problem's limits. Planned edges keep a 1e-3 relative margin so "
              "the re-propagated PathControl stays valid",
              kSetup),
          row<double>(
              "a_max", [](Options& o) -> double& { return o.a_max; }, "0.:0.5:50.",
              "acceleration limit (m/s²); 0 = the problem's; tightens only, as v_max", kSetup),
          row<double>(
              "j_max", [](Options& o) -> double& { return o.j_max; }, "0.:1.:200.",
              "jerk limit (m/s³); 0 = the problem's; tightens only, as v_max", kSetup),
          row<bool>(
              "regional_optimization", [](Options& o) -> bool& { return o.regional.enabled; }, "0,1",
              "regional optimization of colliding edges in ChooseParent and TryConnectGoal (1: kRRT*-w/, "
              "0: kRRT*-w/o)",
              kSetup),
          row<std::string>(
              "ro_method", [](Options& o) -> std::string& { return o.regional.method; }, "paper",
              "how a colliding edge is repaired: `paper` (equal-time pieces and attracting points, paper "
              "Alg. 3)",
              kSetup),
          row<int>(
              "ro_pieces", [](Options& o) -> int& { return o.regional.optimizer.pieces; }, "2:1:4",
              "pieces j a colliding edge is split into by the regional optimizer", kSetup),
          row<int>(
              "ro_max_iterations", [](Options& o) -> int& { return o.regional.optimizer.loop.max_iterations; },
              "1:1:100", "QP solves per regional optimization at most (time enlargements included)", kSetup),
          row<int>(
              "ro_max_attempts", [](Options& o) -> int& { return o.regional.max_attempts; }, "0:1:100",
              "regional optimizer calls per sample in ChooseParent: the colliding candidates that pass the "
              "gates, in ascending cost, until the first success; 0 = no limit"),
          row<double>(
              "ro_min_distance", [](Options& o) -> double& { return o.regional.gates.min_distance_m; }, "0.:0.5:100.",
              "ChooseParent RO gate: \\|Δp\\| of the colliding edge above this (m)"),
          row<double>(
              "ro_max_distance", [](Options& o) -> double& { return o.regional.gates.max_distance_m; }, "0.:0.5:1000.",
              "ChooseParent RO gate: \\|Δp\\| of the colliding edge below this (m)"),
          row<double>(
              "ro_max_collision_time", [](Options& o) -> double& { return o.regional.gates.max_collision_duration_s; },
              "0.:0.1:100.", "ChooseParent RO gate: colliding time of the edge at most this (s)"),
          row<double>(
              "ro_min_progress", [](Options& o) -> double& { return o.regional.gates.min_progress_m; }, "0.:0.5:100.",
              "ChooseParent RO gate: the sample at least this much farther from the start than the parent (m); "
              "0 = off"),
          row<bool>(
              "ro_goal_gates", [](Options& o) -> bool& { return o.regional.goal_uses_gates; }, "0,1",
              "1: the goal edge passes the ChooseParent gates too; 0: only the collision shape (one interval "
              "that re-emerges), as in the authors' code"),
          row<bool>(
              "ro_junction_nodes", [](Options& o) -> bool& { return o.regional.junction_nodes; }, "0,1",
              "a successful j-piece edge enters the tree as j nodes, one per junction state (paper §III-D), "
              "each a near-set candidate; 0: one j-piece edge to the sample"),
          row<double>(
              "ro_time_fraction", [](Options& o) -> double& { return o.regional.time_fraction; }, "0.:0.05:1.",
              "RO budget: an optimization is tried only while RO's share of the solve, on `ro_budget_clock`, "
              "is at most this (1 = no budget)"),
          row<bool>(
              "ro_budget_adapts", [](Options& o) -> bool& { return o.regional.budget_adapts; }, "0,1",
              "1: the RO budget is scaled by min(1, (successes + 1) / (0.1 calls + 1)), so it shrinks "
              "while RO keeps failing"),
          row<std::string>(
              "ro_budget_clock", [](Options& o) -> std::string& { return o.regional.budget_clock; }, "work,wall",
              "what the RO budget is measured in: `work` (samples drawn, one RO call = `ro_call_cost` samples, "
              "and no wall-clock limit in RO's local A*: a seeded run with an iteration budget is "
              "deterministic) or `wall` (wall-clock time in RO against the elapsed solve time)",
              kSetup),
          row<double>(
              "ro_call_cost", [](Options& o) -> double& { return o.regional.call_cost_samples; }, "0.:1.:1000.",
              "the `work` clock's price of one RO call, in samples"),
          row<double>(
              "near_cost_bound", [](Options& o) -> double& { return o.near_cost_bound_s; }, "0.5:0.25:5.",
              "near-set cost bound R in seconds of J/ρ: candidates are nodes with J* <= ρR"),
          row<int>(
              "max_near_candidates", [](Options& o) -> int& { return o.max_near_candidates; }, "5:5:200",
              "near-set candidates that get a steer call per query at most (smallest lower bound first)"),
          row<double>(
              "near_ball_radius", [](Options& o) -> double& { return o.near_ball_radius_m; }, "0.:1.:100.",
              "> 0: near sets are fixed Euclidean balls of this radius (m) around the state extrapolated by "
              "0.25 R backwards (parents) or 0.75 R forwards (rewiring), with no cost filter and no candidate "
              "cap (the authors' rule); 0: the cost-bounded set"),
          row<double>(
              "near_log_factor", [](Options& o) -> double& { return o.near_log_factor; }, "0.:0.5:50.",
              "near sets grow with the tree as RRT* requires: K(n) = max(max_near_candidates, "
              "⌈near_log_factor·ln n⌉) candidates for n nodes (0 = a fixed K)"),
          row<bool>(
              "rewire", [](Options& o) -> bool& { return o.rewire; }, "0,1",
              "rewire after each insertion (RRT*); 0 gives a kinodynamic RRT with best-parent choice"),
          row<bool>(
              "rewire_goal", [](Options& o) -> bool& { return o.rewire_goal; }, "0,1",
              "a node that a rewire made cheaper tries the goal edge again (the goal is in no near set, so "
              "otherwise only new nodes reach it)"),
          row<bool>(
              "time_enlargement", [](Options& o) -> bool& { return o.time_enlargement; }, "0,1",
              "re-solve an edge at longer durations when the optimal one violates a limit (paper §III-A)", kSetup),
          row<bool>(
              "refine", [](Options& o) -> bool& { return o.refine; }, "0,1",
              "post-process the best trajectory with the back-end refiner (paper §III-E); the refined one is "
              "returned when it passes the independent check"),
          row<double>(
              "refine_clearance", [](Options& o) -> double& { return o.refine_clearance.target_margin_m; },
              "0.:0.01:1.",
              "with refine = 1, the refiner's clearance step: desired clearance (m) from every obstacle, "
              "pursued as far as each part's free space allows (the middle of a narrower gap); 0 = off, the "
              "CLI's --margin auto = 0.15. Soft: the step's iterates are checked like the refiner's, and the "
              "returned trajectory passes the independent check"),
          row<unsigned long>(
              "seed", [](Options& o) -> unsigned long& { return o.seed; }, "",
              "seed of the planner's random numbers; 0 = drawn from OMPL's RNG (reproducible with "
              "ompl::RNG::setSeed), else every solve after clear() repeats the same sequence"),
          row<bool>(
              "guide", [](Options& o) -> bool& { return o.guide; }, "0,1",
              "compute a geometric guide path (A* on a coarse grid) that biases the sampler"),
          row<double>(
              "guide_cell_size", [](Options& o) -> double& { return o.guide_path.cell_size_m; }, "0.1:0.05:1.",
              "guide grid cell (m)"),
          row<double>(
              "uniform_fraction", [](Options& o) -> double& { return o.sampler.uniform_fraction; }, "0.:0.05:1.",
              "probability of a uniform sample (keeps probabilistic completeness)"),
          row<double>(
              "sample_speed_mean", [](Options& o) -> double& { return o.sampler.speed_mean; }, "0.5:0.5:10.",
              "guided samples: mean speed μ (m/s)"),
          row<double>(
              "sample_speed_sigma", [](Options& o) -> double& { return o.sampler.speed_sigma; }, "0.:0.25:5.",
              "guided samples: speed standard deviation (m/s)"),
          row<double>(
              "sample_lateral_sigma", [](Options& o) -> double& { return o.sampler.lateral_sigma; }, "0.:0.25:10.",
              "guided samples: horizontal offset from the guide, standard deviation (m)"),
          row<double>(
              "sample_vertical_sigma", [](Options& o) -> double& { return o.sampler.vertical_sigma; }, "0.:0.1:5.",
              "guided samples: vertical offset from the guide, standard deviation (m)"),
          row<double>(
              "sample_heading_sigma", [](Options& o) -> double& { return o.sampler.heading_sigma; }, "0.:0.05:3.",
              "guided samples: heading about +z from the guide's direction, standard deviation (rad)"),
          row<double>(
              "sample_frontier_fraction", [](Options& o) -> double& { return o.sampler.frontier_fraction; },
              "0.:0.1:1.",
              "before the first solution, this share of guided samples comes from a window around the "
              "tree's progress along the guide"),
          row<double>(
              "sample_frontier_window", [](Options& o) -> double& { return o.sampler.frontier_window_m; }, "1.:1.:50.",
              "half-width (m) of that window along the guide"),
          row<int>(
              "sample_frontier_stall", [](Options& o) -> int& { return o.sampler.frontier_stall_samples; },
              "0:100:10000",
              "after this many guided samples without progress along the guide the window is dropped (whole "
              "guide sampled) until the progress advances; 0 = never"),
          row<bool>(
              "deterministic", [](Options& o) -> bool& { return o.budget.deterministic; }, "0,1",
              "count-based budgets only (RO budget on the work clock, local A* and guide by expansion caps, refiner by "
              "its QP solve cap): with a seed and max_iterations the trajectory is bit-identical across runs and "
              "processes; 0 = the wall-clock budgets",
              kSetup),
          row<unsigned long>(
              "max_iterations", [](Options& o) -> unsigned long& { return o.budget.max_iterations; }, "",
              "end the search after this many samples (0 = only the termination condition ends it)"),
          row<double>(
              "refine_time_budget", [](Options& o) -> double& { return o.budget.refine_time_s; }, "0.:0.001:10.",
              "wall time (s) the refiner may use after the termination condition; it stops between QP solves and "
              "the checked front-end is returned (not in deterministic mode: there only its QP solve cap)"),
          row<double>(
              "sample_fast_speed_fraction", [](Options& o) -> double& { return o.sampler.fast_speed_fraction; },
              "0.:0.05:1.",
              "guided samples: the fast speed prior's mean μ_fast = this·v_max (used where larger than "
              "sample_speed_mean; 0 = no fast prior)"),
          row<double>(
              "sample_fast_share", [](Options& o) -> double& { return o.sampler.fast_share; }, "0.:0.05:1.",
              "share of guided samples drawn with μ_fast before the first solution (slow ones pass clutter, "
              "fast ones make short trajectories); once a solution exists all guided samples use μ_fast"),
          row<double>(
              "informed_fraction", [](Options& o) -> double& { return o.solution_sampler.fraction; }, "0.:0.05:1.",
              "once a solution exists, this share of samples are full states (p, v, a) near the best trajectory "
              "(the rest: guide and uniform samples, which keep the search complete)"),
          row<double>(
              "informed_position_sigma", [](Options& o) -> double& { return o.solution_sampler.position_sigma_m; },
              "0.:0.1:10.", "informed samples: position noise per axis, standard deviation before the scale (m)"),
          row<double>(
              "informed_velocity_sigma", [](Options& o) -> double& { return o.solution_sampler.velocity_sigma; },
              "0.:0.1:10.", "informed samples: velocity noise per axis, standard deviation before the scale (m/s)"),
          row<double>(
              "informed_acceleration_sigma",
              [](Options& o) -> double& { return o.solution_sampler.acceleration_sigma; }, "0.:0.1:10.",
              "informed samples: acceleration noise per axis, standard deviation before the scale (m/s²)"),
          row<double>(
              "informed_min_scale", [](Options& o) -> double& { return o.solution_sampler.min_scale; }, "0.01:0.05:10.",
              "informed samples: the noise scale k is log-uniform in [informed_min_scale, informed_max_scale]"),
          row<double>(
              "informed_max_scale", [](Options& o) -> double& { return o.solution_sampler.max_scale; }, "0.01:0.05:10.",
              "informed samples: upper end of the noise scale k"),
          row<double>(
              "informed_max_speedup", [](Options& o) -> double& { return o.solution_sampler.max_speedup; }, "1.:0.1:4.",
              "informed samples: the best trajectory's state at t is sped up by λ, log-uniform in [1, this] "
              "(v·λ, a·λ², then clamped to the limits), before the noise"),
          row<double>(
              "shortcut_fraction", [](Options& o) -> double& { return o.shortcut.fraction; }, "0.:0.05:0.95",
              "once a solution exists, this share of the iterations (count-based: deterministic) is a shortcut "
              "attempt instead of a sample: two states on the best trajectory joined by the optimal steer, "
              "spliced into the tree when feasible and cheaper than the stretch it replaces; 0 = off"),
          row<double>(
              "shortcut_min_span", [](Options& o) -> double& { return o.shortcut.min_span_s; }, "0.01:0.1:100.",
              "shortest stretch of the best trajectory a shortcut replaces (s); the span is log-uniform between "
              "this and the trajectory's duration"),
          row<double>(
              "shortcut_node_snap", [](Options& o) -> double& { return o.shortcut.node_snap_probability; }, "0.:0.1:1.",
              "probability that a shortcut end is the nearest tree node of the path (else an interior state of "
              "a path edge, which splits the edge)"),
          row<double>(
              "shortcut_clearance", [](Options& o) -> double& { return o.shortcut.min_clearance_m; }, "0.002:0.01:0.5",
              "clearance (m) a shortcut edge keeps from every obstacle (at least 2 mm: a shortcut touching an "
              "obstacle may fail the independent check's contact tolerance); a taut path leaves the back-end refiners "
              "no room (with 2 mm the paper's refiner failed on 2 of 5 forest front ends), but the clearance keeps the "
              "shortcuts out of the tightest passages (docs/planner.md § Convergence)"),
          row<int>(
              "max_tree_size", [](Options& o) -> int& { return o.max_tree_size; }, "1000:1000:1000000",
              "stop growing the tree at this many nodes (memory bound)"),
      });
}

}  // namespace

const ParameterTable<KinoRRTstarOptions>& kinoRRTstarParameters() {
  static const Table table = makeTable();
  return table;
}

void KinoRRTstarOptions::validate() const {
  kinoRRTstarParameters().validate(*this);
  refine_clearance.validate();
  regional.gates.validate();
}

}  // namespace ompl_kino_ro::planners
