#include "ompl_kino_ro/planners/guide_sampler.h"

#include <cmath>
#include <stdexcept>

namespace ompl_kino_ro::planners {

GuideSampler::GuideSampler(std::shared_ptr<const world::World> world, const dynamics::DynamicLimits& limits,
                           std::vector<Eigen::Vector3d> guide, const GuideSamplerOptions& options)
    : world_(std::move(world)), limits_(limits), guide_(std::move(guide)), options_(options) {
  if (!world_) throw std::invalid_argument("GuideSampler: null world");
  if (!(options.uniform_fraction >= 0 && options.uniform_fraction <= 1))
    throw std::invalid_argument("GuideSampler: uniform_fraction must be in [0, 1]");
  if (!(options.speed_mean > 0 && options.speed_sigma >= 0 && options.lateral_sigma >= 0 &&
        options.vertical_sigma >= 0 && options.heading_sigma >= 0))
    throw std::invalid_argument("GuideSampler: speed_mean must be > 0 and every sigma >= 0");
  if (guide_.size() < 2) guide_.clear();
}

bool GuideSampler::sample(std::mt19937_64& rng, dynamics::KinoState& x) {
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  for (int attempt = 0; attempt < options_.max_tries; ++attempt) {
    if (guide_.empty() || u01(rng) < options_.uniform_fraction)
      sampleUniform(rng, x);
    else if (!sampleGuided(rng, x))
      continue;
    if (world_->isFree(x.p)) return true;
  }
  return false;
}

bool GuideSampler::sampleGuided(std::mt19937_64& rng, dynamics::KinoState& x) {
  // Round-robin over the tracks (notes §5.1).
  const std::size_t k = next_track_++ % (guide_.size() - 1);
  const Eigen::Vector3d head = guide_[k], track = guide_[k + 1] - guide_[k];
  const double len = track.norm();
  const Eigen::Vector3d u = len > 1e-9 ? Eigen::Vector3d(track / len) : Eigen::Vector3d::UnitX();
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  std::normal_distribution<double> n01(0.0, 1.0);
  const Eigen::Vector3d pm = head + track * u01(rng);
  // Sideways: the horizontal perpendicular of the track (notes §5.1 rotates u by -90° about z).
  Eigen::Vector3d side(u.y(), -u.x(), 0.0);
  if (side.norm() < 1e-6) side = Eigen::Vector3d::UnitX();
  side.normalize();
  x.p = pm + side * (options_.lateral_sigma * n01(rng));
  x.p.z() = pm.z() + options_.vertical_sigma * n01(rng);
  if (!world_->bounds().contains(x.p)) return false;
  // Speed: N(μ, σ) folded at μ so that 0 < s <= μ.
  double s = options_.speed_mean + options_.speed_sigma * n01(rng);
  if (s > options_.speed_mean) s = 2.0 * options_.speed_mean - s;
  if (!(s > 0)) return false;
  s = std::min(s, limits_.v_max);
  const double psi = options_.heading_sigma * n01(rng), c = std::cos(psi), sn = std::sin(psi);
  const Eigen::Vector3d dir(c * u.x() - sn * u.y(), sn * u.x() + c * u.y(), u.z());
  x.v = s * dir.normalized();
  x.a.setZero();
  return true;
}

void GuideSampler::sampleUniform(std::mt19937_64& rng, dynamics::KinoState& x) const {
  const world::Bounds& b = world_->bounds();
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  for (int k = 0; k < 3; ++k) x.p[k] = b.min[k] + (b.max[k] - b.min[k]) * u01(rng);
  // Velocity uniform in the ball |v| <= v_max (rejection from the cube).
  do {
    for (int k = 0; k < 3; ++k) x.v[k] = limits_.v_max * (2.0 * u01(rng) - 1.0);
  } while (x.v.squaredNorm() > limits_.v_max * limits_.v_max);
  x.a.setZero();
}

}  // namespace ompl_kino_ro::planners
