#pragma once
// Internal: the RO budget's decision, in one small function.
//
// A regional optimization is allowed while RO's share of the solve is at most time_fraction × scale,
// on one of two clocks: "wall" (time inside RO against the elapsed solve time) or "work" (RO calls
// × call_cost_samples against that plus the samples drawn: deterministic, the same share with each
// RO call priced at its measured cost in samples). scale = 1, or, when the budget adapts,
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
  unsigned long samples = 0;  ///< drawn so far
};

/// `work_clock`: decide on the work clock (o.budget_clock == "work", or deterministic mode), else on the wall clock.
inline bool roBudgetAllows(const RegionalEdgeOptions& o, bool work_clock, const RoUsage& u) {
  if (o.time_fraction >= 1.0) return true;
  const double scale =
      o.budget_adapts
          ? std::min(1.0, (static_cast<double>(u.successes) + 1.0) / (0.1 * static_cast<double>(u.calls) + 1.0))
          : 1.0;
  if (!work_clock) return u.ro_s <= o.time_fraction * scale * u.elapsed_s;
  const double ro_work = o.call_cost_samples * static_cast<double>(u.calls);
  return ro_work <= o.time_fraction * scale * (ro_work + static_cast<double>(u.samples));
}

/// On the clock `o.budget_clock` names.
inline bool roBudgetAllows(const RegionalEdgeOptions& o, const RoUsage& u) {
  return roBudgetAllows(o, o.budget_clock != "wall", u);
}

}  // namespace ompl_kino_ro::planners
