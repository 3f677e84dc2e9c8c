#pragma once
// Certified collision sweep of a polynomial trajectory against the FCL ground truth, for the
// independent final check. It shares nothing with the planners' fast path (no grid, no candidate
// lists, no Bernstein bounds): every clearance is World::clearanceExact (one FCL distance query of
// the sphere centre against the obstacles, minus r), the bounds test is analytic.
//
// Conservative advancement. At a sample time t with clearance c (FCL), the exact Taylor expansion
// of the quintic at t bounds the displacement:
//   |p(t + δ) - p(t)| <= f(δ) = Σ_{k=1..5} |p^(k)(t)| / k! · δ^k,
// and the distance to the obstacles is 1-Lipschitz in p, so the clearance stays >= c - f(δ) on
// [t, t + δ]. The sweep steps to the largest δ with f(δ) <= c - ε/2 (f is increasing and convex),
// where the next FCL query is made, and stops at the first sample with c < ε.
//
// Grazing contact and the tolerance ε (tolerance_m, default 1e-6 m): a trajectory whose clearance
// tends to 0 would need infinitely many steps, so
//   - accepted (free) => the clearance is >= ε/2 at every time: the robot sphere grown by ε/2 never
//     touches an obstacle (strictly free in FCL's touching-is-contact convention);
//   - rejected => at the reported time the clearance is < ε (a contact, or a graze closer than ε).
// The answer is exact outside that band, so the sweep never accepts what a sampled check (FCL at
// samples, any spacing) rejects: a rejected sample has clearance <= 0 < ε/2. It also finds what a
// sampled check misses between samples (a thin plate, a clipped corner). Each step is at least
// (ε/2) / (max speed), which bounds the work; max_queries guards against absurd inputs.
// Since every certified step keeps the clearance >= ε/2 up to the next sample, a failing sample
// lies in the band [ε/2, ε) just before the contact (or, at a segment's first sample, anywhere
// below ε): the sweep reports where the trajectory comes within ε, not how deep it goes.
//
// Distance versus collide: the query is the distance of the centre point, for which FCL is exact
// outside the obstacles and reports 0 (clamped from its -1) with the centre inside one. Any value
// below r + ε is a rejection already, and touching (clearance exactly 0) counts as contact as in
// FCL's collide, so no collide query is needed to decide.
//
// The bounds bound the sphere's centre (World::isFreeExact): the first time a coordinate leaves its
// [min, max] is found from the roots of p_k(t) - bound_k (core/real_roots.h). A contact at or
// before that time is reported first.
//
// Input: a segment with a non-finite coefficient or duration, or a negative duration, throws
// std::invalid_argument; a zero-duration segment is checked at its single point.

#include <cstddef>
#include <optional>

#include "ompl_kino_ro/collision/world.h"
#include "ompl_kino_ro/core/piecewise_trajectory.h"

namespace ompl_kino_ro::evaluation {

struct CertifiedSweepOptions {
  /// ε (m): a sample with FCL clearance below this is a contact; accepted trajectories keep at
  /// least ε/2. Must be finite and in [1e-12, 1e-2] m.
  double tolerance_m = 1e-6;
  /// FCL queries after which the sweep gives up and reports kUndecided (not free). At 1e-6 m and
  /// 10 m/s a query certifies at least 50 ns of flight, so the default is reached only by a
  /// trajectory that grazes for more than ~5 ms or a far longer one.
  std::size_t max_queries = 100'000;

  /// Throws std::invalid_argument for invalid options.
  void validate() const;
};

enum class SweepVerdict {
  kFree,         ///< certified: clearance >= ε/2 everywhere, centre inside the bounds
  kContact,      ///< a sample with clearance < ε: a collision, or a graze closer than ε
  kOutOfBounds,  ///< the centre leaves the bounds (no contact before)
  kUndecided,    ///< max_queries reached before the end (treated as not free)
};

struct SweepResult {
  SweepVerdict verdict = SweepVerdict::kUndecided;
  /// Time (s) of the contact sample, the bounds exit or where the budget ran out (segment-local
  /// or global, as the overload says).
  std::optional<double> time_s;
  /// kContact only: the FCL clearance at that sample (< ε; -r if the centre is inside an obstacle).
  double clearance_m = 0.0;
  std::size_t queries = 0;  ///< FCL distance queries

  bool free() const { return verdict == SweepVerdict::kFree; }
};

/// Times are segment-local.
SweepResult certifiedSweep(const collision::World& world, const core::PolySegment& s,
                           const CertifiedSweepOptions& options = {});
/// Times are global; segments are checked in order and the first failure is reported (an empty
/// trajectory is free). max_queries holds for the whole trajectory.
SweepResult certifiedSweep(const collision::World& world, const core::PiecewiseTrajectory& t,
                           const CertifiedSweepOptions& options = {});

}  // namespace ompl_kino_ro::evaluation
