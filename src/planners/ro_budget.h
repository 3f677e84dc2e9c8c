#pragma once
// Internal: the RO time budget's decision, in one small function so that what it is measured in
// (wall time today) can be swapped without touching the search.
//
// A regional optimization is allowed while the time spent in RO is at most
// time_fraction × scale × the elapsed solve time, with scale = 1, or, when the budget adapts,
// min(1, (successes + 1) / (0.1 calls + 1)): below a 10 % success rate the budget shrinks with it
// (the +1s keep the first calls allowed). time_fraction >= 1 means no budget.

#include <algorithm>

#include "ompl_kino_ro/planners/kino_rrt_star_options.h"

namespace ompl_kino_ro::planners {

/// What the budget is decided on.
struct RoUsage {
  double ro_s = 0.0;       ///< spent inside the regional optimizer so far
  double elapsed_s = 0.0;  ///< since the solve began
  unsigned long calls = 0, successes = 0;
};

inline bool roBudgetAllows(const RegionalEdgeOptions& o, const RoUsage& u) {
  if (o.time_fraction >= 1.0) return true;
  const double scale =
      o.budget_adapts ? std::min(1.0, (static_cast<double>(u.successes) + 1.0) / (0.1 * static_cast<double>(u.calls) + 1.0))
                      : 1.0;
  return u.ro_s <= o.time_fraction * scale * u.elapsed_s;
}

}  // namespace ompl_kino_ro::planners
