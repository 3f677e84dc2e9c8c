// The RO on/off study of kRRT* (issue 5): seeded trials per scene, regional optimization on and
// off on the same worlds, one run. Prints per scene: success (exact and independently validated),
// median / mean first-solution time, median cost/ρ (first and final), steer calls per sample, RO
// calls, successes and time, and validation failures (every exact solution is re-checked here with
// evaluation::TrajectoryValidator); optionally writes every trial to JSON. Planner parameters can be
// overridden with --set (e.g. --set preset=paper, --set ro_time_fraction=1), scene parameters with
// --scene-set. Success rates come with 95 % Wilson intervals, medians with 95 % distribution-free
// (order-statistic) intervals; a second table gives the RO counters per run. Also a convergence
// table: trials solved and median best tree cost/ρ at checkpoints (from OMPL's intermediate-solution
// callback). --cpu-time (alias --cpu-clock) budgets and times every trial in the planning thread's
// CPU time instead of wall time, so that a loaded machine changes the numbers less. With
// --best-known FILE (evaluation::BestKnownCosts) also the cost at 0.1 / 1 / 3 s and at the end as a
// ratio to each problem's best known cost (median and 95 % interval over the trials, unsolved = inf);
// --record-best-known FILE adds every validated final cost to FILE (long runs fill it). --load-json
// FILE summarises the trials of an earlier --json FILE instead of running (the same tables; --time
// sets the checkpoints). --ro on|off|both picks the modes. A program, not a unit test.
//
//   eval_planners_ro_study [--trials 50] [--time 1.0] [--scenes forest,corridor,walls]
//                          [--refine] [--json FILE] [--first-seed 1] [--set name=value]...
//                          [--scene-set key=value]...   (scene parameter overrides, e.g. gap_width=0.7)
//                          [--cpu-time] [--ro on|off|both] [--best-known FILE] [--record-best-known FILE]
//                          [--load-json FILE]
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <numeric>
#include <optional>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "ompl_kino_ro/adapters/planner_study.h"
#include "ompl_kino_ro/evaluation/best_known_costs.h"
#include "ompl_kino_ro/planners/kino_rrt_star.h"
#include "study_best_known.h"
#include "study_options.h"
#include "study_statistics.h"

using namespace ompl_kino_ro;

namespace {

struct Trial {
  std::string scene;
  unsigned long seed = 0;
  bool ro = false;
  bool exact = false, validated = false;
  bool tree_solution = false;  // the search found a goal-reaching tree path (before the final check)
  double first_time_s = -1, first_cost = 0, final_cost = 0, solve_time_s = 0, guide_time_s = 0;
  double steer_per_sample = 0;
  unsigned long iterations = 0, ro_calls = 0, ro_successes = 0, ro_skipped = 0;
  unsigned long ro_eligible = 0, ro_goal_calls = 0, ro_goal_successes = 0, ro_nodes = 0, ro_path_edges = 0;
  double ro_time_s = 0;
  double rho = 0;
  std::string message;
  std::vector<std::pair<double, double>> improvements;  // (s since solve() began, tree cost/ρ)
};

// Convergence checkpoints (s): the best tree cost/ρ reached by then (the paper's §IV-B w/ vs w/o
// convergence comparison).
const std::vector<double> kCheckpoints = {0.02, 0.05, 0.1, 0.25, 0.5, 1.0, 2.0, 5.0, 10.0};

// The best cost/ρ a trial had reached at `t` (NaN before its first solution).
double costAt(const Trial& tr, double t) {
  double c = NAN;
  for (const auto& [when, cost] : tr.improvements)
    if (when <= t) c = cost;
  return c;
}

using okr_eval::median;
using okr_eval::medianInterval;

// 95 % Wilson interval of the success rate k / n, in percent.
std::pair<double, double> wilsonPercent(int k, int n) {
  const auto [lo, hi] = okr_eval::wilsonInterval(k, n);
  return {100.0 * lo, 100.0 * hi};
}

double mean(const std::vector<double>& v) {
  return v.empty() ? NAN : std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size());
}

std::vector<std::string> split(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  for (std::string item; std::getline(ss, item, ',');) out.push_back(item);
  return out;
}

