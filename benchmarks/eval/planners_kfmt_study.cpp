// The kFMT* study (issue 11): seeded trials per scene (default start and goal), one solve each with
// RO on and off within a time budget (wall or, with --cpu, CPU time of the solving thread). Prints
// per trial and per scene: success (exact, which the planner reports only after the independent
// check; re-checked here by the planner-study harness), time to the solution (wall and
// CPU), cost/ρ, batches, samples, and where the solve's (wall) time went (neighbourhoods, edge
// checks, RO, sampling). Planner parameters can be overridden with --set name=value. A program, not a test.
//
//   eval_planners_kfmt_study [--trials 20] [--first-seed 1] [--time 1] [--cpu]
//                            [--scenes forest,cave,corridor,walls] [--ro on,off] [--set name=value]...
//                            [--json FILE] [--quiet]
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "core/thread_cpu_time.h"
#include "ompl_kino_ro/adapters/planner_study.h"
#include "ompl_kino_ro/planners/kino_fmt_star.h"
#include "study_options.h"
#include "study_statistics.h"

#include <ompl/util/Console.h>

using namespace ompl_kino_ro;
namespace ob = ompl::base;

namespace {

struct Trial {
  bool exact = false, rechecked = false;
  double wall_s = 0, cpu_s = 0, cost = NAN;
  planners::KinoFMTstar::Statistics stats;
};

using okr_eval::median;
using okr_eval::splitList;

// One trial through the planner-study harness (adapters::runTrial): the harness builds the problem,
// solves within the budget and checks the solution independently (exact ends); this adds the CPU time
// of the trial and kFMT*'s own statistics.
Trial runTrial(const std::string& scene_name, unsigned long seed, bool ro, double time_s, bool cpu_budget,
               const okr_eval::NameValues& params) {
  const adapters::PlannerConfig config{"kFMTstar",
                                       [&](const ompl::control::SpaceInformationPtr& si, unsigned long planner_seed) {
                                         auto p = std::make_shared<planners::KinoFMTstar>(si);
                                         p->setSeed(planner_seed);
                                         p->setRegionalOptimization(ro);
                                         okr_eval::applyPlannerParams(*p, params);
                                         return p;
                                       }};
  const adapters::StudyProblem problem = adapters::makeStudyProblem(scene_name, seed);
  const double cpu0 = core::threadCpuSeconds();  // setup, solve and the harness's check; not the world build
  const adapters::TrialRun run =
      adapters::runTrial(problem, config, {time_s, cpu_budget}, adapters::GoalCheck::exact_ends);
  Trial t;
  t.cpu_s = core::threadCpuSeconds() - cpu0;
  t.stats = std::static_pointer_cast<planners::KinoFMTstar>(run.planner)->statistics();
  t.wall_s = t.stats.solve_time_s;
  t.exact = run.record.exact;
  t.rechecked = run.record.validated;
  if (t.rechecked) t.cost = run.record.cost_over_rho;
  return t;
}

}  // namespace

