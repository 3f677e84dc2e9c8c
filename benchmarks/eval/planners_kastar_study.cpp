// The kinodynamic A* study (issue 11): seeded trials per scene (default start and goal), one
// solve each within a time budget. Prints per trial and per scene: success (exact, which the
// planner reports only after the independent check; re-checked here with
// evaluation::TrajectoryValidator), planning time, cost/ρ, duration, length, expansions, and the
// paper's kA* figures beside ours (cost/100 = our cost/ρ; F./C./W. = forest / cave / corridor).
// Planner parameters can be overridden with --set (e.g. --set heuristic_weight=1.5). A program,
// not a unit test.
//
//   eval_planners_kastar_study [--trials 20] [--first-seed 1] [--time 30]
//                              [--scenes forest,cave,corridor,walls] [--set name=value]...
//                              [--scene-set key=value]... [--cpu] [--json FILE] [--quiet]
//                              [--record-best-known FILE]
//
// --cpu makes the budget the CPU time of the solving thread instead of wall time (on a shared,
// loaded machine the wall time mostly measures waiting for a core). --record-best-known adds every
// exact cost that the independent validator re-checked to FILE (evaluation::BestKnownCosts).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "core/thread_cpu_time.h"
#include "ompl_kino_ro/adapters/kino_setup.h"
#include "ompl_kino_ro/adapters/time_jerk_objective.h"
#include "ompl_kino_ro/adapters/trajectory_path.h"
#include "ompl_kino_ro/evaluation/trajectory_validator.h"
#include "ompl_kino_ro/planners/kinodynamic_astar.h"
#include "ompl_kino_ro/scenes/scene_generators.h"
#include "study_best_known.h"
#include "study_options.h"
#include "study_statistics.h"

#include <ompl/util/Console.h>

using namespace ompl_kino_ro;
namespace ob = ompl::base;

namespace {

// The paper's kA* row (front-end table, Row 5): planning time (ms), cost/100, success (%).
struct PaperRow {
  double time_ms, cost, success;
};
const std::map<std::string, PaperRow> kPaper = {
    {"forest", {6979.9, 14.16, 100.0}}, {"cave", {89802.0, 18.71, 81.0}}, {"corridor", {37624.0, 14.58, 98.33}}};

struct Trial {
  std::string scene;
  unsigned long seed = 0;
  std::string status;
  bool exact = false, rechecked = false;
  double time_s = 0, cpu_s = 0, search_s = 0, validation_s = 0, guidance_s = 0, first_s = -1;
  double cost = NAN, duration = NAN, length = NAN, rho = NAN;
  unsigned long expansions = 0, generated = 0, shots = 0;
  std::size_t nodes = 0;
  bool converged = false, exhausted = false;
  Eigen::Vector3d end = Eigen::Vector3d::Constant(NAN);  ///< where the returned trajectory ends
};

using okr_eval::median;
using okr_eval::splitList;

Trial runTrial(const std::string& scene_name, unsigned long seed, double time_s, bool cpu_budget,
               const std::vector<std::pair<std::string, std::string>>& params,
               const std::map<std::string, double>& scene_overrides) {
  Trial t;
  t.scene = scene_name;
  t.seed = seed;
  const scenes::Scene scene = scenes::makeScene(scene_name, seed, scene_overrides);
  auto ss = adapters::makeSetup(scene);
  auto p = std::make_shared<planners::KinodynamicAstar>(ss->getSpaceInformation());
  okr_eval::applyPlannerParams(*p, params);
  ss->setPlanner(p);
  const double cpu0 = core::threadCpuSeconds();
  // --cpu: the budget is CPU time of this thread (the planner polls the condition from it), so a
  // loaded machine does not shorten the search.
  const ob::PlannerStatus st =
      cpu_budget ? ss->solve(ob::PlannerTerminationCondition([&] { return core::threadCpuSeconds() - cpu0 > time_s; }))
                 : ss->solve(time_s);
  t.cpu_s = core::threadCpuSeconds() - cpu0;
  const auto& s = p->statistics();
  t.status = st.asString();
  t.exact = st == ob::PlannerStatus::EXACT_SOLUTION;
  t.time_s = s.solve_time_s;
  t.search_s = s.search_time_s;
  t.validation_s = s.validation_time_s;
  t.guidance_s = s.guidance_time_s;
  t.first_s = s.first_solution_time_s;
  t.expansions = s.expansions;
  t.generated = s.generated;
  t.shots = s.goal_shots;
  t.nodes = s.nodes;
  t.converged = s.converged;
  t.exhausted = s.exhausted;
  if (auto path = ss->trajectoryPath()) {
    const auto& traj = path->trajectory();
    t.rho = ss->rho();
    t.cost = dynamics::trajectoryCost(traj, t.rho) / t.rho;
    t.duration = traj.duration();
    t.length = traj.length();
    t.end = traj.position(traj.duration());
    if (t.exact) {
      const evaluation::TrajectoryValidator v(ss->world(), ss->limits());
      t.rechecked = v.validate(traj, ss->startState(), ss->goalState()).valid;
    }
  }
  return t;
}

}  // namespace