// One trial through the planner-study harness: kRRT* with RO on or off on the problem, then the
// KinoRRTstar counters. The harness re-validates every exact solution (limits, FCL at <= 1 ms / 1 mm,
// both end states, PathControl::check()), as the planner already did.
Trial runTrial(const adapters::StudyProblem& problem, bool ro, const adapters::RunBudget& budget, bool refine,
               const std::vector<std::pair<std::string, std::string>>& params) {
  const adapters::PlannerConfig config{ro ? "kRRTstar_RO" : "kRRTstar_noRO",
                                       [&](const ompl::control::SpaceInformationPtr& si, unsigned long seed) {
                                         auto p = std::make_shared<planners::KinoRRTstar>(si);
                                         p->setRegionalOptimization(ro);
                                         p->setRefine(refine);
                                         p->setSeed(seed);
                                         okr_eval::applyPlannerParams(*p, params);
                                         return p;
                                       }};
  const adapters::TrialRun run = adapters::runTrial(problem, config, budget, adapters::GoalCheck::exact_ends);
  const adapters::TrialRecord& r = run.record;
  Trial t;
  t.scene = r.scene;
  t.seed = r.seed;
  t.ro = ro;
  t.rho = r.rho;
  t.improvements = r.improvements;
  t.exact = r.exact;
  t.validated = r.validated;
  t.final_cost = r.cost_over_rho;
  if (!r.problem_error.empty()) {
    t.message = "invalid problem: " + r.problem_error;
    return t;
  }
  const auto& s = std::static_pointer_cast<planners::KinoRRTstar>(run.planner)->statistics();
  // On the CPU clock the first solution's time is the first improvement's.
  t.first_time_s =
      budget.cpu_time ? (t.improvements.empty() ? -1.0 : t.improvements.front().first) : s.first_solution_time_s;
  t.first_cost = s.first_solution_cost / r.rho;
  t.solve_time_s = s.solve_time_s;
  t.guide_time_s = s.guide_time_s;
  t.steer_per_sample = s.steerCallsPerSample();
  t.iterations = s.iterations;

  t.ro_calls = s.ro_calls;
  t.ro_successes = s.ro_successes;
  t.ro_skipped = s.ro_skipped_budget;
  t.ro_time_s = s.ro_time_s;
  t.ro_eligible = s.ro_eligible;
  t.ro_goal_calls = s.ro_goal_calls;
  t.ro_goal_successes = s.ro_goal_successes;
  t.ro_nodes = s.ro_nodes;
  t.ro_path_edges = s.ro_path_edges;
  t.tree_solution = s.first_solution_time_s >= 0;
  t.message = r.exact           ? r.message
              : t.tree_solution ? "planner's independent check failed: " + s.validation_message
                                : "";
  return t;
}

// The trials of an earlier --json file (--load-json).
std::vector<Trial> loadTrials(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read " + path);
  nlohmann::json j;
  in >> j;
  std::vector<Trial> out;
  for (const auto& r : j) {
    Trial t;
    t.scene = r.at("scene").get<std::string>();
    t.seed = r.at("seed").get<unsigned long>();
    t.ro = r.at("ro").get<bool>();
    t.exact = r.at("exact").get<bool>();
    t.validated = r.at("validated").get<bool>();
    t.first_time_s = r.at("first_solution_time_s").get<double>();
    t.first_cost = r.at("first_cost_over_rho").get<double>();
    t.final_cost = r.at("cost_over_rho").get<double>();
    t.solve_time_s = r.value("solve_time_s", 0.0);
    t.guide_time_s = r.value("guide_time_s", 0.0);
    t.steer_per_sample = r.value("steer_calls_per_sample", 0.0);
    t.iterations = r.value("iterations", 0UL);
    t.ro_calls = r.value("ro_calls", 0UL);
    t.ro_successes = r.value("ro_successes", 0UL);
    t.ro_skipped = r.value("ro_skipped_budget", 0UL);
    t.ro_time_s = r.value("ro_time_s", 0.0);
    t.ro_eligible = r.value("ro_eligible", 0UL);
    t.ro_goal_calls = r.value("ro_goal_calls", 0UL);
    t.ro_goal_successes = r.value("ro_goal_successes", 0UL);
    t.ro_nodes = r.value("ro_nodes", 0UL);
    t.ro_path_edges = r.value("ro_path_edges", 0UL);
    t.tree_solution = r.value("tree_solution", false);
    t.message = r.value("message", std::string());
    t.rho = r.value("rho", dynamics::kDefaultRho);
    t.improvements = r.at("improvements").get<std::vector<std::pair<double, double>>>();
    out.push_back(std::move(t));
  }
  return out;
}