int main(int argc, char** argv) {
  long trials = 20, first_seed = 1;
  double time_s = 1.0;
  bool cpu_budget = false, quiet = false;
  std::vector<std::string> scenes = {"forest", "cave", "corridor", "walls"}, ro_modes = {"on", "off"};
  okr_eval::NameValues params;
  std::string json_file;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const auto next = [&]() -> std::string {
      if (i + 1 >= argc) {
        std::fprintf(stderr, "%s needs a value\n", a.c_str());
        std::exit(2);
      }
      return argv[++i];
    };
    if (a == "--trials") {
      trials = std::atol(next().c_str());
    } else if (a == "--first-seed") {
      first_seed = std::atol(next().c_str());
    } else if (a == "--time") {
      time_s = std::atof(next().c_str());
    } else if (a == "--scenes") {
      scenes = splitList(next());
    } else if (a == "--ro") {
      ro_modes = splitList(next());
    } else if (a == "--set") {
      if (!okr_eval::addNameValue(next(), params)) {
        std::fprintf(stderr, "--set expects name=value\n");
        return 2;
      }
    } else if (a == "--json") {
      json_file = next();
    } else if (a == "--cpu") {
      cpu_budget = true;
    } else if (a == "--quiet") {
      quiet = true;
    } else {
      std::fprintf(stderr,
                   "usage: eval_planners_kfmt_study [--trials N] [--first-seed K] [--time S] [--cpu] [--scenes a,b] "
                   "[--ro on,off] [--set name=value]... [--json FILE] [--quiet]\n");
      return 2;
    }
  }
  if (trials < 1 || !(time_s > 0)) {
    std::fprintf(stderr, "--trials must be >= 1 and --time > 0\n");
    return 2;
  }
  for (const std::string& m : ro_modes)
    if (m != "on" && m != "off") {
      std::fprintf(stderr, "--ro takes on and/or off\n");
      return 2;
    }
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  std::printf("kFMT* study: %ld trials per scene (seeds %ld..%ld), budget %.2f s (%s)", trials, first_seed,
              first_seed + trials - 1, time_s, cpu_budget ? "CPU" : "wall");
  for (const auto& [k, v] : params) std::printf(", %s=%s", k.c_str(), v.c_str());
  std::printf("\n");
  nlohmann::json out = nlohmann::json::array();
  std::vector<std::string> summary;
  for (const std::string& scene : scenes) {
    for (const std::string& mode : ro_modes) {
      const bool ro = mode == "on";
      std::vector<double> wall_ms, cpu_ms, cost, batches;
      int solved = 0, rechecked = 0;
      double near_s = 0, check_s = 0, ro_s = 0, sample_s = 0, total_s = 0;
      for (long k = 0; k < trials; ++k) {
        const auto seed = static_cast<unsigned long>(first_seed + k);
        const Trial t = runTrial(scene, seed, ro, time_s, cpu_budget, params);
        const auto& s = t.stats;
        near_s += s.near_time_s;
        check_s += s.check_time_s;
        ro_s += s.ro_time_s;
        sample_s += s.sample_time_s;
        total_s += t.wall_s;
        if (t.exact) {
          ++solved;
          rechecked += t.rechecked;
          wall_ms.push_back(1e3 * t.wall_s);
          cpu_ms.push_back(1e3 * t.cpu_s);
          cost.push_back(t.cost);
          batches.push_back(static_cast<double>(s.batches));
        }
        if (!quiet)
          std::printf(
              "  %-8s RO %-3s seed %3lu  %-5s  wall %7.1f ms  cpu %7.1f ms  cost/rho %6.2f  batches %2lu  samples %5lu "
              " tree %5zu  exp %5lu  checks %6lu  ro %4lu/%-4lu  near %5.0f  check %5.0f  ro %5.0f  sample %4.0f ms\n",
              scene.c_str(), mode.c_str(), seed, t.exact ? "exact" : "fail", 1e3 * t.wall_s, 1e3 * t.cpu_s, t.cost,
              s.batches, s.samples, s.tree_size, s.expansions, s.edge_checks, s.ro_successes, s.ro_calls,
              1e3 * s.near_time_s, 1e3 * s.check_time_s, 1e3 * s.ro_time_s, 1e3 * s.sample_time_s);
        std::fflush(stdout);
        out.push_back({{"scene", scene},
                       {"ro", ro},
                       {"seed", seed},
                       {"exact", t.exact},
                       {"rechecked", t.rechecked},
                       {"wall_time_s", t.wall_s},
                       {"cpu_time_s", t.cpu_s},
                       {"cost_over_rho", t.exact ? nlohmann::json(t.cost) : nlohmann::json()},
                       {"batches", s.batches},
                       {"samples", s.samples}});
      }
      char line[512];
      const double n = static_cast<double>(trials);
      std::snprintf(
          line, sizeof line,
          "| %-8s | %-3s | %2d/%ld (%5.1f %%) | %2d | %7.1f | %7.1f | %7.1f | %6.2f | %4.1f | %3.0f / %3.0f / "
          "%3.0f / %3.0f %% |",
          scene.c_str(), mode.c_str(), solved, trials, 100.0 * solved / n, rechecked, median(wall_ms), median(cpu_ms),
          cpu_ms.empty() ? NAN : *std::max_element(cpu_ms.begin(), cpu_ms.end()), median(cost), median(batches),
          100 * near_s / total_s, 100 * check_s / total_s, 100 * ro_s / total_s, 100 * sample_s / total_s);
      summary.push_back(line);
    }
  }
  std::printf(
      "\n| scene | RO | exact | re-checked | median wall ms | median CPU ms | max CPU ms | median cost/rho | median "
      "batches | time share near / check / RO / sample |\n|---|---|---|---|---|---|---|---|---|---|\n");
  for (const auto& r : summary) std::printf("%s\n", r.c_str());
  if (!json_file.empty()) {
    std::ofstream f(json_file);
    f << out.dump(1) << "\n";
  }
  return 0;
}
