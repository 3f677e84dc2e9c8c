#include "plan_progress.h"

#include <cstdio>

namespace ompl_kino_ro::cli {

void reportBestCost(ProgressReporter& progress, bool shown, ::ompl::base::ProblemDefinition& pdef, double rho) {
  if (!shown) return;  // the callback costs the planner a path copy per improvement
  pdef.setIntermediateSolutionCallback([&progress, rho](const ::ompl::base::Planner*,
                                                        const std::vector<const ::ompl::base::State*>&,
                                                        const ::ompl::base::Cost cost) {
    char text[64];
    std::snprintf(text, sizeof text, "best cost/rho %.3f", cost.value() / rho);
    progress.detail(text);
  });
}

}  // namespace ompl_kino_ro::cli
