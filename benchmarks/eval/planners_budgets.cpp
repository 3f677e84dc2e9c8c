// Does KinoRRTstar keep its time budget? Runs `--runs` seeded solves (spread over the scenes) with
// OMPL's inline timed termination condition of `--time` seconds and measures the wall time of
// SimpleSetup::solve() end to end (setup, guide, search, refinement, every independent check),
// from the creation of the condition to the return. Prints the overrun (wall - budget) as median,
// 99th percentile and worst, and the worst finish time (after the search loop: refine + last
// check), and the process CPU time spent after the condition first answered true (the overrun
// without the machine's load: on a loaded machine the wall overrun also holds the time the
// process waited for a core). The promise (docs/planner.md § Budgets and determinism): overrun <= 10 ms. Also the
// time of a sample in RO QP solves (a measurement for the RO budget's price; measure it without
// --refine). A program, not a unit test: timing depends on the machine and its load.
//
//   eval_planners_budgets [--runs 200] [--time 0.2] [--scenes forest,cave,corridor,walls]
//                         [--no-ro] [--refine] [--first-seed 1]
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/util/Console.h>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <exception>
#include <sstream>
#include <string>
#include <vector>

#include "ompl_kino_ro/adapters/kino_setup.h"
#include "ompl_kino_ro/planners/kino_rrt_star.h"
#include "ompl_kino_ro/scenes/scene_generators.h"

using namespace ompl_kino_ro;
namespace ob = ompl::base;

namespace {

constexpr double kPromisedOverrunS = 0.010;

struct Args {
  int runs = 200;
  double time_s = 0.2;
  std::vector<std::string> scenes = {"forest", "cave", "corridor", "walls"};
  bool ro = true, refine = false;
  unsigned long first_seed = 1;
};

[[noreturn]] void usage(const char* why) {
  std::fprintf(stderr,
               "eval_planners_budgets: %s\nusage: eval_planners_budgets [--runs N] [--time S] [--scenes a,b] "
               "[--no-ro] [--refine] [--first-seed N]\n",
               why);
  std::exit(2);
}

Args parse(int argc, char** argv) {
  Args a;
  for (int i = 1; i < argc; ++i) {
    const std::string k = argv[i];
    const auto value = [&]() -> std::string {
      if (i + 1 >= argc) usage(("missing value for " + k).c_str());
      return argv[++i];
    };
    if (k == "--runs") {
      a.runs = std::atoi(value().c_str());
    } else if (k == "--time") {
      a.time_s = std::atof(value().c_str());
    } else if (k == "--scenes") {
      a.scenes.clear();
      std::stringstream ss(value());
      for (std::string s; std::getline(ss, s, ',');) a.scenes.push_back(s);
    } else if (k == "--no-ro") {
      a.ro = false;
    } else if (k == "--refine") {
      a.refine = true;
    } else if (k == "--first-seed") {
      a.first_seed = std::strtoul(value().c_str(), nullptr, 10);
    } else {
      usage(("unknown option " + k).c_str());
    }
  }
  if (a.runs < 1 || !(a.time_s > 0) || a.scenes.empty()) usage("need --runs >= 1, --time > 0, a scene");
  return a;
}

double processCpuSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

double quantile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(q * static_cast<double>(v.size() - 1) + 0.5)];
}

}  // namespace

