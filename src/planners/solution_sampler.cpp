#include "planners/solution_sampler.h"

#include <cmath>
#include <stdexcept>

namespace ompl_kino_ro::planners {

Eigen::Vector3d clampNorm(const Eigen::Vector3d& v, double limit) {
  const double n = v.norm();
  return n > limit ? Eigen::Vector3d(v * (limit / n)) : v;
}

SolutionSampler::SolutionSampler(std::shared_ptr<const collision::World> world, const dynamics::DynamicLimits& limits,
                                 const SolutionSamplerOptions& options)
    : world_(std::move(world)), limits_(limits), options_(options) {
  if (!world_) throw std::invalid_argument("SolutionSampler: null world");
  if (!(options.position_sigma_m >= 0 && options.velocity_sigma >= 0 && options.acceleration_sigma >= 0 &&
        options.min_scale > 0 && options.max_scale >= options.min_scale))
    throw std::invalid_argument("SolutionSampler: every sigma must be >= 0 and 0 < min_scale <= max_scale");
}

void SolutionSampler::setSolution(const core::PiecewiseTrajectory& best) { best_ = best; }

bool SolutionSampler::sample(std::mt19937_64& rng, dynamics::KinoState& x) const {
  if (best_.empty()) return false;
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  std::normal_distribution<double> n01(0.0, 1.0);
  const double T = best_.duration();
  const double log_lo = std::log(options_.min_scale), log_hi = std::log(options_.max_scale);
  const auto noise = [&](double sigma) {
    Eigen::Vector3d d;
    for (int k = 0; k < 3; ++k) d[k] = sigma * n01(rng);  // in axis order (reproducible)
    return d;
  };
  for (int attempt = 0; attempt < options_.max_tries; ++attempt) {
    const double t = T * u01(rng);
    const double k = std::exp(log_lo + (log_hi - log_lo) * u01(rng));
    x.p = best_.position(t) + noise(k * options_.position_sigma_m);
    if (!world_->bounds().contains(x.p) || !world_->isFree(x.p)) continue;
    // The same path flown faster by λ: v scales with λ, a with λ².
    const double lambda = std::exp(std::log(options_.max_speedup) * u01(rng));
    x.v = clampNorm(lambda * best_.velocity(t) + noise(k * options_.velocity_sigma), limits_.v_max);
    x.a = clampNorm(lambda * lambda * best_.acceleration(t) + noise(k * options_.acceleration_sigma), limits_.a_max);
    return true;
  }
  return false;
}

}  // namespace ompl_kino_ro::planners
