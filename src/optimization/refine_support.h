#pragma once
// Internal: the checks and status mapping the back-end refiners share.

#include <memory>

#include "ompl_kino_ro/collision/world.h"
#include "ompl_kino_ro/core/piecewise_trajectory.h"
#include "ompl_kino_ro/dynamics/triple_integrator.h"
#include "ompl_kino_ro/optimization/refine_result.h"
#include "optimization/solve_loop.h"

namespace ompl_kino_ro::optimization {

/// Common input check: kSuccess if `t` can be refined, else the reason.
RefineStatus checkRefineInput(const core::PiecewiseTrajectory& t);

/// Constructor checks shared by the refiners: throws std::invalid_argument naming `who` on a null
/// world, invalid limits, rho <= 0, or loop options that cannot work (SolveLoopOptions::validate).
void checkRefinerArguments(const char* who, const std::shared_ptr<const collision::World>& world,
                           const dynamics::DynamicLimits& limits, double rho, const SolveLoopOptions& loop);

/// The refine status of a finished solve loop.
RefineStatus toRefineStatus(SolveLoopStatus s);

}  // namespace ompl_kino_ro::optimization