int main(int argc, char** argv) {
  long trials = 20, first_seed = 1;
  double time_s = 30.0;
  std::vector<std::string> scenes = {"forest", "cave", "corridor", "walls"};
  std::vector<std::pair<std::string, std::string>> params;
  std::map<std::string, double> scene_overrides;
  std::string json_file, record_path;
  bool quiet = false, cpu_budget = false;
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
    } else if (a == "--set") {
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
      scene_overrides[kv.substr(0, eq)] = std::atof(kv.substr(eq + 1).c_str());
    } else if (a == "--json") {
      json_file = next();
    } else if (a == "--record-best-known") {
      record_path = next();
    } else if (a == "--cpu") {
      cpu_budget = true;
    } else if (a == "--quiet") {
      quiet = true;
    } else {
      std::fprintf(stderr,
                   "usage: eval_planners_kastar_study [--trials N] [--first-seed K] [--time S] [--scenes a,b] "
                   "[--set name=value]... [--scene-set key=value]... [--cpu] [--json FILE] [--quiet] "
                   "[--record-best-known FILE]\n");
      return 2;
    }
  }
  if (trials < 1 || !(time_s > 0)) {
    std::fprintf(stderr, "--trials must be >= 1 and --time > 0\n");
    return 2;
  }
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  std::printf("kinodynamic A* study: %ld trials per scene (seeds %ld..%ld), budget %.1f s (%s)", trials, first_seed,
              first_seed + trials - 1, time_s, cpu_budget ? "CPU" : "wall");
  for (const auto& [k, v] : params) std::printf(", %s=%s", k.c_str(), v.c_str());
  std::printf("\n");
  nlohmann::json out = nlohmann::json::array();
  std::vector<std::string> summary;
  std::string source = "KinodynamicAstar (eval_planners_kastar_study";
  for (const auto& [k, v] : params) source += " " + k + "=" + v;
  source += std::string(")") + (cpu_budget ? " CPU s" : "");
  std::vector<okr_eval::ValidatedCost> validated;
  for (const std::string& scene : scenes) {
    std::vector<Trial> rows;
    for (long k = 0; k < trials; ++k) {
      rows.push_back(
          runTrial(scene, static_cast<unsigned long>(first_seed + k), time_s, cpu_budget, params, scene_overrides));
      const Trial& t = rows.back();
      if (t.exact && t.rechecked) validated.push_back({t.scene, t.seed, t.cost, t.rho, source});
      if (!quiet)
        std::printf(
            "  %-8s seed %3lu  %-22s time %8.1f ms (cpu %8.1f, search %8.1f, field %5.1f, check %6.1f)  cost/rho %6.2f "
            " T %5.2f s  "
            "L %5.1f m  exp %8lu  gen %9lu  shots %6lu  end (%.1f, %.1f, %.1f)%s%s\n",
            t.scene.c_str(), t.seed, t.status.c_str(), 1e3 * t.time_s, 1e3 * t.cpu_s, 1e3 * t.search_s,
            1e3 * t.guidance_s, 1e3 * t.validation_s, t.cost, t.duration, t.length, t.expansions, t.generated, t.shots,
            t.end.x(), t.end.y(), t.end.z(), t.converged ? "  converged" : "", t.exhausted ? "  exhausted" : "");
      std::fflush(stdout);
      out.push_back({{"scene", t.scene},
                     {"seed", t.seed},
                     {"status", t.status},
                     {"exact", t.exact},
                     {"rechecked", t.rechecked},
                     {"time_s", t.time_s},
                     {"cpu_time_s", t.cpu_s},
                     {"search_time_s", t.search_s},
                     {"validation_time_s", t.validation_s},
                     {"guidance_time_s", t.guidance_s},
                     {"first_solution_time_s", t.first_s},
                     {"cost_over_rho", t.exact ? nlohmann::json(t.cost) : nlohmann::json()},
                     {"duration_s", t.exact ? nlohmann::json(t.duration) : nlohmann::json()},
                     {"length_m", t.exact ? nlohmann::json(t.length) : nlohmann::json()},
                     {"expansions", t.expansions},
                     {"generated", t.generated},
                     {"nodes", t.nodes},
                     {"converged", t.converged}});
    }
    std::vector<double> time_ms, cpu_ms, cost, duration, length, expansions;
    int solved = 0, rechecked = 0, converged = 0;
    for (const Trial& t : rows) {
      if (!t.exact) continue;
      ++solved;
      rechecked += t.rechecked;
      converged += t.converged;
      time_ms.push_back(1e3 * t.time_s);
      cpu_ms.push_back(1e3 * t.cpu_s);
      cost.push_back(t.cost);
      duration.push_back(t.duration);
      length.push_back(t.length);
      expansions.push_back(static_cast<double>(t.expansions));
    }
    char line[512];
    std::snprintf(line, sizeof line,
                  "| %-8s | %2d/%-3zu (%5.1f %%) | %3d | %3d | %9.1f | %9.1f | %9.1f | %6.2f | %5.2f | %5.1f | %9.0f |",
                  scene.c_str(), solved, rows.size(), 100.0 * solved / static_cast<double>(rows.size()), rechecked,
                  converged, median(time_ms), median(cpu_ms),
                  time_ms.empty() ? NAN : *std::max_element(time_ms.begin(), time_ms.end()), median(cost),
                  median(duration), median(length), median(expansions));
    std::string row = line;
    if (const auto it = kPaper.find(scene); it != kPaper.end()) {
      std::snprintf(line, sizeof line, " %8.1f | %5.2f | %5.1f | %5.3f | %6.4f | %6.4f |", it->second.time_ms,
                    it->second.cost, it->second.success, median(cost) / it->second.cost,
                    median(time_ms) / it->second.time_ms, median(cpu_ms) / it->second.time_ms);
      row += line;
    } else {
      row += " | | | | | |";
    }
    summary.push_back(row);
  }
  std::printf(
      "\n| scene | exact | re-checked | converged | median ms | median CPU ms | max ms | median cost/rho | median T s "
      "| "
      "median L m | median expansions | paper ms | paper cost | paper success %% | cost ratio | time ratio | CPU time "
      "ratio |\n|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  for (const auto& r : summary) std::printf("%s\n", r.c_str());
  if (!record_path.empty()) {
    std::vector<std::pair<std::string, double>> overrides(scene_overrides.begin(), scene_overrides.end());
    okr_eval::recordBestKnown(record_path, evaluation::variantText(overrides), time_s, validated);
  }
  if (!json_file.empty()) {
    std::ofstream f(json_file);
    f << out.dump(1) << "\n";
  }
  return 0;
}
