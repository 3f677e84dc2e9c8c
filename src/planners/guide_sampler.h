#pragma once
// Internal: The guide-biased state sampler of kRRT*, plus a uniform component so the
// planner stays probabilistically complete.
//
// With probability 1 - uniform_fraction: a point of the guide polyline, offset sideways by N(0, σ_h)
// (horizontal, perpendicular to the track) and vertically by N(0, σ_v); speed s ~ N(μ, σ_s) folded
// so 0 < s <= μ; direction = the track's unit direction rotated about +z by N(0, σ_ψ). Otherwise:
// position uniform in the bounds, velocity uniform in the ball |v| <= v_max. Acceleration is always
// 0 (fully constrained steer). A sample whose position is not free is redrawn (up to max_tries).
//
// Speed prior adapted to the limits: a share fast_share of the guided samples (all of them once a
// solution exists) use μ_fast = fast_speed_fraction·v_max instead of μ (if larger). Slow samples
// find a first solution through clutter; fast ones are what a short trajectory is made of, and a
// tree grown from slow nodes only cannot be rewired into a fast one (the speed is a state coordinate).
// Once solved, uniform samples also draw a uniformly in |a| <= a_max, so every full state (p, v, a)
// has positive density (asymptotic optimality, docs/planner.md § Convergence).
//
// Where along the guide: the reference code goes round-robin over the tracks. Here the
// arc length s is drawn uniformly, and, until the planner reports a solution, with probability
// frontier_fraction only from a window of ±frontier_window_m around the tree's progress along the
// guide (setProgress): a sample far beyond the tree's reach has no near-set candidate and would be
// wasted, so this focuses the search where the tree can grow (a change from the reference).
// Stall fallback: if the progress has not advanced for frontier_stall_samples guided samples (the
// window is locked on a guide section the tree cannot pass, or progress jumped to a later section
// of the guide that passes close by), the window is dropped and the whole guide is sampled until
// the progress advances again.

#include <Eigen/Core>
#include <memory>
#include <random>
#include <vector>

#include "ompl_kino_ro/collision/world.h"
#include "ompl_kino_ro/dynamics/triple_integrator.h"
#include "ompl_kino_ro/planners/kino_rrt_star_options.h"

namespace ompl_kino_ro::planners {

class GuideSampler {
 public:
  /// `guide`: polyline (>= 2 points) or empty (then every sample is uniform).
  GuideSampler(std::shared_ptr<const collision::World> world, const dynamics::DynamicLimits& limits,
               std::vector<Eigen::Vector3d> guide, const GuideSamplerOptions& options);

  /// A state with a free position; false if max_tries draws all collided.
  bool sample(std::mt19937_64& rng, dynamics::KinoState& x);

  /// Arc length (m) along the guide of the point of the guide nearest to p.
  double progressOf(const Eigen::Vector3d& p) const;
  /// The tree's progress along the guide (m); the frontier window follows it.
  void setProgress(double s) {
    if (s > progress_) {
      progress_ = s;
      since_progress_ = 0;
    }
  }
  /// Once a solution exists the whole guide is sampled uniformly (anytime improvement).
  void setSolved(bool solved) { solved_ = solved; }
  double guideLength() const { return cumulative_.empty() ? 0.0 : cumulative_.back(); }

 private:
  bool sampleGuided(std::mt19937_64& rng, dynamics::KinoState& x);
  void sampleUniform(std::mt19937_64& rng, dynamics::KinoState& x) const;

  std::shared_ptr<const collision::World> world_;
  dynamics::DynamicLimits limits_;
  std::vector<Eigen::Vector3d> guide_;
  GuideSamplerOptions options_;
  std::vector<double> cumulative_;  // arc length at each guide vertex
  double progress_ = 0.0;
  long since_progress_ = 0;  // guided samples since the progress last advanced
  bool solved_ = false;
};

}  // namespace ompl_kino_ro::planners
