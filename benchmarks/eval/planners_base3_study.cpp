// Base 3 (B-spline back-end) parameter study on the `bench --suite backend` front-ends: per scene
// and seed, kRRT* with RO plans once (the same scene, seed and time budget as the bench), then
// Base 3 variants refine that trajectory. Every success is re-checked independently (FCL every
// 1 ms, exact derivative maxima, end states). Prints per scene and variant: success, refine time
// (per trial the median of --repeats identical refines; then median / mean over trials), objective
// evaluations (of the last repeat: with a wall-time cap they can differ between repeats), ∫|j|², duration ratio,
// failure statuses, and the distance-field build time. A program, not a unit test.
//
//   eval_planners_base3_study [--runs 20] [--first-seed 1] [--time 1.0] [--scenes forest,cave,corridor]
//                             [--repeats 3] [--variants all|0,5,...] [--json FILE]
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <numeric>
#include <string>
#include <vector>

#include "../../tests/optimization/eval_support.h"
#include "../../tests/optimization/independent_check.h"
#include "ompl_kino_ro/adapters/planner_study.h"
#include "ompl_kino_ro/optimization/base3_bspline.h"
#include "ompl_kino_ro/planners/kino_rrt_star.h"

using namespace ompl_kino_ro;

namespace {

struct Variant {
  const char* name;
  std::function<void(optimization::Base3Options&)> set;
  /// Drop the jerk limit (refiner and independent check): the reference checks v and a only.
  bool without_jerk_limit = false;
};

// A jerk limit that never binds (m/s^3).
constexpr double kUnboundedJerk = 1e5;

// The defaults, then one change each.
const std::vector<Variant> kVariants = {
    {"default", [](optimization::Base3Options&) {}},
    {"time cap 1 ms", [](optimization::Base3Options& o) { o.max_time_s = 1e-3; }},
    {"time cap 0.1 ms", [](optimization::Base3Options& o) { o.max_time_s = 1e-4; }},
    {"NLopt memory heuristic", [](optimization::Base3Options& o) { o.lbfgs_memory = 0; }},
    {"xtol_rel 0 (300 evals)", [](optimization::Base3Options& o) { o.xtol_rel = 0.0; }},
    {"threshold 0.2 m", [](optimization::Base3Options& o) { o.clearance_threshold_m = 0.2; }},
    {"threshold 0.4 m", [](optimization::Base3Options& o) { o.clearance_threshold_m = 0.4; }},
    {"distance weight 50", [](optimization::Base3Options& o) { o.distance_weight = 50.0; }},
    {"field 0.05 m", [](optimization::Base3Options& o) { o.field_resolution_m = 0.05; }},
    {"no jerk limit (v, a only)", [](optimization::Base3Options&) {}, true},
};

// The front-end of `bench --suite backend`: kRRT* with RO, without the refiner, the trial seed.
const adapters::PlannerConfig kFrontEnd{"kRRTstar_RO",
                                        [](const ompl::control::SpaceInformationPtr& si, unsigned long seed) {
                                          auto p = std::make_shared<planners::KinoRRTstar>(si);
                                          p->setRegionalOptimization(true);
                                          p->setRefine(false);
                                          p->setSeed(seed);
                                          return p;
                                        }};

struct Row {
  std::vector<double> time_ms, evals, jerk, duration_ratio;
  int runs = 0, ok = 0, bad = 0;
  std::map<std::string, int> statuses;
};

}  // namespace