int main(int argc, char** argv) try {
  const Args args = parse(argc, argv);
  ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
  std::vector<double> overrun, finish, cpu_overrun;
  double worst = -1.0, qp_per_sample_sum = 0.0;
  int worst_run = -1, exact = 0, ro_samples = 0;
  std::string worst_scene;
  for (int run = 0; run < args.runs; ++run) {
    const std::string& type = args.scenes[static_cast<std::size_t>(run) % args.scenes.size()];
    const unsigned long seed = args.first_seed + static_cast<unsigned long>(run / static_cast<int>(args.scenes.size()));
    auto ss = adapters::makeSetup(scenes::makeScene(type, seed));
    auto p = std::make_shared<planners::KinoRRTstar>(ss->getSpaceInformation());
    p->setSeed(seed);
    p->setRegionalOptimization(args.ro);
    p->setRefine(args.refine);
    ss->setPlanner(p);
    const auto t0 = std::chrono::steady_clock::now();
    const ob::PlannerTerminationCondition timed = ob::timedPlannerTerminationCondition(args.time_s);
    // The same condition, noting the process CPU time when it first answers true: the CPU time
    // spent after that is the work the planner did past its deadline, whatever the machine's load.
    double cpu_at_fire = -1.0;
    const ob::PlannerTerminationCondition ptc([&] {
      const bool fired = timed();
      if (fired && cpu_at_fire < 0) cpu_at_fire = processCpuSeconds();
      return fired;
    });
    const ob::PlannerStatus st = ss->solve(ptc);
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const double cpu_after = cpu_at_fire < 0 ? 0.0 : processCpuSeconds() - cpu_at_fire;
    cpu_overrun.push_back(cpu_after);
    const auto& s = p->statistics();
    exact += st == ob::PlannerStatus::EXACT_SOLUTION;
    overrun.push_back(wall - args.time_s);
    finish.push_back(s.finish_time_s);
    if (s.ro_qp_solves > 0 && s.iterations > 0) {
      // QP solves per sample spent in RO, against the share of time RO took: the sample's cost
      // in QP solves is (search time per sample) / (RO time per QP solve).
      // Search time: without RO, the guide, the independent checks and the finish (run without
      // --refine, the checks all fall inside the loop).
      const double search_s =
          std::max(1e-9, s.solve_time_s - s.ro_time_s - s.guide_time_s - s.finish_time_s - s.validation_time_s);
      qp_per_sample_sum +=
          (search_s / static_cast<double>(s.iterations)) / (s.ro_time_s / static_cast<double>(s.ro_qp_solves));
      ++ro_samples;
    }
    if (wall - args.time_s > worst) {
      worst = wall - args.time_s;
      worst_run = run;
      worst_scene = type + " seed " + std::to_string(seed);
    }
  }
  std::printf("eval_planners_budgets: %d runs, --time %.3f s, RO %s, refine %s, scenes", args.runs, args.time_s,
              args.ro ? "on" : "off", args.refine ? "on" : "off");
  for (const auto& s : args.scenes) std::printf(" %s", s.c_str());
  std::printf("\n  exact: %d / %d\n", exact, args.runs);
  std::printf("  overrun of solve() over the budget (ms): median %.2f, p99 %.2f, worst %.2f (run %d, %s)\n",
              1e3 * quantile(overrun, 0.5), 1e3 * quantile(overrun, 0.99), 1e3 * worst, worst_run, worst_scene.c_str());
  std::printf("  CPU time after the condition fired (ms): median %.2f, p99 %.2f, worst %.2f\n",
              1e3 * quantile(cpu_overrun, 0.5), 1e3 * quantile(cpu_overrun, 0.99),
              1e3 * *std::max_element(cpu_overrun.begin(), cpu_overrun.end()));
  std::printf("  finish time after the search loop (ms): median %.2f, worst %.2f\n", 1e3 * quantile(finish, 0.5),
              1e3 * *std::max_element(finish.begin(), finish.end()));
  if (ro_samples > 0)
    std::printf("  a sample costs %.2f RO QP solves of time (mean over %d runs with RO)\n",
                qp_per_sample_sum / ro_samples, ro_samples);
  std::printf("  promise: worst overrun <= %.0f ms: %s\n", 1e3 * kPromisedOverrunS,
              worst <= kPromisedOverrunS ? "met" : "NOT met");
  return 0;
} catch (const std::exception& e) {
  std::fprintf(stderr, "eval_planners_budgets: %s\n", e.what());
  return 2;
}
