// TrajectoryChecker: per-segment certified marching (segment_marcher.h), bounds intervals from
// polynomial roots, and the merging of intervals across bounds and segment boundaries.
#include "ompl_kino_ro/collision/trajectory_checker.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "segment_intervals.h"
#include "segment_marcher.h"

namespace ompl_kino_ro::collision {
namespace detail {

std::vector<CollisionInterval> segmentIntervals(const World& world, const TrajectoryCheckOptions& options,
                                                const core::PolySegment& s, std::vector<MarchSample>* samples) {
  detail::SegmentMarcher m(world, options, s);
  m.record(samples);
  const double T = s.duration;
  const detail::IntervalSet in = m.inBoundsIntervals();
  std::vector<CollisionInterval> out;
  auto pushOut = [&](double a, double b, bool exits) {
    CollisionInterval c;
    c.t_entry = a;
    c.t_exit = b;
    // On a bounds face: clamp away the rounding of the root time so the points are in bounds.
    const Bounds& bb = world.bounds();
    c.p_entry = m.position(a).cwiseMax(bb.min).cwiseMin(bb.max);
    c.p_exit = m.position(b).cwiseMax(bb.min).cwiseMin(bb.max);
    c.exits = exits;
    c.out_of_bounds = true;
    appendMerged(out, c);
  };
  double cur = 0.0;
  for (int i = 0; i < in.count; ++i) {
    const detail::TimeInterval iv = in.item[static_cast<std::size_t>(i)];
    if (iv.a > cur) pushOut(cur, iv.a, true);
    double t = iv.a;
    while (t <= iv.b) {
      const auto hit = m.firstHit(t, iv.b);
      if (!hit) break;
      CollisionInterval c;
      c.t_entry = hit->hit;
      c.p_entry = m.position(hit->free);
      const auto exit = m.firstExit(hit->hit, iv.b);
      c.t_exit = exit ? *exit : iv.b;
      c.p_exit = m.position(c.t_exit);
      c.exits = exit.has_value() || iv.b < T;  // at iv.b < T the bounds interval that follows continues it
      appendMerged(out, c);
      if (!exit) break;
      t = *exit;
      if (t >= iv.b) break;
    }
    cur = iv.b;
  }
  if (in.count == 0)
    pushOut(0.0, T, false);
  else if (cur < T)
    pushOut(cur, T, false);
  return out;
}

}  // namespace detail

namespace {
using detail::appendMerged;
using detail::segmentIntervals;
}  // namespace

TrajectoryChecker::TrajectoryChecker(std::shared_ptr<const World> world, const TrajectoryCheckOptions& options)
    : world_(std::move(world)), options_(options) {
  if (!world_) throw std::invalid_argument("TrajectoryChecker needs a world");
  if (!(options_.time_tolerance_s > 0.0) || !(options_.min_step_m > 0.0))
    throw std::invalid_argument("TrajectoryChecker: time_tolerance_s and min_step_m must be > 0");
  if (!(options_.exit_step_m >= 0.0) || !std::isfinite(options_.exit_step_m))
    throw std::invalid_argument("TrajectoryChecker: exit_step_m must be finite and >= 0");
}

std::optional<double> TrajectoryChecker::firstCollision(const core::PolySegment& s) const {
  detail::SegmentMarcher m(*world_, options_, s);
  const detail::IntervalSet in = m.inBoundsIntervals();
  if (in.count == 0 || in.item[0].a > 0.0) return 0.0;
  if (const auto hit = m.firstHit(0.0, in.item[0].b)) return hit->hit;
  if (in.item[0].b < s.duration) return in.item[0].b;  // leaves the bounds
  return std::nullopt;
}

bool TrajectoryChecker::isFree(const core::PolySegment& s) const {
  detail::SegmentMarcher m(*world_, options_, s);
  const detail::IntervalSet in = m.inBoundsIntervals();
  if (in.count == 0 || in.item[0].a > 0.0 || in.item[0].b < s.duration) return false;
  return m.coveredFree();
}

std::optional<double> TrajectoryChecker::firstCollision(const core::PiecewiseTrajectory& t) const {
  double t0 = 0.0;
  for (const auto& s : t.segments()) {
    if (const auto hit = firstCollision(s)) return t0 + *hit;
    t0 += s.duration;
  }
  return std::nullopt;
}

bool TrajectoryChecker::isFree(const core::PiecewiseTrajectory& t) const {
  for (const auto& s : t.segments())
    if (!isFree(s)) return false;
  return true;
}

std::vector<CollisionInterval> TrajectoryChecker::collisionIntervals(const core::PolySegment& s) const {
  return segmentIntervals(*world_, options_, s, nullptr);
}

std::vector<CollisionInterval> TrajectoryChecker::collisionIntervals(const core::PiecewiseTrajectory& t) const {
  std::vector<CollisionInterval> out;
  double t0 = 0.0;
  for (const auto& s : t.segments()) {
    for (CollisionInterval c : segmentIntervals(*world_, options_, s, nullptr)) {
      c.t_entry += t0;
      c.t_exit += t0;
      appendMerged(out, c);  // a segment ending in collision continues into the next one
    }
    t0 += s.duration;
  }
  return out;
}

double TrajectoryChecker::minClearance(const core::PolySegment& s) const {
  detail::SegmentMarcher m(*world_, options_, s);
  return m.minClearance(std::numeric_limits<double>::infinity());
}

double TrajectoryChecker::minClearance(const core::PiecewiseTrajectory& t) const {
  double best = std::numeric_limits<double>::infinity();
  for (const auto& s : t.segments()) {
    detail::SegmentMarcher m(*world_, options_, s);
    best = std::min(best, m.minClearance(best));
  }
  return best;
}

}  // namespace ompl_kino_ro::collision
