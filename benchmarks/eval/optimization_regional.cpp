// Regional optimizer harvest study (issue 4): colliding tree-like edges harvested from seeded
// scenes (tests/optimization/edge_harvest.h), each repaired by the RegionalOptimizer and, for
// comparison, by time enlargement alone. Every RO success is re-validated independently (FCL
// ground truth every 1 ms, exact derivative maxima, boundary states, continuity).
//
//   eval_optimization_regional --scenes forest,corridor --edges 1000 --seed 1 --json ro.json
//     [--pieces 2] [--max-iterations 15] [--min-push 0.6] [--window 0.2] [--lambda-collision 300]
//
// Prints one table row per scene; --json writes the same numbers (and the options) to a file.

#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <random>

#include "../../tests/optimization/edge_harvest.h"
#include "../../tests/optimization/eval_support.h"
#include "../../tests/optimization/independent_check.h"
#include "ompl_kino_ro/optimization/regional_optimizer.h"
#include "ompl_kino_ro/scenes/scene_generators.h"

namespace {

using namespace ompl_kino_ro;

struct SceneReport {
  std::string scene;
  int edges = 0;
  long draws_colliding = 0;
  int ro_success = 0, independent_failures = 0, te_success = 0, te_long_success = 0;
  double mean_iterations = 0, mean_iterations_success = 0;
  okr_test::Summary time_us, time_us_success;
  std::map<std::string, int> statuses;
};

SceneReport run(const std::string& type, unsigned long seed, int count, const optimization::RegionalOptimizerOptions& o,
                bool worth_only) {
  const scenes::Scene scene = scenes::makeScene(type, seed);
  const std::shared_ptr<const collision::World> w = scenes::buildWorld(scene);
  const dynamics::DynamicLimits limits;
  okr_test::HarvestOptions ho;
  ho.limits = limits;
  ho.worth_only = worth_only;
  std::mt19937_64 rng(seed * 7919u + 13u);
  const std::vector<okr_test::HarvestedEdge> edges = okr_test::harvestEdges(w, rng, count, ho);
  const optimization::RegionalOptimizer ro(w, limits, ho.rho, o);
  const collision::TrajectoryChecker checker(w);

  SceneReport rep;
  rep.scene = type;
  rep.edges = static_cast<int>(edges.size());
  std::vector<double> t_all, t_ok;
  double it_all = 0, it_ok = 0;
  for (const okr_test::HarvestedEdge& e : edges) {
    const auto t0 = std::chrono::steady_clock::now();
    const optimization::RegionalResult r = ro.optimize(e.edge, e.collisions);
    const double us = 1e6 * okr_test::secondsSince(t0);
    t_all.push_back(us);
    it_all += r.iterations;
    rep.statuses[optimization::toString(r.status)]++;
    if (r.success) {
      ++rep.ro_success;
      it_ok += r.iterations;
      t_ok.push_back(us);
      const okr_test::IndependentVerdict v = okr_test::independentCheck(*w, r.trajectory, limits);
      const auto& last = r.trajectory.segments().back();
      const bool ends =
          okr_test::stateDistance(dynamics::stateAt(r.trajectory.segments().front(), 0.0), e.from) < 1e-9 &&
          okr_test::stateDistance(dynamics::stateAt(last, last.duration), e.to) < 1e-9 &&
          okr_test::maxJunctionJump(r.trajectory) < 1e-9 && static_cast<int>(r.trajectory.size()) == o.pieces;
      if (!v.ok() || !ends) ++rep.independent_failures;
    }
    if (okr_test::timeEnlargementOnly(checker, e, limits, o.loop.enlarge_factor, o.loop.max_enlargements))
      ++rep.te_success;
    if (okr_test::timeEnlargementOnly(checker, e, limits, o.loop.enlarge_factor, 20)) ++rep.te_long_success;
  }
  rep.mean_iterations = edges.empty() ? 0 : it_all / double(edges.size());
  rep.mean_iterations_success = rep.ro_success ? it_ok / rep.ro_success : 0;
  rep.time_us = okr_test::summarize(t_all);
  rep.time_us_success = okr_test::summarize(t_ok);
  return rep;
}

double pct(int a, int n) { return n ? 100.0 * a / n : 0.0; }

}  // namespace

