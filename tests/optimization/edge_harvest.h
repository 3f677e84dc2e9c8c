#pragma once
// Colliding tree-like edges for the regional optimizer studies (tests and eval programs).
//
// An edge imitates a kRRT* ChooseParent candidate (docs/reference.md §3.3, §5): a free parent position, a free
// sample 2-5 m away (horizontal direction uniform, height within the scene), velocities of a
// speed ~ |N(mean, sigma)| pointing roughly from parent to sample (direction noise sigma_dir rad),
// zero acceleration at both ends (ACC_KNOWN); the optimal-time steer, time-enlarged if it breaks
// the limits, as the planner's edge connector does. Kept if it collides; classified by
// worthOptimizing (docs/reference.md §3.6).
//
// Also the "time enlargement only" baseline: the same two states joined at T·f^k, k = 1..K.

#include <random>
#include <vector>

#include "ompl_kino_ro/collision/trajectory_checker.h"
#include "ompl_kino_ro/dynamics/bvp_steer.h"
#include "ompl_kino_ro/dynamics/derivative_limits.h"
#include "ompl_kino_ro/dynamics/time_enlargement.h"
#include "ompl_kino_ro/optimization/need_optimize.h"

namespace okr_test {

struct HarvestedEdge {
  ompl_kino_ro::dynamics::KinoState from, to;
  ompl_kino_ro::core::PolySegment edge;
  std::vector<ompl_kino_ro::collision::CollisionInterval> collisions;
  bool worth = false;  ///< worthOptimizing(edge, collisions) with the default options
};

struct HarvestOptions {
  double min_distance_m = 2.0, max_distance_m = 5.0;
  double mean_speed = 4.0, sigma_speed = 1.5, sigma_dir_rad = 0.3;  // the authors' sampler (docs/reference.md §3.8)
  double z_margin_m = 0.5;  ///< keep positions this far from the floor and ceiling
  double rho = 50.0;
  ompl_kino_ro::dynamics::DynamicLimits limits;
  ompl_kino_ro::optimization::NeedOptimizeOptions need;
  bool worth_only = true;  ///< keep only edges that pass worthOptimizing
};

inline Eigen::Vector3d noisyDirection(std::mt19937_64& rng, const Eigen::Vector3d& dir, double sigma) {
  std::normal_distribution<double> n(0.0, sigma);
  Eigen::Vector3d d = dir.normalized() + Eigen::Vector3d(n(rng), n(rng), 0.3 * n(rng));
  return d.normalized();
}

/// Harvests `count` colliding edges (or stops after max_draws attempts).
inline std::vector<HarvestedEdge> harvestEdges(const std::shared_ptr<const ompl_kino_ro::collision::World>& world,
                                               std::mt19937_64& rng, int count, const HarvestOptions& o = {},
                                               long max_draws = 10'000'000) {
  using namespace ompl_kino_ro;
  const collision::TrajectoryChecker checker(world);
  const auto& b = world->bounds();
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::normal_distribution<double> speed(o.mean_speed, o.sigma_speed);
  std::vector<HarvestedEdge> out;
  dynamics::SteerOptions so;
  so.rho = o.rho;
  for (long draw = 0; draw < max_draws && static_cast<int>(out.size()) < count; ++draw) {
    const Eigen::Vector3d lo = b.min + Eigen::Vector3d(0.5, 0.5, o.z_margin_m);
    const Eigen::Vector3d hi = b.max - Eigen::Vector3d(0.5, 0.5, o.z_margin_m);
    const Eigen::Vector3d p0 = lo + (hi - lo).cwiseProduct(Eigen::Vector3d(u(rng), u(rng), u(rng)));
    const double ang = 2.0 * M_PI * u(rng), dist = o.min_distance_m + (o.max_distance_m - o.min_distance_m) * u(rng);
    Eigen::Vector3d p1 = p0 + dist * Eigen::Vector3d(std::cos(ang), std::sin(ang), 0.0);
    p1.z() = lo.z() + (hi.z() - lo.z()) * u(rng);
    if (!b.contains(p1) || !world->isFree(p0) || !world->isFree(p1)) continue;
    const Eigen::Vector3d dir = p1 - p0;
    HarvestedEdge e;
    e.from = dynamics::KinoState(
        p0, std::min(std::abs(speed(rng)), 0.9 * o.limits.v_max) * noisyDirection(rng, dir, o.sigma_dir_rad),
        Eigen::Vector3d::Zero());
    e.to = dynamics::KinoState(
        p1, std::min(std::abs(speed(rng)), 0.9 * o.limits.v_max) * noisyDirection(rng, dir, o.sigma_dir_rad),
        Eigen::Vector3d::Zero());
    bool feasible = false;
    const dynamics::SteerResult r = dynamics::steerWithinLimits(e.from, e.to, so, o.limits, {}, feasible);
    if (!feasible) continue;
    e.edge = r.segment;
    e.collisions = checker.collisionIntervals(e.edge);
    if (e.collisions.empty()) continue;
    e.worth = optimization::worthOptimizing(e.edge, e.collisions, o.need);
    if (o.worth_only && !e.worth) continue;
    out.push_back(std::move(e));
  }
  return out;
}

/// "Time enlargement only": the first of T·f^k (k = 1..steps) that is free and within the limits.
inline bool timeEnlargementOnly(const ompl_kino_ro::collision::TrajectoryChecker& checker, const HarvestedEdge& e,
                                const ompl_kino_ro::dynamics::DynamicLimits& limits, double factor, int steps,
                                ompl_kino_ro::core::PolySegment* result = nullptr) {
  using namespace ompl_kino_ro;
  double T = e.edge.duration;
  for (int k = 0; k < steps; ++k) {
    T *= factor;
    const core::PolySegment s =
        dynamics::minimumJerkSegment(e.from, e.to, T, dynamics::BoundaryVariant::kFullyConstrained);
    if (dynamics::withinLimits(s, limits) && checker.isFree(s)) {
      if (result) *result = s;
      return true;
    }
  }
  return false;
}

}  // namespace okr_test
