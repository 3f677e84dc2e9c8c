#pragma once
// The planning budgets `fly` uses when it plans first: the first budget, then doubled budgets while
// no exact solution is found, all together within a cap. A planner seed repeats the same random
// sequence in every attempt, so a longer attempt continues the shorter one's search (on a wall-clock
// budget, up to the machine's timing), and doubling keeps the repeated part below half of the total.
// Header-only: the flight study (benchmarks/eval/sim_flight_study.cpp) plans with the same schedule.
// Units: s.

#include <vector>

namespace ompl_kino_ro::cli {

/// `first_s`, then each attempt at least twice as long as the one before, while that fits in `cap_s`:
/// an attempt whose doubled successor would not fit is stretched to use up the cap. So
/// (first_s = 1, cap_s = 8) gives 1, 2, 5; (1, 2) gives 1 alone. The budgets sum to at most
/// max(first_s, cap_s). Needs first_s > 0 (the caller checks).
inline std::vector<double> planTimeBudgets(double first_s, double cap_s) {
  constexpr double kGrowth = 2.0;
  std::vector<double> budgets = {first_s};
  double spent = first_s;
  while (cap_s - spent >= kGrowth * budgets.back()) {
    double next = kGrowth * budgets.back();
    if (cap_s - spent - next < kGrowth * next) next = cap_s - spent;  // the last attempt: use up the cap
    budgets.push_back(next);
    spent += next;
  }
  return budgets;
}

}  // namespace ompl_kino_ro::cli
