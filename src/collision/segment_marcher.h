#pragma once
// Internal: certified marching along one polynomial segment (see trajectory_checker.h for the
// argument). A marcher is a short-lived per-query object (not shared between threads).

#include <array>
#include <optional>
#include <vector>

#include "ompl_kino_ro/collision/trajectory_checker.h"
#include "ompl_kino_ro/collision/world.h"
#include "ompl_kino_ro/core/piecewise_trajectory.h"

namespace ompl_kino_ro::collision::detail {

struct TimeInterval {
  double a = 0.0, b = 0.0;
};

/// Up to 32 disjoint sorted closed intervals, without heap allocation.
struct IntervalSet {
  std::array<TimeInterval, 32> item{};
  int count = 0;
  void push(double a, double b) { item[static_cast<std::size_t>(count++)] = {a, b}; }
};

/// One free sample of the time-ordered march: time t (s), the clearance lower bound c (m, >= 0)
/// used for the step from t, and the speed bound v (m/s) of that step.
struct MarchSample {
  double t, c, v;
};

class SegmentMarcher {
 public:
  /// Throws std::invalid_argument for a non-finite segment or a negative duration.
  SegmentMarcher(const World& world, const TrajectoryCheckOptions& options, const core::PolySegment& s);

  /// Below this grid lower bound (m) a clearance query asks for the exact clearance: the grid bound
  /// is conservative by up to ~2 half cell diagonals, and there the exact value gives much longer steps.
  static double exactClearanceBelow(const World& world, const TrajectoryCheckOptions& options);

  double duration() const { return s_.duration; }
  Eigen::Vector3d position(double t) const {
    Eigen::Vector3d p = s_.coeffs.col(5);
    for (int i = 4; i >= 0; --i) p = p * t + s_.coeffs.col(i);
    return p;
  }

  /// firstHit() appends each free sample it takes to `samples` (nullptr: none). Recording does not
  /// change the march.
  void record(std::vector<MarchSample>* samples) { record_ = samples; }

  /// The times in [0, T] at which the position lies in the bounds (exact, from polynomial roots).
  IntervalSet inBoundsIntervals() const;

  /// First obstacle collision in [a, b] (a sub-interval of an in-bounds interval): the time
  /// `hit` of a colliding position and `free` <= hit of a free one (hit - free <= tolerance,
  /// free = hit = a if p(a) collides). nullopt if [a, b] is free.
  struct Entry {
    double free, hit;
  };
  /// With refine = false the first colliding sample is returned without bisecting its entry
  /// (enough to know the segment collides).
  std::optional<Entry> firstHit(double a, double b, bool refine = true);
  /// From a colliding time a, the first free time in [a, b] (bracketed to the tolerance), or
  /// nullopt if the segment stays in collision through b.
  std::optional<double> firstExit(double a, double b);

  /// True iff [0, T] (which must lie in the bounds) is free: the same certificates as
  /// firstHit, gathered by interval covering instead of in time order (see the .cpp).
  bool coveredFree();

  /// Min over [0, T] of clearance, given the best value found so far (min_step_m tolerance).
  double minClearance(double best);

 private:
  bool freeAt(const Eigen::Vector3d& p) const;
  double clearanceAt(const Eigen::Vector3d& p) const;
  double lowerBoundAt(const Eigen::Vector3d& p) const;
  /// A lower bound (>= 0) on the clearance at p(t), or -1 if p(t) collides.
  double certifiedClearance(double t);
  /// Covers [ta, tb] of a piece with speed bound v by certified balls, bisecting the gaps.
  bool coverGap(double ta, double ca, double tb, double cb, double v);
  /// Speed bound valid on [t, piece_end] and that piece's end.
  double speedAt(double t, double& piece_end);
  /// The time reached by moving at most `dist` (m) from t, not beyond `limit`.
  double advance(double t, double dist, double limit);

  /// Counts samples; past kMaxSamples throws std::runtime_error (a guard against absurd input:
  /// a quintic inside finite bounds needs far fewer).
  void tick();

  static constexpr int kPieces = 4;
  static constexpr long kMaxSamples = 10'000'000;
  long samples_ = 0;
  std::vector<MarchSample>* record_ = nullptr;
  const World& world_;
  const TrajectoryCheckOptions& options_;
  const core::PolySegment& s_;
  double exact_below_;  ///< use the exact clearance when the grid bound is below this (m)
  std::array<double, kPieces> speed_{};
  std::array<bool, kPieces> speed_known_{};
};

}  // namespace ompl_kino_ro::collision::detail