// Cost at the checkpoints and at the end as a ratio to each problem's best known cost, first-
// solution time and success, each with a 95 % interval. Trials whose problem has no best known
// cost are left out of the ratios (and counted).
void printBestKnownRatios(const std::vector<Trial>& all, const std::vector<std::string>& scene_types,
                          const std::vector<bool>& ro_modes, const std::string& variant, double time_s,
                          const evaluation::BestKnownCosts& best) {
  std::vector<double> checks;
  for (const double c : {0.1, 1.0, 3.0})
    if (c <= time_s + 1e-9) checks.push_back(c);
  std::printf("\ncost / best known (median [95%% interval]; unsolved = inf), first solution, success [95%%]\n%-9s %-4s",
              "scene", "RO");
  for (const double c : checks) std::printf(" %21s", ("at " + std::to_string(c).substr(0, 4) + " s").c_str());
  std::printf(" %21s %24s %18s %8s\n", "at the end", "t1 ms med [95%]", "success [95%]", "no best");
  const auto cell = [](const std::vector<double>& v) {
    const auto [lo, hi] = medianInterval(v);
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.3f [%.3f, %.3f]", median(v), lo, hi);
    return std::string(buf);
  };
  for (const std::string& type : scene_types)
    for (const bool ro : ro_modes) {
      std::vector<std::vector<double>> at(checks.size());
      std::vector<double> end, t1;
      int n = 0, ok = 0, missing = 0;
      for (const Trial& t : all) {
        if (t.scene != type || t.ro != ro) continue;
        ++n;
        if (t.exact && t.validated) {
          ++ok;
          t1.push_back(1e3 * t.first_time_s);
        }
        const std::optional<double> b = best.best(type, variant, t.seed);
        if (!b) {
          ++missing;
          continue;
        }
        for (std::size_t i = 0; i < checks.size(); ++i) {
          const double c = costAt(t, checks[i]);
          at[i].push_back(std::isnan(c) ? INFINITY : c / *b);
        }
        end.push_back(t.exact && t.validated ? t.final_cost / *b : INFINITY);
      }
      std::printf("%-9s %-4s", type.c_str(), ro ? "on" : "off");
      for (const auto& v : at) std::printf(" %21s", cell(v).c_str());
      const auto [slo, shi] = okr_eval::wilsonInterval(ok, n);
      char succ[64];
      std::snprintf(succ, sizeof succ, "%.1f%% [%.0f, %.0f]", n ? 100.0 * ok / n : NAN, 100 * slo, 100 * shi);
      const auto [tlo, thi] = medianInterval(t1);
      char t1s[64];
      std::snprintf(t1s, sizeof t1s, "%.1f [%.1f, %.1f]", median(t1), tlo, thi);
      std::printf(" %21s %24s %18s %8d\n", cell(end).c_str(), t1s, succ, missing);
    }
}

}  // namespace

