// Does a planner keep its time budget? Runs `--runs` seeded solves (spread over the scenes) with
// an inline timed termination condition of `--time` seconds and measures the wall time of
// SimpleSetup::solve() end to end (setup, guide, search, refinement, every independent check),
// from the creation of the condition to the return. Prints the overrun (wall - budget) as median,
// 99th percentile and worst, and the worst finish time (after the search loop: refine + last
// check), and the process CPU time spent after the condition first answered true (the overrun
// without the machine's load: on a loaded machine the wall overrun also holds the time the
// process waited for a core), and per run the longest stretch between two polls of the condition
// (from the first poll on: what bounds the time from the deadline to the planner noticing it). The promise
// (docs/planner.md § Budgets and determinism): overrun <= 10 ms. Also the time of a sample in RO QP solves (a
// measurement for the RO budget's price; measure it without
// --refine). A program, not a unit test: timing depends on the machine and its load.
// `--planner` picks one of ours: krrtstar (default), kfmtstar, kastar, or the geometric pipeline
// (geometric-rrtstar); `--no-ro` and `--refine` apply to kRRT* (and `--no-ro` to kFMT*).
//
//   eval_planners_budgets [--planner krrtstar] [--runs 200] [--time 0.2]
//                         [--scenes forest,cave,corridor,walls] [--no-ro] [--refine] [--cpu-clock]
//                         [--first-seed 1]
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
#include "ompl_kino_ro/planners/geometric_pipeline.h"
#include "ompl_kino_ro/planners/kino_fmt_star.h"
#include "ompl_kino_ro/planners/kino_rrt_star.h"
#include "ompl_kino_ro/planners/kinodynamic_astar.h"
#include "ompl_kino_ro/scenes/scene_generators.h"

using namespace ompl_kino_ro;
namespace ob = ompl::base;

