#pragma once
// How `plan` ends its search and sets its planner (docs/cli.md): `--time S` (wall clock, default
// 1 s) or `--iterations N` (count-based and deterministic), exclusive; `--param NAME=VALUE`
// (repeatable) sets a declared planner parameter.

#include <ompl/base/PlannerTerminationCondition.h>
#include <string>
#include <utility>
#include <vector>

#include "command.h"
#include "ompl_kino_ro/planners/kino_rrt_star.h"

namespace ompl_kino_ro::cli {

struct PlanBudget {
  double time_s = 1.0;           ///< --time (s), when iterations == 0
  unsigned long iterations = 0;  ///< --iterations N; 0 = the time budget
};

/// --time / --iterations; a UsageError for both, a time outside (0, 3600] s or N outside [1, 1e9].
PlanBudget planBudgetArgs(const Args& a);

/// The termination condition of a budget. A time budget is evaluated inline when the planner asks
/// (OMPL's Planner::solve(double) polls a budget of 1 s or more from a thread, every
/// min(t/100, 0.1) s, which lets the planner overrun it by up to that period); an iteration budget
/// never fires (the planner's max_iterations ends the search).
::ompl::base::PlannerTerminationCondition terminationCondition(const PlanBudget& budget);

/// The --param NAME=VALUE pairs, in order; a UsageError for one without '='.
std::vector<std::pair<std::string, std::string>> paramArgs(const Args& a);

/// Applies the budget (--iterations N: max_iterations = N and deterministic = 1) and then every
/// --param to `planner`; a bad name or value is a UsageError that names the valid parameters and
/// their ranges.
void configurePlanner(planners::KinoRRTstar& planner, const PlanBudget& budget,
                      const std::vector<std::pair<std::string, std::string>>& params);

}  // namespace ompl_kino_ro::cli