int main(int argc, char** argv) try {
  int trials = 50;
  double time_s = 1.0;
  unsigned long first_seed = 1;
  bool refine = false, cpu_time = false;
  std::string json_path, scenes_arg = "forest,corridor,walls", best_known_path, record_path, load_path;
  std::vector<std::pair<std::string, std::string>> params;
  std::map<std::string, double> scene_overrides;
  std::vector<bool> ro_modes = {true, false};
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const auto next = [&]() -> std::string {
      if (i + 1 >= argc) {
        std::fprintf(stderr, "missing value after %s\n", a.c_str());
        std::exit(2);
      }
      return argv[++i];
    };
    if (a == "--trials")
      trials = std::stoi(next());
    else if (a == "--best-known")
      best_known_path = next();
    else if (a == "--load-json")
      load_path = next();
    else if (a == "--record-best-known")
      record_path = next();
    else if (a == "--cpu-clock")
      cpu_time = true;
    else if (a == "--time")
      time_s = std::stod(next());
    else if (a == "--ro") {
      const std::string m = next();
      if (m == "on")
        ro_modes = {true};
      else if (m == "off")
        ro_modes = {false};
      else if (m == "both")
        ro_modes = {true, false};
      else {
        std::fprintf(stderr, "--ro expects on, off or both\n");
        return 2;
      }
    } else if (a == "--scenes")
      scenes_arg = next();
    else if (a == "--json")
      json_path = next();
    else if (a == "--refine")
      refine = true;
    else if (a == "--cpu-time")
      cpu_time = true;
    else if (a == "--set") {
      if (!okr_eval::addNameValue(next(), params)) {
        std::fprintf(stderr, "--set expects name=value\n");
        return 2;
      }
    } else if (a == "--scene-set") {
      const std::string kv = next();
      const auto eq = kv.find('=');
      if (eq == std::string::npos) {
        std::fprintf(stderr, "--scene-set expects key=value\n");
        return 2;
      }
      char* end = nullptr;
      const std::string value = kv.substr(eq + 1);
      const double x = std::strtod(value.c_str(), &end);
      if (value.empty() || *end != '\0' || !std::isfinite(x)) {
        std::fprintf(stderr, "--scene-set %s: the value must be a finite number\n", kv.c_str());
        return 2;
      }
      scene_overrides[kv.substr(0, eq)] = x;
    } else if (a == "--first-seed")
      first_seed = std::stoul(next());
    else {
      std::fprintf(stderr,
                   "usage: %s [--trials N] [--time S] [--scenes a,b] [--refine] [--json FILE] [--first-seed K] [--set "
                   "name=value]... [--scene-set key=value]... [--cpu-time] [--ro on|off|both] [--best-known FILE] "
                   "[--record-best-known FILE] [--load-json FILE]\n",
                   argv[0]);
      return 2;
    }
  }
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  std::vector<Trial> all, loaded;
  if (!load_path.empty()) loaded = loadTrials(load_path);
  std::printf("kRRT* RO on/off study: %d trials per scene, %.2f s %s each%s", trials, time_s,
              cpu_time ? "of planning-thread CPU time" : "wall", refine ? ", refine" : "");
  for (const auto& [k, v] : params) std::printf(", %s=%s", k.c_str(), v.c_str());
  for (const auto& [k, v] : scene_overrides) std::printf(", scene %s=%g", k.c_str(), v);
  std::printf(
      "\nsuccess: exact and passing the independent check (planner's and again here); val fail: a tree\n"
      "solution or exact result that failed either check; times and costs over successful trials\n");
  std::printf("%-9s %-4s %8s %15s %8s %10s %17s %10s %9s %9s %17s %8s %7s\n", "scene", "RO", "success", "95% CI",
              "val fail", "t1 med ms", "95% CI", "t1 mean ms", "c1/rho md", "c/rho md", "95% CI", "steer/s", "iters");
  int total_fail = 0;
  std::string counters, paired;
  char line[512];
  for (const std::string& type : split(scenes_arg)) {
    std::vector<Trial> rows;
    if (!load_path.empty())
      for (const Trial& t : loaded)
        if (t.scene == type && std::find(ro_modes.begin(), ro_modes.end(), t.ro) != ro_modes.end()) rows.push_back(t);
    if (load_path.empty()) {
      adapters::StudyGrid grid;
      grid.scenes = {type};
      grid.first_seed = first_seed;
      grid.runs = trials;
      grid.scene_overrides = scene_overrides;
      adapters::forEachProblem(grid, [&](const adapters::StudyProblem& problem) {
        for (const bool ro : ro_modes) rows.push_back(runTrial(problem, ro, {time_s, cpu_time}, refine, params));
      });
    }
    for (const bool ro : ro_modes) {
      std::vector<double> t1, c1, cf, sps, iters;
      std::vector<double> eligible, calls, succ, goal_calls, goal_succ, nodes, path_edges, skipped, ro_ms;
      int ok = 0, fail = 0;
      for (const Trial& t : rows) {
        if (t.ro != ro) continue;
        sps.push_back(t.steer_per_sample);
        iters.push_back(static_cast<double>(t.iterations));
        eligible.push_back(static_cast<double>(t.ro_eligible));
        calls.push_back(static_cast<double>(t.ro_calls));
        succ.push_back(static_cast<double>(t.ro_successes));
        goal_calls.push_back(static_cast<double>(t.ro_goal_calls));
        goal_succ.push_back(static_cast<double>(t.ro_goal_successes));
        nodes.push_back(static_cast<double>(t.ro_nodes));
        path_edges.push_back(static_cast<double>(t.ro_path_edges));
        skipped.push_back(static_cast<double>(t.ro_skipped));
        ro_ms.push_back(1e3 * t.ro_time_s);
        if ((t.tree_solution && !t.exact) || (t.exact && !t.validated)) {
          ++fail;
          std::fprintf(stderr, "validation failure: %s seed %lu RO %s: %s\n", t.scene.c_str(), t.seed,
                       t.ro ? "on" : "off", t.message.c_str());
        }
        if (!t.exact || !t.validated) continue;
        ++ok;
        t1.push_back(1e3 * t.first_time_s);
        c1.push_back(t.first_cost);
        cf.push_back(t.final_cost);
      }
      total_fail += fail;
      const auto [s_lo, s_hi] = wilsonPercent(ok, trials);
      const auto [t_lo, t_hi] = medianInterval(t1);
      const auto [c_lo, c_hi] = medianInterval(cf);
      std::printf(
          "%-9s %-4s %7.1f%% [%5.1f, %5.1f]%% %8d %10.1f [%6.1f, %7.1f] %10.1f %9.2f %9.2f [%6.2f, %6.2f] %8.1f "
          "%7.0f\n",
          type.c_str(), ro ? "on" : "off", 100.0 * ok / trials, s_lo, s_hi, fail, median(t1), t_lo, t_hi, mean(t1),
          median(c1), median(cf), c_lo, c_hi, mean(sps), mean(iters));
      std::fflush(stdout);
      std::snprintf(line, sizeof line, "%-9s %-4s %9.1f %9.1f %9.1f %9.1f %9.1f %9.1f %9.2f %9.1f %9.1f\n",
                    type.c_str(), ro ? "on" : "off", mean(eligible), mean(calls), mean(succ), mean(goal_calls),
                    mean(goal_succ), mean(nodes), mean(path_edges), mean(skipped), mean(ro_ms));
      counters += line;
    }
    // Paired: the seeds both solved, RO on against off on the same world and seed.
    std::vector<double> cost_ratio, time_ratio;
    // Matched by seed (rows may hold one mode only, with --ro on|off, or come from --load-json).
    for (const Trial& on : rows) {
      if (!on.ro || !(on.exact && on.validated)) continue;
      for (const Trial& off : rows) {
        if (off.ro || off.seed != on.seed || !(off.exact && off.validated)) continue;
        cost_ratio.push_back(on.final_cost / off.final_cost);
        time_ratio.push_back(on.first_time_s / off.first_time_s);
        break;
      }
    }
    const auto [r_lo, r_hi] = medianInterval(cost_ratio);
    const auto [q_lo, q_hi] = medianInterval(time_ratio);
    std::snprintf(line, sizeof line, "%-9s %5zu %9.3f [%6.3f, %6.3f] %9.3f [%6.3f, %6.3f]\n", type.c_str(),
                  cost_ratio.size(), median(cost_ratio), r_lo, r_hi, median(time_ratio), q_lo, q_hi);
    paired += line;
    all.insert(all.end(), rows.begin(), rows.end());
  }
  std::printf(
      "\nRO counters, means per run (eligible: passed NeedOptimize; nodes: made by RO; path: RO edges on the\n"
      "returned tree solution; skipped: eligible but over the RO budget)\n");
  std::printf("%-9s %-4s %9s %9s %9s %9s %9s %9s %9s %9s %9s\n", "scene", "RO", "eligible", "calls", "succ",
              "goal call", "goal succ", "nodes", "path", "skipped", "RO ms");
  std::printf("%s", counters.c_str());
  std::printf("\npaired (seeds both solved): median RO on / off of the final cost and of the first-solution time\n");
  std::printf("%-9s %5s %9s %17s %9s %17s\n", "scene", "n", "cost", "95% CI", "t1", "95% CI");
  std::printf("%s", paired.c_str());
  std::printf("validation failures in total: %d\n", total_fail);
  // Convergence: per checkpoint within the time limit, trials with a tree solution by then and the
  // median best cost/ρ over all trials (unsolved ones count as +inf, so "inf" = fewer than half).
  std::printf("\nconvergence: solved trials / median best tree cost/rho at t\n%-9s %-4s", "scene", "RO");
  std::vector<double> checks;
  for (const double c : kCheckpoints)
    if (c <= time_s + 1e-9) checks.push_back(c);
  for (const double c : checks) std::printf(" %13.2fs", c);
  std::printf("\n");
  for (const std::string& type : split(scenes_arg))
    for (const bool ro : ro_modes) {
      std::printf("%-9s %-4s", type.c_str(), ro ? "on" : "off");
      for (const double c : checks) {
        std::vector<double> costs;
        int solved = 0;
        for (const Trial& t : all) {
          if (t.scene != type || t.ro != ro) continue;
          const double v = costAt(t, c);
          solved += std::isnan(v) ? 0 : 1;
          costs.push_back(std::isnan(v) ? INFINITY : v);
        }
        std::printf(" %5d / %6.2f", solved, median(costs));
      }
      std::printf("\n");
    }
  const std::string variant = evaluation::variantText(
      std::vector<std::pair<std::string, double>>(scene_overrides.begin(), scene_overrides.end()));
  if (!best_known_path.empty())
    printBestKnownRatios(all, split(scenes_arg), ro_modes, variant, time_s,
                         evaluation::BestKnownCosts::load(best_known_path));
  if (!record_path.empty()) {
    std::string source = "KinoRRTstar (eval_planners_ro_study";
    for (const auto& [k, v] : params) source += " " + k + "=" + v;
    source += ")";
    std::vector<okr_eval::ValidatedCost> costs;
    for (const Trial& t : all)
      if (t.exact && t.validated)
        costs.push_back({t.scene, t.seed, t.final_cost, t.rho,
                         source + (t.ro ? " RO on" : " RO off") + (cpu_time ? " CPU s" : "")});
    okr_eval::recordBestKnown(record_path, variant, time_s, costs);
  }
  if (!json_path.empty()) {
    nlohmann::json j = nlohmann::json::array();
    for (const Trial& t : all)
      j.push_back({{"scene", t.scene},
                   {"seed", t.seed},
                   {"ro", t.ro},
                   {"exact", t.exact},
                   {"validated", t.validated},
                   {"first_solution_time_s", t.first_time_s},
                   {"first_cost_over_rho", t.first_cost},
                   {"cost_over_rho", t.final_cost},
                   {"solve_time_s", t.solve_time_s},
                   {"guide_time_s", t.guide_time_s},
                   {"steer_calls_per_sample", t.steer_per_sample},
                   {"iterations", t.iterations},
                   {"ro_calls", t.ro_calls},
                   {"ro_successes", t.ro_successes},
                   {"ro_skipped_budget", t.ro_skipped},
                   {"ro_time_s", t.ro_time_s},
                   {"ro_eligible", t.ro_eligible},
                   {"ro_goal_calls", t.ro_goal_calls},
                   {"ro_goal_successes", t.ro_goal_successes},
                   {"ro_nodes", t.ro_nodes},
                   {"ro_path_edges", t.ro_path_edges},
                   {"tree_solution", t.tree_solution},
                   {"message", t.message},
                   {"rho", t.rho},
                   {"improvements", t.improvements}});
    std::ofstream(json_path) << j.dump(1) << "\n";
  }
  return total_fail == 0 ? 0 : 1;
} catch (const std::exception& e) {
  std::fprintf(stderr, "eval_planners_ro_study: %s\n", e.what());
  return 2;
}
