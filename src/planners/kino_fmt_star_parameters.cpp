// KinoFMTstar's parameter table: the one place of every parameter's OMPL name, range and doc.
#include "ompl_kino_ro/planners/kino_fmt_star_options.h"

namespace ompl_kino_ro::planners {

namespace {

using Options = KinoFMTstarOptions;
using Table = ParameterTable<Options>;

template <class T, class... Args>
Table::Parameter row(Args&&... args) {
  return Table::row<T>(std::forward<Args>(args)...);
}

Table makeTable() {
  constexpr bool kSetup = true;  // the change takes effect at the next setup()
  return Table(
      "KinoFMTstar",
      {
          row<double>(
              "rho", [](Options& o) -> double& { return o.rho; }, "0.:1.:1000.",
              "ρ of J = ∫(ρ + ½\\|j\\|²)dt (cost units per second); 0 = the problem's TimeJerkObjective's ρ, "
              "or 50 if the objective is another one",
              kSetup),
          row<double>(
              "v_max", [](Options& o) -> double& { return o.v_max; }, "0.:0.5:50.",
              "speed limit (m/s); 0 = the problem's (WorldValidityChecker's). It may only tighten the problem's "
              "limit: a larger value is clamped to it (with a warning), since exact solutions are checked against "
              "the problem's limits",
              kSetup),
          row<double>(
              "a_max", [](Options& o) -> double& { return o.a_max; }, "0.:0.5:50.",
              "acceleration limit (m/s²); 0 = the problem's; tightens only, as v_max", kSetup),
          row<double>(
              "j_max", [](Options& o) -> double& { return o.j_max; }, "0.:1.:200.",
              "jerk limit (m/s³); 0 = the problem's; tightens only, as v_max", kSetup),
          row<bool>(
              "regional_optimization", [](Options& o) -> bool& { return o.regional.enabled; }, "0,1",
              "regional optimization of the lazily checked edge when it collides (1: kFMT*-w/, 0: kFMT*-w/o)", kSetup),
          row<int>(
              "ro_pieces", [](Options& o) -> int& { return o.regional.optimizer.pieces; }, "2:1:4",
              "pieces j a colliding edge is split into by the regional optimizer", kSetup),
          row<int>(
              "ro_max_calls", [](Options& o) -> int& { return o.regional.max_calls_per_batch; }, "0:10:100000",
              "regional optimizer calls per batch at most (a count: the same budget in deterministic mode)"),
          row<int>(
              "batch_size", [](Options& o) -> int& { return o.batch.size; }, "0:100:1000000",
              "samples of the first batch; when the dynamic programming finds no solution the batch grows by "
              "as many samples as drawn so far, keeping its tree (the planner stays complete); 0 = "
              "batch_samples_per_meter × the guide's length, clamped to [200, 2000]"),
          row<double>(
              "batch_samples_per_meter", [](Options& o) -> double& { return o.batch.samples_per_meter; },
              "0.1:0.5:100.", "density of the automatic batch size along the guide (samples per m)"),
          row<double>(
              "near_cost_bound", [](Options& o) -> double& { return o.near_cost_bound_s; }, "0.5:0.25:5.",
              "neighbourhood cost bound R in seconds of J/ρ: the forward (backward) neighbours of a state are "
              "the states it reaches (that reach it) with J* <= ρR, as KinoRRTstar's near sets"),
          row<int>(
              "max_near_candidates", [](Options& o) -> int& { return o.max_near_candidates; }, "5:5:200",
              "neighbourhood candidates that get a steer call per query at most (smallest lower bound first)"),
          row<double>(
              "goal_shot_distance", [](Options& o) -> double& { return o.goal_shot_distance_m; }, "0.:1.:1000.",
              "a goal within this distance (m) of a newly connected state gets a direct edge try from it (the "
              "authors' kFMT*: 10 m); 0 = goals are reached only through the neighbourhoods"),
          row<bool>(
              "time_enlargement", [](Options& o) -> bool& { return o.time_enlargement; }, "0,1",
              "re-solve an edge at longer durations when the optimal one violates a limit (paper §III-A)", kSetup),
          row<unsigned long>(
              "seed", [](Options& o) -> unsigned long& { return o.seed; }, "",
              "seed of the planner's random numbers; 0 = drawn from OMPL's RNG (reproducible with "
              "ompl::RNG::setSeed), else every solve after clear() repeats the same sequence"),
          row<bool>(
              "guide", [](Options& o) -> bool& { return o.guide; }, "0,1",
              "compute a geometric guide path (A* on a coarse grid) that biases the sampler (KinoRRTstar's)"),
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
          row<bool>(
              "deterministic", [](Options& o) -> bool& { return o.deterministic; }, "0,1",
              "count-based budgets only (guide and local A* by their expansion caps; the RO budget is a count "
              "anyway): with a seed and max_samples the trajectory is bit-identical across runs and processes"),
          row<unsigned long>(
              "max_samples", [](Options& o) -> unsigned long& { return o.max_samples; }, "",
              "draw no new batch once this many samples are drawn in a solve (0 = no limit): the count-based "
              "end of the search"),
      });
}

}  // namespace

const ParameterTable<KinoFMTstarOptions>& kinoFMTstarParameters() {
  static const Table table = makeTable();
  return table;
}

void KinoFMTstarOptions::validate() const { kinoFMTstarParameters().validate(*this); }

}  // namespace ompl_kino_ro::planners
