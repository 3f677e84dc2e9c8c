#pragma once
// Internal: the checks and status mapping the back-end refiners share.

#include <chrono>
#include <memory>

#include "core/thread_cpu_time.h"
#include "ompl_kino_ro/collision/world.h"
#include "ompl_kino_ro/core/piecewise_trajectory.h"
#include "ompl_kino_ro/dynamics/triple_integrator.h"
#include "ompl_kino_ro/optimization/refine_result.h"
#include "optimization/solve_loop.h"

namespace ompl_kino_ro::optimization {

/// Common input check: kSuccess if `t` can be refined, else the reason.
RefineStatus checkRefineInput(const core::PiecewiseTrajectory& t);

/// Constructor checks shared by the refiners: throws std::invalid_argument naming `who` on a null
/// world, invalid limits or rho <= 0.
void checkRefinerArguments(const char* who, const std::shared_ptr<const collision::World>& world,
                           const dynamics::DynamicLimits& limits, double rho);
/// The same for a refiner built on the solve loop, and also on loop options that cannot work
/// (SolveLoopOptions::validate).
void checkRefinerArguments(const char* who, const std::shared_ptr<const collision::World>& world,
                           const dynamics::DynamicLimits& limits, double rho, const SolveLoopOptions& loop);

/// The refine status of a finished solve loop.
RefineStatus toRefineStatus(SolveLoopStatus s);

/// Wall and thread CPU time since construction, written into a result's time_s and cpu_time_s.
class RefineClock {
 public:
  RefineClock() : wall0_(std::chrono::steady_clock::now()), cpu0_(core::threadCpuSeconds()) {}
  void stop(RefineResult& r) const {
    r.time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0_).count();
    r.cpu_time_s = core::threadCpuSeconds() - cpu0_;
  }

 private:
  std::chrono::steady_clock::time_point wall0_;
  double cpu0_;
};

}  // namespace ompl_kino_ro::optimization
