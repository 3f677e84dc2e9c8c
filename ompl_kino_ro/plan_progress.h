#pragma once
// `plan`'s progress lines show the best solution so far: OMPL's intermediate-solution callback
// (kRRT* reports each improvement; planners that do not report leave the detail empty).

#include <ompl/base/ProblemDefinition.h>

#include "progress.h"

namespace ompl_kino_ro::cli {

/// Puts "best cost/rho X" into `progress` each time the planner reports a better solution
/// (J / ρ, `rho` the problem's). Does nothing if `progress` is not shown.
void reportBestCost(ProgressReporter& progress, bool shown, ::ompl::base::ProblemDefinition& pdef, double rho);

}  // namespace ompl_kino_ro::cli
