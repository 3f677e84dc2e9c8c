// 04: a narrow passage with and without regional optimization (RO). The corridor scene with its
// gaps narrowed to 0.68 m (the robot sphere is 0.6 m wide), planned by kRRT* with RO on and off on
// the same seeds and budget: successes and median cost side by side. RO deforms colliding edges
// through the gaps (paper Alg. 2-3). Exits 1 if neither variant solves any seed.
#include <ompl/util/Console.h>
#include <algorithm>
#include <cstdio>
#include <vector>

#include "ompl_kino_ro/adapters/kino_setup.h"
#include "ompl_kino_ro/adapters/trajectory_path.h"
#include "ompl_kino_ro/planners/kino_rrt_star.h"
#include "ompl_kino_ro/scenes/scene_generators.h"

namespace {
using namespace ompl_kino_ro;

struct Tally {
  int solved = 0;
  std::vector<double> costs;  // J/ρ of the solved runs
};

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}
}  // namespace

int main() {
  ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
  const int seeds = 6;
  const double budget_s = 1.0;
  Tally with_ro, without_ro;
  for (int seed = 1; seed <= seeds; ++seed) {
    const scenes::Scene scene = scenes::makeScene("corridor", seed, {{"gap_width", 0.68}});
    for (const bool ro : {true, false}) {
      auto ss = adapters::makeSetup(scene);
      auto planner = std::make_shared<planners::KinoRRTstar>(ss->getSpaceInformation());
      planner->setRegionalOptimization(ro);
      planner->setSeed(seed);
      ss->setPlanner(planner);
      Tally& tally = ro ? with_ro : without_ro;
      if (ss->solve(budget_s) && ss->haveExactSolutionPath()) {
        ++tally.solved;
        tally.costs.push_back(dynamics::trajectoryCost(ss->trajectoryPath()->trajectory(), ss->rho()) / ss->rho());
      }
    }
  }
  std::printf("corridor, 0.68 m gaps, %d seeds, %.1f s each\n", seeds, budget_s);
  std::printf("  RO on : %d/%d solved, median cost/rho %.2f\n", with_ro.solved, seeds, median(with_ro.costs));
  std::printf("  RO off: %d/%d solved, median cost/rho %.2f\n", without_ro.solved, seeds, median(without_ro.costs));
  std::printf("(a handful of seeds shows the mechanics; eval_planners_ro_study measures the difference)\n");
  return with_ro.solved + without_ro.solved > 0 ? 0 : 1;
}