namespace {

constexpr double kPromisedOverrunS = 0.010;

const std::vector<std::string> kPlanners = {"krrtstar", "kfmtstar", "kastar", "geometric-rrtstar"};

struct Args {
  std::string planner = "krrtstar";
  int runs = 200;
  double time_s = 0.2;
  std::vector<std::string> scenes = {"forest", "cave", "corridor", "walls"};
  bool ro = true, refine = false, cpu_clock = false;
  unsigned long first_seed = 1;
};

[[noreturn]] void usage(const char* why) {
  std::fprintf(
      stderr,
      "eval_planners_budgets: %s\nusage: eval_planners_budgets [--planner krrtstar|kfmtstar|kastar|"
      "geometric-rrtstar] [--runs N] [--time S] [--scenes a,b] [--no-ro] [--refine] [--cpu-clock] [--first-seed N]\n",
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
    if (k == "--planner") {
      a.planner = value();
      if (std::find(kPlanners.begin(), kPlanners.end(), a.planner) == kPlanners.end())
        usage(("unknown planner " + a.planner).c_str());
    } else if (k == "--runs") {
      a.runs = std::atoi(value().c_str());
    } else if (k == "--time") {
      a.time_s = std::atof(value().c_str());
    } else if (k == "--scenes") {
      a.scenes.clear();
      std::stringstream ss(value());
      for (std::string s; std::getline(ss, s, ',');) a.scenes.push_back(s);
    } else if (k == "--no-ro") {
      a.ro = false;
    } else if (k == "--cpu-clock") {
      a.cpu_clock = true;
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

// The planner under test, seeded; `rrt` is set when it is kRRT* (the RO and finish statistics).
ob::PlannerPtr makePlanner(const Args& args, const ompl::control::SpaceInformationPtr& si, unsigned long seed,
                           std::shared_ptr<planners::KinoRRTstar>& rrt) {
  if (args.planner == "kfmtstar") {
    auto p = std::make_shared<planners::KinoFMTstar>(si);
    p->setSeed(seed);
    p->setRegionalOptimization(args.ro);
    return p;
  }
  if (args.planner == "kastar") return std::make_shared<planners::KinodynamicAstar>(si);
  if (args.planner == "geometric-rrtstar") return std::make_shared<planners::GeometricPipeline>(si, "rrtstar");
  rrt = std::make_shared<planners::KinoRRTstar>(si);
  rrt->setSeed(seed);
  rrt->setRegionalOptimization(args.ro);
  rrt->setRefine(args.refine);
  return rrt;
}

double quantile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(q * static_cast<double>(v.size() - 1) + 0.5)];
}

}  // namespace

int main(int argc, char** argv) try {
  const Args args = parse(argc, argv);
  ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
  std::vector<double> overrun, finish, cpu_overrun, detection, poll_gap;
  double worst = -1.0, worst_gap = 0.0, worst_gap_from_s = 0.0, qp_per_sample_sum = 0.0;
  std::string worst_gap_scene;
  int worst_run = -1, exact = 0, ro_samples = 0;
  std::string worst_scene;
  for (int run = 0; run < args.runs; ++run) {
    const std::string& type = args.scenes[static_cast<std::size_t>(run) % args.scenes.size()];
    const unsigned long seed = args.first_seed + static_cast<unsigned long>(run / static_cast<int>(args.scenes.size()));
    auto ss = adapters::makeSetup(scenes::makeScene(type, seed));
    std::shared_ptr<planners::KinoRRTstar> rrt;
    ss->setPlanner(makePlanner(args, ss->getSpaceInformation(), seed, rrt));
    // The clock of the budget and of every interval below: wall time (OMPL's timed condition), or
    // with --cpu-clock the process CPU time, which a loaded machine does not stretch: the overrun a
    // quiet machine would show in wall time.
    const auto now = [&args] {
      return args.cpu_clock
                 ? processCpuSeconds()
                 : std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
    };
    const double t0 = now();
    // The condition notes the process CPU time when it first answers true: the CPU time spent
    // after that is the work the planner did past its deadline, whatever the machine's load (the
    // time from the deadline to that first check is printed apart).
    double cpu_at_fire = -1.0, at_fire = -1.0, last_poll = -1.0, longest_gap = 0.0, longest_gap_from_s = 0.0;
    const ob::PlannerTerminationCondition ptc([&] {
      const double t = now();
      if (last_poll >= 0 && t - last_poll > longest_gap) {
        longest_gap = t - last_poll;
        longest_gap_from_s = last_poll - t0;
      }
      last_poll = t;
      const bool fired = t - t0 >= args.time_s;
      if (fired && cpu_at_fire < 0) {
        cpu_at_fire = processCpuSeconds();
        at_fire = now() - t0;
      }
      return fired;
    });
    const ob::PlannerStatus st = ss->solve(ptc);
    const double wall = now() - t0;
    const double cpu_after = cpu_at_fire < 0 ? 0.0 : processCpuSeconds() - cpu_at_fire;
    cpu_overrun.push_back(cpu_after);
    poll_gap.push_back(longest_gap);
    if (longest_gap > worst_gap) {
      worst_gap = longest_gap;
      worst_gap_from_s = longest_gap_from_s;
      worst_gap_scene = type + " seed " + std::to_string(seed);
    }
    if (at_fire >= 0) detection.push_back(at_fire - args.time_s);
    exact += st == ob::PlannerStatus::EXACT_SOLUTION;
    overrun.push_back(wall - args.time_s);
    if (rrt) finish.push_back(rrt->statistics().finish_time_s);
    if (rrt && rrt->statistics().ro_qp_solves > 0 && rrt->statistics().iterations > 0) {
      const auto& s = rrt->statistics();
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
  std::printf("eval_planners_budgets: %s, %d runs, --time %.3f s on the %s clock, RO %s, refine %s, scenes",
              args.planner.c_str(), args.runs, args.time_s, args.cpu_clock ? "process CPU" : "wall",
              args.ro ? "on" : "off", args.refine ? "on" : "off");
  for (const auto& s : args.scenes) std::printf(" %s", s.c_str());
  std::printf("\n  exact: %d / %d\n", exact, args.runs);
  std::printf("  overrun of solve() over the budget (ms): median %.2f, p99 %.2f, worst %.2f (run %d, %s)\n",
              1e3 * quantile(overrun, 0.5), 1e3 * quantile(overrun, 0.99), 1e3 * worst, worst_run, worst_scene.c_str());
  if (!detection.empty())
    std::printf("  from the deadline to the first check that saw it (ms): median %.2f, p99 %.2f, worst %.2f\n",
                1e3 * quantile(detection, 0.5), 1e3 * quantile(detection, 0.99),
                1e3 * *std::max_element(detection.begin(), detection.end()));
  std::printf(
      "  longest stretch between two polls of the condition (ms): median %.2f, p99 %.2f, worst %.2f (%s, from %.4f s "
      "on)\n",
      1e3 * quantile(poll_gap, 0.5), 1e3 * quantile(poll_gap, 0.99), 1e3 * worst_gap, worst_gap_scene.c_str(),
      worst_gap_from_s);
  std::printf("  CPU time after the condition fired (ms): median %.2f, p99 %.2f, worst %.2f\n",
              1e3 * quantile(cpu_overrun, 0.5), 1e3 * quantile(cpu_overrun, 0.99),
              1e3 * *std::max_element(cpu_overrun.begin(), cpu_overrun.end()));
  if (!finish.empty())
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