int main(int argc, char** argv) try {
  const okr_test::Args args(argc, argv,
                            {{"scenes", "forest,corridor"},
                             {"edges", "1000"},
                             {"seed", "1"},
                             {"pieces", "2"},
                             {"max-iterations", "15"},
                             {"astar-time", "0.001"},
                             {"astar-weight", "2"},
                             {"min-push", "0.6"},
                             {"window", "0.2"},
                             {"lambda-collision", "300"},
                             {"all-colliding", "0"},
                             {"json", ""}});
  optimization::RegionalOptimizerOptions o;
  o.pieces = static_cast<int>(args.integer("pieces"));
  o.loop.max_iterations = static_cast<int>(args.integer("max-iterations"));
  o.astar.max_time_s = args.num("astar-time");
  o.astar.heuristic_weight = args.num("astar-weight");
  o.min_push_m = args.num("min-push");
  o.window_s = args.num("window");
  o.weights.collision = args.num("lambda-collision");
  const bool worth_only = args.integer("all-colliding") == 0;
  nlohmann::json out;
  out["command"] = "eval_optimization_regional";
  out["options"] = {{"pieces", o.pieces},
                    {"max_iterations", o.loop.max_iterations},
                    {"lambda", {o.weights.smooth, o.weights.resemblance, o.weights.collision}},
                    {"window_s", o.window_s},
                    {"min_push_m", o.min_push_m},
                    {"astar_max_time_s", o.astar.max_time_s},
                    {"astar_heuristic_weight", o.astar.heuristic_weight},
                    {"enlarge_factor", o.loop.enlarge_factor},
                    {"max_enlargements", o.loop.max_enlargements},
                    {"edges", worth_only ? "worthOptimizing (default NeedOptimizeOptions)" : "all colliding"},
                    {"seed", args.integer("seed")}};
  std::printf("%-9s %6s %8s %7s %7s %9s %9s %9s %8s %8s %9s  statuses\n", "scene", "edges", "RO ok%", "it", "it(ok)",
              "t_med us", "t_mean us", "t_p90 us", "indep.x", "TE ok%", "TE20 ok%");
  for (const std::string& type : args.list("scenes")) {
    const SceneReport r = run(type, static_cast<unsigned long>(args.integer("seed")),
                              static_cast<int>(args.integer("edges")), o, worth_only);
    std::string st;
    for (const auto& [k, v] : r.statuses) st += k + ":" + std::to_string(v) + " ";
    std::printf("%-9s %6d %8.1f %7.2f %7.2f %9.1f %9.1f %9.1f %8d %8.1f %9.1f  %s\n", r.scene.c_str(), r.edges,
                pct(r.ro_success, r.edges), r.mean_iterations, r.mean_iterations_success, r.time_us.median,
                r.time_us.mean, r.time_us.p90, r.independent_failures, pct(r.te_success, r.edges),
                pct(r.te_long_success, r.edges), st.c_str());
    out["scenes"][type] = {
        {"edges", r.edges},
        {"ro_success_rate", pct(r.ro_success, r.edges) / 100.0},
        {"ro_successes", r.ro_success},
        {"independent_check_failures", r.independent_failures},
        {"mean_iterations", r.mean_iterations},
        {"mean_iterations_success", r.mean_iterations_success},
        {"time_us", {{"median", r.time_us.median}, {"mean", r.time_us.mean}, {"p90", r.time_us.p90}}},
        {"time_us_success",
         {{"median", r.time_us_success.median}, {"mean", r.time_us_success.mean}, {"p90", r.time_us_success.p90}}},
        {"time_enlargement_only_rate", pct(r.te_success, r.edges) / 100.0},
        {"time_enlargement_20_steps_rate", pct(r.te_long_success, r.edges) / 100.0},
        {"statuses", r.statuses}};
  }
  std::printf("TE = time enlargement only (same factor and steps as the RO's enlargement); TE20 = 20 steps (x%.1f).\n",
              std::pow(o.loop.enlarge_factor, 20));
  if (!args.str("json").empty()) {
    std::ofstream(args.str("json")) << out.dump(2) << "\n";
    std::printf("wrote %s\n", args.str("json").c_str());
  }
  return 0;
} catch (const std::exception& e) {
  std::cerr << e.what() << "\n";
  return 2;
}
