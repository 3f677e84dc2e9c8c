#pragma once
// Internal: the order in which ChooseParent hands colliding candidates to the regional optimizer
// (the authors' rule, docs/reference.md §3.3): in the given order (ascending cost + J*), each is
// tested in full; an ineligible one costs nothing, an eligible one is optimized; the first success
// ends the search, as do the RO budget, a candidate that cannot be cheaper than the best known,
// or max_attempts optimizer calls (0 = no limit).

namespace ompl_kino_ro::planners {

enum class RegionalAttempt : int {
  kIneligible,  ///< failed the gates (NeedOptimize): not an optimizer call
  kOverBudget,  ///< the RO time budget is spent: stop
  kTooCostly,   ///< this and every later candidate cannot beat the best known cost: stop
  kFailed,      ///< the optimizer ran and failed
  kSuccess,     ///< the optimizer gave a feasible edge
};

/// Calls attempt(i) for i = 0, 1, ... < count as described above; returns the index of the first
/// success, or -1.
template <class Attempt>
int firstRegionalSuccess(int count, int max_attempts, Attempt&& attempt) {
  int calls = 0;
  for (int i = 0; i < count; ++i) {
    if (max_attempts > 0 && calls >= max_attempts) return -1;
    switch (attempt(i)) {
      case RegionalAttempt::kIneligible:
        break;
      case RegionalAttempt::kOverBudget:
      case RegionalAttempt::kTooCostly:
        return -1;
      case RegionalAttempt::kFailed:
        ++calls;
        break;
      case RegionalAttempt::kSuccess:
        return i;
    }
  }
  return -1;
}

}  // namespace ompl_kino_ro::planners
