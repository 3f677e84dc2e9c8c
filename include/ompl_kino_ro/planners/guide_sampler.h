#pragma once
// The guide-biased state sampler of kRRT* (algorithm-notes §5.1), plus a uniform component so the
// planner stays probabilistically complete.
//
// With probability 1 - uniform_fraction: pick the next guide track (round-robin over the polyline
// segments), a point uniformly along it, offset sideways by N(0, σ_h) (horizontal, perpendicular to
// the track) and vertically by N(0, σ_v); speed s ~ N(μ, σ_s) folded so 0 < s <= μ; direction = the
// track's unit direction rotated about +z by N(0, σ_ψ). Otherwise: position uniform in the bounds,
// velocity uniform in the ball |v| <= v_max. Acceleration is always 0 (fully constrained steer).
// A sample whose position is not free is redrawn (up to max_tries).

#include <Eigen/Core>
#include <memory>
#include <random>
#include <vector>

#include "ompl_kino_ro/dynamics/triple_integrator.h"
#include "ompl_kino_ro/world/world.h"

namespace ompl_kino_ro::planners {

struct GuideSamplerOptions {
  double uniform_fraction = 0.1;  ///< probability of a uniform sample, in [0, 1]
  double speed_mean = 4.0;        ///< μ (m/s)
  double speed_sigma = 1.5;       ///< σ_s (m/s)
  double lateral_sigma = 1.0;     ///< σ_h (m)
  double vertical_sigma = 0.5;    ///< σ_v (m)
  double heading_sigma = 0.3;     ///< σ_ψ (rad)
  int max_tries = 50;
};

class GuideSampler {
 public:
  /// `guide`: polyline (>= 2 points) or empty (then every sample is uniform).
  GuideSampler(std::shared_ptr<const world::World> world, const dynamics::DynamicLimits& limits,
               std::vector<Eigen::Vector3d> guide, const GuideSamplerOptions& options);

  /// A state with a free position; false if max_tries draws all collided.
  bool sample(std::mt19937_64& rng, dynamics::KinoState& x);

 private:
  bool sampleGuided(std::mt19937_64& rng, dynamics::KinoState& x);
  void sampleUniform(std::mt19937_64& rng, dynamics::KinoState& x) const;

  std::shared_ptr<const world::World> world_;
  dynamics::DynamicLimits limits_;
  std::vector<Eigen::Vector3d> guide_;
  GuideSamplerOptions options_;
  std::size_t next_track_ = 0;
};

}  // namespace ompl_kino_ro::planners
