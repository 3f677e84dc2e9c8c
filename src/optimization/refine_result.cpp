#include "ompl_kino_ro/optimization/refine_result.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include "optimization/refine_support.h"

namespace ompl_kino_ro::optimization {

const char* toString(RefineStatus s) {
  switch (s) {
    case RefineStatus::kSuccess:
      return "success";
    case RefineStatus::kInvalidInput:
      return "invalid_input";
    case RefineStatus::kTooFewSegments:
      return "too_few_segments";
    case RefineStatus::kMaxIterations:
      return "max_iterations";
    case RefineStatus::kSolveFailed:
      return "solve_failed";
    case RefineStatus::kLimitsNotMet:
      return "limits_not_met";
    case RefineStatus::kNoImprovement:
      return "no_improvement";
    case RefineStatus::kInterrupted:
      return "interrupted";
  }
  return "unknown";
}

RefineStatus checkRefineInput(const core::PiecewiseTrajectory& t) {
  if (t.empty()) return RefineStatus::kInvalidInput;
  for (const core::PolySegment& s : t.segments())
    if (!s.isFinite()) return RefineStatus::kInvalidInput;
  if (t.size() < 2) return RefineStatus::kTooFewSegments;
  return RefineStatus::kSuccess;
}

void checkRefinerArguments(const char* who, const std::shared_ptr<const collision::World>& world,
                           const dynamics::DynamicLimits& limits, double rho) {
  const std::string name(who);
  if (!world) throw std::invalid_argument(name + ": null world");
  if (!limits.isValid()) throw std::invalid_argument(name + ": invalid dynamic limits");
  if (!(rho > 0.0) || !std::isfinite(rho)) throw std::invalid_argument(name + ": rho must be finite and > 0");
}

void checkRefinerArguments(const char* who, const std::shared_ptr<const collision::World>& world,
                           const dynamics::DynamicLimits& limits, double rho, const SolveLoopOptions& loop) {
  checkRefinerArguments(who, world, limits, rho);
  const std::string name(who);
  try {
    loop.validate();
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(name + ": " + e.what());
  }
}

RefineStatus toRefineStatus(SolveLoopStatus s) {
  switch (s) {
    case SolveLoopStatus::kFeasible:
      return RefineStatus::kSuccess;
    case SolveLoopStatus::kMaxIterations:
      return RefineStatus::kMaxIterations;
    case SolveLoopStatus::kStopped:
      return RefineStatus::kNoImprovement;
    case SolveLoopStatus::kSolveFailed:
      return RefineStatus::kSolveFailed;
    case SolveLoopStatus::kLimitsNotMet:
      return RefineStatus::kLimitsNotMet;
  }
  return RefineStatus::kMaxIterations;
}

}  // namespace ompl_kino_ro::optimization
