#include "optimization/solve_loop.h"

#include <cmath>
#include <stdexcept>

namespace ompl_kino_ro::optimization {

void SolveLoopOptions::validate() const {
  if (max_iterations < 1 || !(enlarge_factor > 1.0) || !std::isfinite(enlarge_factor) || max_enlargements < 0)
    throw std::invalid_argument(
        "SolveLoopOptions: need max_iterations >= 1, enlarge_factor > 1 and max_enlargements >= 0");
}

const char* toString(SolveLoopStatus s) {
  switch (s) {
    case SolveLoopStatus::kFeasible:
      return "feasible";
    case SolveLoopStatus::kMaxIterations:
      return "max_iterations";
    case SolveLoopStatus::kStopped:
      return "stopped";
    case SolveLoopStatus::kSolveFailed:
      return "solve_failed";
    case SolveLoopStatus::kLimitsNotMet:
      return "limits_not_met";
  }
  return "unknown";
}

}  // namespace ompl_kino_ro::optimization
