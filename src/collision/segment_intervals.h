#pragma once
// Internal: the collision intervals of one segment (TrajectoryChecker's march) and their joining
// into those of a trajectory.

#include <vector>

#include "ompl_kino_ro/collision/trajectory_checker.h"
#include "segment_marcher.h"

namespace ompl_kino_ro::collision::detail {

/// TrajectoryChecker::collisionIntervals(s); with `samples`, it also receives every sample of the
/// time-ordered march (SegmentMarcher::record).
std::vector<CollisionInterval> segmentIntervals(const World& world, const TrajectoryCheckOptions& options,
                                                const core::PolySegment& s, std::vector<MarchSample>* samples);

/// Appends `next` to `out`, merging it into the last interval when they touch.
inline void appendMerged(std::vector<CollisionInterval>& out, const CollisionInterval& next) {
  if (!out.empty() && out.back().t_exit >= next.t_entry) {
    CollisionInterval& last = out.back();
    if (next.t_exit >= last.t_exit) {
      last.t_exit = next.t_exit;
      last.p_exit = next.p_exit;
      last.exits = next.exits;
    }
    last.out_of_bounds = last.out_of_bounds || next.out_of_bounds;
    return;
  }
  out.push_back(next);
}

}  // namespace ompl_kino_ro::collision::detail