int main(int argc, char** argv) try {
  const okr_test::Args args(argc, argv,
                            {{"runs", "20"},
                             {"first-seed", "1"},
                             {"time", "1.0"},
                             {"scenes", "forest,cave,corridor"},
                             {"repeats", "3"},
                             {"variants", "all"},
                             {"json", ""}});
  const long runs = args.integer("runs"), first = args.integer("first-seed");
  const double budget_s = args.num("time");
  const long repeats = std::max(1L, args.integer("repeats"));
  // --variants: "all" or comma-separated names' indices into kVariants (0 = default).
  std::vector<char> wanted(kVariants.size(), args.str("variants") == "all");
  if (args.str("variants") != "all")
    for (const std::string& k : args.list("variants")) wanted.at(static_cast<std::size_t>(std::stoul(k))) = 1;
  nlohmann::json out;
  out["command"] = "eval_planners_base3_study";
  out["runs"] = runs;
  out["first_seed"] = first;
  out["time_s"] = budget_s;
  for (const std::string& scene_name : args.list("scenes")) {
    std::vector<Row> rows(kVariants.size());
    std::vector<double> field_ms, field_fine_ms;
    int inputs = 0;
    adapters::StudyGrid grid;
    grid.scenes = {scene_name};
    grid.first_seed = static_cast<unsigned long>(first);
    grid.runs = runs;
    adapters::forEachProblem(grid, [&](const adapters::StudyProblem& problem) {
      const long seed = static_cast<long>(problem.seed);
      const adapters::TrialRun front =
          adapters::runTrial(problem, kFrontEnd, {budget_s}, adapters::GoalCheck::exact_ends);
      if (!front.record.exact || !front.record.validated ||
          !std::static_pointer_cast<planners::KinoRRTstar>(front.planner)->statistics().validated)
        return;
      ++inputs;
      const core::PiecewiseTrajectory in = front.score.trajectory;
      const auto world = front.setup->world();
      const auto setup_limits = front.setup->limits();
      const double rho = front.setup->rho();
      auto limitsOf = [&](const Variant& variant) {
        dynamics::DynamicLimits l = setup_limits;
        if (variant.without_jerk_limit) l.j_max = kUnboundedJerk;
        return l;
      };
      // All variants alive at once, so those with the default field resolution share one field.
      std::vector<std::unique_ptr<optimization::Base3Refiner>> refiners;
      bool default_field_timed = false;
      for (const Variant& variant : kVariants) {
        if (!wanted[refiners.size()]) {
          refiners.push_back(nullptr);
          continue;
        }
        optimization::Base3Options o;
        variant.set(o);
        refiners.push_back(std::make_unique<optimization::Base3Refiner>(world, limitsOf(variant), rho, o));
        const double field_time_ms = 1e3 * refiners.back()->distanceFieldTimeS();
        if (o.field_resolution_m != optimization::Base3Options().field_resolution_m) {
          field_fine_ms.push_back(field_time_ms);
        } else if (!default_field_timed) {  // built once, shared by the others
          field_ms.push_back(field_time_ms);
          default_field_timed = true;
        }
      }
      for (std::size_t v = 0; v < kVariants.size(); ++v) {
        if (!refiners[v]) continue;
        // Repeats: the median wall time of `repeats` identical refines (the first one is cold).
        optimization::RefineResult r;
        std::vector<double> times;
        for (long k = 0; k < repeats; ++k) {
          r = refiners[v]->refine(in);
          times.push_back(1e3 * r.time_s);
        }
        Row& row = rows[v];
        ++row.runs;
        row.time_ms.push_back(okr_test::summarize(times).median);
        row.evals.push_back(r.iterations);
        row.statuses[optimization::toString(r.status)]++;
        if (!r.success) continue;
        ++row.ok;
        const auto& a = r.trajectory.segments();
        const auto& b = in.segments();
        const okr_test::IndependentVerdict verdict =
            okr_test::independentCheck(*world, r.trajectory, limitsOf(kVariants[v]));
        const double start_error =
            okr_test::stateDistance(dynamics::stateAt(a.front(), 0.0), dynamics::stateAt(b.front(), 0.0));
        const double end_error = okr_test::stateDistance(dynamics::stateAt(a.back(), a.back().duration),
                                                         dynamics::stateAt(b.back(), b.back().duration));
        if (!verdict.ok() || !(start_error < 1e-6) || !(end_error < 1e-6)) {
          ++row.bad;
          // The deepest FCL-colliding sample, on the independent check's own sampling (each segment
          // at 1 ms steps and its end).
          double worst = 0.0, at = -1.0;
          bool outside = false;
          double start_time = 0.0;
          for (const core::PolySegment& seg : a) {
            const int n = static_cast<int>(std::ceil(seg.duration / 1e-3));
            for (int k = 0; k <= n; ++k) {
              const double t = std::min(seg.duration, k * 1e-3);
              const Eigen::Vector3d p = seg.position(t);
              if (world->isFreeExact(p)) continue;
              outside = outside || !world->bounds().contains(p);
              const double c = world->clearanceExact(p);
              if (at < 0.0 || c < worst) {
                worst = c;
                at = start_time + t;
              }
            }
            start_time += seg.duration;
          }
          if (outside) std::fprintf(stderr, "(a colliding sample lies outside the bounds) ");
          std::fprintf(stderr,
                       "independent check failed: %s seed %ld variant '%s': collision-free %d (deepest %.2e m at t = "
                       "%.4f s), v/a/j %.4f %.4f %.4f, end-state errors %.1e %.1e\n",
                       scene_name.c_str(), seed, kVariants[v].name, verdict.collision_free, worst, at,
                       verdict.max_speed, verdict.max_acc, verdict.max_jerk, start_error, end_error);
        }
        row.jerk.push_back(r.trajectory.jerkIntegral());
        row.duration_ratio.push_back(r.trajectory.duration() / in.duration());
      }
    });
    const auto fs = okr_test::summarize(field_ms);
    std::printf("\n== %s: %d front-ends (seeds %ld..%ld), distance field build median %.1f ms (mean %.1f)",
                scene_name.c_str(), inputs, first, first + runs - 1, fs.median, fs.mean);
    if (!field_fine_ms.empty()) std::printf(", at 0.05 m median %.1f ms", okr_test::summarize(field_fine_ms).median);
    std::printf("\n%-24s %8s %9s %9s %7s %9s %7s %6s  %s\n", "variant", "success%", "t_med ms", "t_mean ms", "evals",
                "∫j²", "T/T_in", "indep.x", "statuses");
    for (std::size_t v = 0; v < kVariants.size(); ++v) {
      if (!wanted[v]) continue;
      const Row& row = rows[v];
      const auto t = okr_test::summarize(row.time_ms);
      std::string st;
      for (const auto& [k, c] : row.statuses) st += k + ":" + std::to_string(c) + " ";
      const double rate = row.runs ? 100.0 * row.ok / row.runs : 0.0;
      std::printf("%-24s %8.1f %9.3f %9.3f %7.1f %9.1f %7.3f %6d  %s\n", kVariants[v].name, rate, t.median, t.mean,
                  okr_test::summarize(row.evals).mean, okr_test::summarize(row.jerk).mean,
                  okr_test::summarize(row.duration_ratio).mean, row.bad, st.c_str());
      out["scenes"][scene_name][kVariants[v].name] = {{"success_rate", rate / 100.0},
                                                      {"time_ms_median", t.median},
                                                      {"time_ms_mean", t.mean},
                                                      {"evaluations_mean", okr_test::summarize(row.evals).mean},
                                                      {"jerk_integral_mean", okr_test::summarize(row.jerk).mean},
                                                      {"independent_check_failures", row.bad},
                                                      {"statuses", row.statuses}};
    }
    out["scenes"][scene_name]["inputs"] = inputs;
    out["scenes"][scene_name]["field_ms_median"] = fs.median;
  }
  if (!args.str("json").empty()) {
    std::ofstream(args.str("json")) << out.dump(2) << "\n";
    std::printf("wrote %s\n", args.str("json").c_str());
  }
  return 0;
} catch (const std::exception& e) {
  std::fprintf(stderr, "%s\n", e.what());
  return 2;
}
