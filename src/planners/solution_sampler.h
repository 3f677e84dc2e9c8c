#pragma once
// Internal: samples full states (p, v, a) near the current best solution of the anytime search.
//
// A time t is drawn uniformly on the best trajectory and its state x*(t) perturbed by independent
// Gaussian noise, N(0, (k·σ_p)²) per position axis, N(0, (k·σ_v)²) per velocity axis and
// N(0, (k·σ_a)²) per acceleration axis, with one scale k per sample drawn log-uniformly from
// [min_scale, max_scale] (small k refines the current homotopy class locally, large k reaches
// neighbouring ones). Velocity and acceleration are scaled back into |v| <= v_max and |a| <= a_max;
// the position must be free (redrawn up to max_tries times).
//
// This is path-biased ("local") sampling of the informed set: the planner still rejects a
// sample unless J*(start -> x) + J*(x -> goal) < the best cost, and it keeps drawing a share of
// uniform and guide samples, which is what keeps the search probabilistically complete and
// asymptotically optimal (docs/planner.md § Convergence).

#include <memory>
#include <random>

#include "ompl_kino_ro/collision/world.h"
#include "ompl_kino_ro/core/piecewise_trajectory.h"
#include "ompl_kino_ro/dynamics/triple_integrator.h"
#include "ompl_kino_ro/planners/kino_rrt_star_options.h"

namespace ompl_kino_ro::planners {

class SolutionSampler {
 public:
  SolutionSampler(std::shared_ptr<const collision::World> world, const dynamics::DynamicLimits& limits,
                  const SolutionSamplerOptions& options);

  /// The trajectory to sample around (a copy is kept); an empty one disables the sampler.
  void setSolution(const core::PiecewiseTrajectory& best);
  bool hasSolution() const { return !best_.empty(); }

  /// A state near the best solution with a free position; false if there is none or max_tries
  /// draws all collided.
  bool sample(std::mt19937_64& rng, dynamics::KinoState& x) const;

 private:
  std::shared_ptr<const collision::World> world_;
  dynamics::DynamicLimits limits_;
  SolutionSamplerOptions options_;
  core::PiecewiseTrajectory best_;
};

/// `v` scaled down to norm `limit` if it is longer.
Eigen::Vector3d clampNorm(const Eigen::Vector3d& v, double limit);

}  // namespace ompl_kino_ro::planners
