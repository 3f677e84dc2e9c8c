// Sampled collision search: exact point tests on a global time grid (see the header).
#include "ompl_kino_ro/collision/sampled_collision_search.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "bernstein_bounds.h"

namespace ompl_kino_ro::collision {
namespace {

Eigen::Vector3d positionAt(const core::PolySegment& s, double t) {
  Eigen::Vector3d p = s.coeffs.col(5);
  for (int i = 4; i >= 0; --i) p = p * t + s.coeffs.col(i);
  return p;
}

}  // namespace

std::vector<CollisionInterval> sampledCollisionIntervals(const World& world, const core::PiecewiseTrajectory& t,
                                                         double dt_s, SampledSearchMemory* memory) {
  if (!(dt_s > 0.0) || !std::isfinite(dt_s))
    throw std::invalid_argument("sampledCollisionIntervals: dt_s must be finite and > 0");
  constexpr double kMaxSamples = 1e7;  // a guard against absurd input, as the checker's
  if (!(t.duration() / dt_s < kMaxSamples))
    throw std::runtime_error("sampledCollisionIntervals: more than 1e7 samples (absurd duration or dt_s?)");
  std::vector<CollisionInterval> out;
  bool in_run = false;
  long next = 0;  // index of the next global sample time next * dt_s (the final sample at T: the last index)
  auto free_sample = [&]() {
    if (in_run) out.back().exits = true;
    in_run = false;
  };
  auto colliding_sample = [&](double time, const Eigen::Vector3d& p, bool in_bounds) {
    if (!in_run) {
      CollisionInterval c;
      c.t_entry = time;
      c.p_entry = p;
      c.p_exit = p;
      out.push_back(c);
      in_run = true;
    }
    CollisionInterval& c = out.back();
    c.t_exit = time;
    c.p_exit = p;
    c.exits = false;
    c.out_of_bounds = c.out_of_bounds || !in_bounds;
  };
  // One point test; returns the grid's clearance lower bound there (<= 0 when it proves nothing).
  auto sample = [&](double time, const Eigen::Vector3d& p) {
    if (!p.allFinite()) throw std::invalid_argument("sampledCollisionIntervals: the trajectory is not finite");
    if (!world.bounds().contains(p)) {
      colliding_sample(time, p, false);
      return 0.0;
    }
    double bound = -1.0;
    const auto j = static_cast<std::size_t>(next);
    if (memory && j < memory->size()) {  // d(p) >= b - |p - q| (1-Lipschitz): no grid lookup
      const SampledSearchMemory::Entry& e = (*memory)[j];
      bound = e.bound - (p - e.position).norm();
    }
    if (!(bound > 0.0)) {
      bound = world.clearanceLowerBound(p);
      if (memory) {
        if (memory->size() <= j) memory->resize(j + 1);
        (*memory)[j] = {p, bound};
      }
    }
    if (bound > 0.0 || world.isFree(p)) {
      free_sample();
      return bound;
    }
    colliding_sample(time, p, true);
    return 0.0;
  };
  // Per segment with local times. A sample whose grid clearance bound is c > 0 proves every sample
  // within c / (the segment's speed bound) of it clear of obstacles: those are only tested against
  // the scene bounds (same verdicts, fewer point tests).
  double t0 = 0.0;
  for (const core::PolySegment& s : t.segments()) {
    const double t1 = t0 + s.duration;
    const double speed = detail::speedBound(s, 0.0, s.duration);
    const bool inside = detail::hullInsideBounds(s, world.bounds());
    double free_until = -std::numeric_limits<double>::infinity();  // local time
    for (double g = static_cast<double>(next) * dt_s; g < t1; g = static_cast<double>(++next) * dt_s) {
      const double local = std::max(0.0, g - t0);
      if (local <= free_until && inside) {  // clear of obstacles, and in the bounds by the hull
        free_sample();
        continue;
      }
      const Eigen::Vector3d p = positionAt(s, local);
      if (local <= free_until && world.bounds().contains(p)) {
        free_sample();
        continue;
      }
      const double bound = sample(g, p);
      if (bound > 0.0 && speed > 0.0) free_until = local + bound / speed;
    }
    t0 = t1;
  }
  if (!t.segments().empty()) {
    const core::PolySegment& last = t.segments().back();
    sample(t0, positionAt(last, last.duration));
  }
  return out;
}

}  // namespace ompl_kino_ro::collision
