#pragma once
// Adding a study's validated costs to a best-known file (evaluation::BestKnownCosts), the one
// implementation behind `--record-best-known FILE` of the planner-study programs.
#include <cstdio>
#include <string>
#include <vector>

#include "ompl_kino_ro/dynamics/trajectory_cost.h"
#include "ompl_kino_ro/evaluation/best_known_costs.h"

namespace okr_eval {

/// One independently validated result of a study (only those may be recorded).
struct ValidatedCost {
  std::string scene;
  unsigned long seed = 0;
  double cost_over_rho = 0.0;
  double rho = 0.0;
  std::string source;  ///< planner and configuration
};

/// Loads `path` (or starts an empty table), adds every cost for the problems (scene, `variant`,
/// seed) with the budget `time_s`, saves it and says how many became a problem's new best.
inline void recordBestKnown(const std::string& path, const std::string& variant, double time_s,
                            const std::vector<ValidatedCost>& costs) {
  auto table = ompl_kino_ro::evaluation::BestKnownCosts::loadOrEmpty(path, ompl_kino_ro::dynamics::kDefaultRho);
  int improved = 0;
  for (const ValidatedCost& c : costs)
    improved += table.add(c.scene, variant, c.seed, {c.cost_over_rho, c.source, time_s}, c.rho) ? 1 : 0;
  table.save(path);
  std::printf("%s: %zu validated costs added, %d new best\n", path.c_str(), costs.size(), improved);
}

}  // namespace okr_eval
