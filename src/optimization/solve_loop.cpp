#include "optimization/solve_loop.h"

namespace ompl_kino_ro::optimization {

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
