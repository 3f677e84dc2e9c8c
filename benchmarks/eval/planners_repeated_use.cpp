// Repeated use of one KinoRRTstar object: `--cycles` solve/clear cycles on the same SimpleSetup and
// planner in deterministic mode (seed + iteration budget). Every cycle must return the first
// cycle's trajectory bit for bit, clear() must reset the statistics, and the resident memory may
// grow by less than 5 MB from the end of the warm-up cycles to the last. Exit 1 if any of the
// three fails. A program, not a unit test (1,000 cycles take minutes); the unit test
// tests/planners/determinism_test.cpp runs a few cycles.
//
//   eval_planners_repeated_use [--cycles 1000] [--iterations 400] [--scene forest] [--seed 1] [--no-ro]
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/util/Console.h>
#include <unistd.h>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <fstream>
#include <string>

#include "ompl_kino_ro/adapters/kino_setup.h"
#include "ompl_kino_ro/planners/kino_rrt_star.h"
#include "ompl_kino_ro/scenes/scene_generators.h"

using namespace ompl_kino_ro;
namespace ob = ompl::base;

namespace {

constexpr double kMaxGrowthMb = 5.0;
constexpr int kWarmUpCycles = 10;  // allocator pools and OMPL's lazily built structures settle

double residentMb() {
  std::ifstream f("/proc/self/statm");
  long pages_total = 0, pages_resident = 0;
  f >> pages_total >> pages_resident;
  return static_cast<double>(pages_resident) * static_cast<double>(sysconf(_SC_PAGESIZE)) / (1024.0 * 1024.0);
}

bool bitIdentical(const core::PiecewiseTrajectory& a, const core::PiecewiseTrajectory& b) {
  if (a.segments().size() != b.segments().size()) return false;
  for (std::size_t i = 0; i < a.segments().size(); ++i) {
    const core::PolySegment &s = a.segments()[i], &t = b.segments()[i];
    if (s.duration != t.duration || s.coeffs != t.coeffs) return false;
  }
  return true;
}

}  // namespace

int main(int argc, char** argv) try {
  int cycles = 1000;
  unsigned long iterations = 400, seed = 1;
  std::string scene = "forest";
  bool ro = true;
  for (int i = 1; i < argc; ++i) {
    const std::string k = argv[i];
    const bool has_value = i + 1 < argc;
    if (k == "--cycles" && has_value) {
      cycles = std::atoi(argv[++i]);
    } else if (k == "--iterations" && has_value) {
      iterations = std::strtoul(argv[++i], nullptr, 10);
    } else if (k == "--scene" && has_value) {
      scene = argv[++i];
    } else if (k == "--seed" && has_value) {
      seed = std::strtoul(argv[++i], nullptr, 10);
    } else if (k == "--no-ro") {
      ro = false;
    } else {
      std::fprintf(stderr,
                   "usage: eval_planners_repeated_use [--cycles N] [--iterations N] [--scene NAME] [--seed N] "
                   "[--no-ro]\n");
      return 2;
    }
  }
  if (cycles <= kWarmUpCycles || iterations < 1) {
    std::fprintf(stderr, "eval_planners_repeated_use: need --cycles > %d and --iterations >= 1\n", kWarmUpCycles);
    return 2;
  }
  ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
  auto ss = adapters::makeSetup(scenes::makeScene(scene, seed));
  auto p = std::make_shared<planners::KinoRRTstar>(ss->getSpaceInformation());
  p->setSeed(seed);
  p->setRegionalOptimization(ro);
  p->setDeterministic(true);
  p->setMaxIterations(iterations);
  ss->setPlanner(p);

  core::PiecewiseTrajectory first;
  ob::PlannerStatus first_status;
  int differing = 0, stats_not_reset = 0;
  double rss_after_warm_up = 0.0, rss_max = 0.0;
  for (int c = 0; c < cycles; ++c) {
    const ob::PlannerStatus st = ss->solve(ob::plannerNonTerminatingCondition());
    if (c == 0) {
      first = p->solutionTrajectory();
      first_status = st;
    } else if (ob::PlannerStatus::StatusType(st) != ob::PlannerStatus::StatusType(first_status) ||
               !bitIdentical(p->solutionTrajectory(), first)) {
      ++differing;
    }
    ss->clear();
    const auto& s = p->statistics();
    if (s.iterations != 0 || s.checks != 0 || s.improvements != 0 || s.steer_calls != 0 || s.ro_calls != 0 ||
        s.first_solution_time_s >= 0 || !p->solutionTrajectory().empty())
      ++stats_not_reset;
    const double rss = residentMb();
    if (c + 1 == kWarmUpCycles) rss_after_warm_up = rss;
    rss_max = std::max(rss_max, rss);
  }
  const double growth = residentMb() - rss_after_warm_up;
  std::printf("eval_planners_repeated_use: %d solve/clear cycles, %s seed %lu, %lu iterations, RO %s\n", cycles,
              scene.c_str(), seed, iterations, ro ? "on" : "off");
  std::printf("  first status %s, %zu segments\n", first_status.asString().c_str(), first.segments().size());
  std::printf("  cycles differing from the first: %d\n", differing);
  std::printf("  clears that left statistics: %d\n", stats_not_reset);
  std::printf("  resident memory: %.1f MB after %d cycles, %.1f MB max, growth %.2f MB (limit %.0f MB)\n",
              rss_after_warm_up, kWarmUpCycles, rss_max, growth, kMaxGrowthMb);
  const bool ok = differing == 0 && stats_not_reset == 0 && growth < kMaxGrowthMb;
  std::printf("  %s\n", ok ? "met" : "NOT met");
  return ok ? 0 : 1;
} catch (const std::exception& e) {
  std::fprintf(stderr, "eval_planners_repeated_use: %s\n", e.what());
  return 2;
}
