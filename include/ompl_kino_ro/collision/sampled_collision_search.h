#pragma once
// A cheap search for collisions of a trajectory: exact point tests (World::isFree, robot sphere and
// scene bounds) at the global times 0, dt, 2 dt, ... and T. Not a certificate of freedom (a contact
// between two samples goes unseen), but every interval it reports is a proven collision: its first
// and last times are colliding samples. A refiner uses it to tell that an iterate collides, and
// where, without the certified march; an iterate it finds no collision on still needs
// TrajectoryChecker (docs/optimizer.md, "Sampled collision search").

#include <cstddef>
#include <vector>

#include "ompl_kino_ro/collision/trajectory_checker.h"
#include "ompl_kino_ro/collision/world.h"
#include "ompl_kino_ro/core/piecewise_trajectory.h"

namespace ompl_kino_ro::collision {

/// Clearance lower bounds found at earlier samples, by sample index: a cache of facts about the
/// (static) world, so an entry stays valid whatever trajectory is searched next; for an iterate
/// close to the last one it replaces most grid lookups (d(p) >= bound - |p - position|).
struct SampledSearchMemory {
  struct Entry {
    Eigen::Vector3d position;
    double bound;  ///< m, World::clearanceLowerBound(position)
  };
  std::vector<Entry> entries;
  std::size_t size() const { return entries.size(); }
  void resize(std::size_t n) { entries.resize(n, Entry{Eigen::Vector3d::Zero(), -1.0}); }
  Entry& operator[](std::size_t i) { return entries[i]; }
};

/// The runs of consecutive colliding samples of `t` at spacing `dt_s` (> 0, finite), in time order
/// and global times: t_entry / t_exit = the run's first / last colliding sample (equal for a single
/// one), p_entry / p_exit the positions there, exits = the run ends before the trajectory does,
/// out_of_bounds = a sample of the run lies outside the scene bounds. Empty: no sample collides.
/// `memory` (optional) is read and extended (same verdicts with or without it). Throws
/// std::runtime_error past 1e7 samples (absurd input, as TrajectoryChecker) and
/// std::invalid_argument for a bad dt_s or a non-finite trajectory.
std::vector<CollisionInterval> sampledCollisionIntervals(const World& world, const core::PiecewiseTrajectory& t,
                                                         double dt_s, SampledSearchMemory* memory = nullptr);

}  // namespace ompl_kino_ro::collision
