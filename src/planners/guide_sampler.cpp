#include "planners/guide_sampler.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace ompl_kino_ro::planners {

GuideSampler::GuideSampler(std::shared_ptr<const collision::World> world, const dynamics::DynamicLimits& limits,
                           std::vector<Eigen::Vector3d> guide, const GuideSamplerOptions& options)
    : world_(std::move(world)), limits_(limits), guide_(std::move(guide)), options_(options) {
  if (!world_) throw std::invalid_argument("GuideSampler: null world");
  if (!(options.uniform_fraction >= 0 && options.uniform_fraction <= 1))
    throw std::invalid_argument("GuideSampler: uniform_fraction must be in [0, 1]");
  if (!(options.speed_mean > 0 && options.speed_sigma >= 0 && options.lateral_sigma >= 0 &&
        options.vertical_sigma >= 0 && options.heading_sigma >= 0))
    throw std::invalid_argument("GuideSampler: speed_mean must be > 0 and every sigma >= 0");
  if (!(options.fast_speed_fraction >= 0 && options.fast_speed_fraction <= 1 && options.fast_share >= 0 &&
        options.fast_share <= 1))
    throw std::invalid_argument("GuideSampler: fast_speed_fraction and fast_share must be in [0, 1]");
  if (!(options.frontier_fraction >= 0 && options.frontier_fraction <= 1 && options.frontier_window_m > 0 &&
        options.frontier_stall_samples >= 0))
    throw std::invalid_argument(
        "GuideSampler: frontier_fraction in [0, 1], frontier_window_m > 0, frontier_stall_samples >= 0 required");
  if (guide_.size() < 2) guide_.clear();
  double acc = 0.0;
  for (std::size_t i = 0; i < guide_.size(); ++i) {
    if (i > 0) acc += (guide_[i] - guide_[i - 1]).norm();
    cumulative_.push_back(acc);
  }
  if (!guide_.empty() && !(acc > 0)) guide_.clear();
}

double GuideSampler::progressOf(const Eigen::Vector3d& p) const {
  double best = std::numeric_limits<double>::infinity(), s_best = 0.0;
  for (std::size_t k = 0; k + 1 < guide_.size(); ++k) {
    const Eigen::Vector3d d = guide_[k + 1] - guide_[k];
    const double len2 = d.squaredNorm();
    const double u = len2 > 0 ? std::clamp((p - guide_[k]).dot(d) / len2, 0.0, 1.0) : 0.0;
    const double dist = (guide_[k] + u * d - p).squaredNorm();
    if (dist < best) {
      best = dist;
      s_best = cumulative_[k] + u * std::sqrt(len2);
    }
  }
  return s_best;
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
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  const double L = cumulative_.back();
  double lo = 0.0, hi = L;
  const bool stalled = options_.frontier_stall_samples > 0 && ++since_progress_ > options_.frontier_stall_samples;
  if (!solved_ && !stalled && u01(rng) < options_.frontier_fraction) {
    lo = std::max(0.0, progress_ - options_.frontier_window_m);
    hi = std::min(L, progress_ + options_.frontier_window_m);
  }
  const double s_along = lo + (hi - lo) * u01(rng);
  const std::size_t k =
      std::min<std::size_t>(static_cast<std::size_t>(std::upper_bound(cumulative_.begin(), cumulative_.end(), s_along) -
                                                     cumulative_.begin()),
                            guide_.size() - 1) -
      1;
  const Eigen::Vector3d head = guide_[k], track = guide_[k + 1] - guide_[k];
  const double len = track.norm();
  const Eigen::Vector3d u = len > 1e-9 ? Eigen::Vector3d(track / len) : Eigen::Vector3d::UnitX();
  std::normal_distribution<double> n01(0.0, 1.0);
  const Eigen::Vector3d pm = head + u * std::clamp(s_along - cumulative_[k], 0.0, len);
  // Sideways: the horizontal perpendicular of the track (u rotated by -90° about z).
  Eigen::Vector3d side(u.y(), -u.x(), 0.0);
  if (side.norm() < 1e-6) side = Eigen::Vector3d::UnitX();
  side.normalize();
  x.p = pm + side * (options_.lateral_sigma * n01(rng));
  x.p.z() = pm.z() + options_.vertical_sigma * n01(rng);
  if (!world_->bounds().contains(x.p)) return false;
  // Speed: N(μ, σ) folded at μ so that 0 < s <= μ (μ_fast for a share, or all once solved).
  const double fast_mean = options_.fast_speed_fraction * limits_.v_max;
  const bool fast = fast_mean > options_.speed_mean && (solved_ || u01(rng) < options_.fast_share);
  const double mean = fast ? fast_mean : options_.speed_mean;
  double s = mean + options_.speed_sigma * n01(rng);
  if (s > mean) s = 2.0 * mean - s;
  if (!(s > 0)) return false;
  s = std::min(s, limits_.v_max);
  const double psi = options_.heading_sigma * n01(rng), c = std::cos(psi), sn = std::sin(psi);
  const Eigen::Vector3d dir(c * u.x() - sn * u.y(), sn * u.x() + c * u.y(), u.z());
  x.v = s * dir.normalized();
  x.a.setZero();
  return true;
}

void GuideSampler::sampleUniform(std::mt19937_64& rng, dynamics::KinoState& x) const {
  const collision::Bounds& b = world_->bounds();
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  for (int k = 0; k < 3; ++k) x.p[k] = b.min[k] + (b.max[k] - b.min[k]) * u01(rng);
  // Velocity uniform in the ball |v| <= v_max (rejection from the cube).
  do {
    for (int k = 0; k < 3; ++k) x.v[k] = limits_.v_max * (2.0 * u01(rng) - 1.0);
  } while (x.v.squaredNorm() > limits_.v_max * limits_.v_max);
  x.a.setZero();
  if (!solved_) return;
  do {
    for (int k = 0; k < 3; ++k) x.a[k] = limits_.a_max * (2.0 * u01(rng) - 1.0);
  } while (x.a.squaredNorm() > limits_.a_max * limits_.a_max);
}

}  // namespace ompl_kino_ro::planners
