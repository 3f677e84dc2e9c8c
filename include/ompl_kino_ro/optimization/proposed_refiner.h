#pragma once
// The back-end refiner ("Proposed" in the paper's Table II): smooths a collision-free front-end
// trajectory with the regional optimizer's QP, keeping it collision-free (paper §III-E).
//
// One piece per front-end segment with the front-end time allocation; start and end states fixed,
// p, v, a free at every internal junction (the front-end waypoints are not kept);
// resemblance target = the front-end. The first solve has no collision term. When an iterate
// collides, attracting points are added every `window_s` of colliding time: for a
// colliding point P_c at local time t of piece i, P_r is the front-end's point at the same
// (normalized) time on the same piece, and P_a = P_r + (P_r - P_c) (the paper's version)
// pulls [t - window_s, t + window_s]; the weights switch once from `weights` to
// `weights_after_collision`. Points accumulate. Iterate until collision-free and within
// the limits (durations enlarged with fixed boundary states on a limit violation) or
// `max_iterations` solves. An iterate's segments that stay close enough to the last marched free
// segment of the same index are certified without marching (collision::IncrementalChecker), with
// the same collision intervals as a full march. Never returns a worse trajectory than its input: on failure the
// result holds the input unchanged and success = false.
//
// By default colliding iterates are found by a sampled search (exact point tests every sample_dt_s)
// instead of the certified march, attracting points are also pushed out of the obstacle
// (normal_push_m), and only an iterate that could be returned (no colliding sample, within the
// limits) is certified; docs/optimizer.md, "Faster back-end, second pass".
//
// Optionally (options.clearance.target_margin_m > 0) a clearance step follows a success: attracting
// points push the parts closer than the target margin to an obstacle away from it, as far as the
// local free space allows; its iterates are checked like the refiner's, and the plain refined
// trajectory is kept when none of them is better (docs/optimizer.md, "Clearance step").
//
// @par External documentation
// H. Ye, X. Liu, C. Xu, F. Gao, "Integrating Fast Regional Optimization into Sampling-based
// Kinodynamic Planning for Multirotor Flight", §III-E, Fig. 2b, Table II.

#include <functional>
#include <memory>

#include "ompl_kino_ro/collision/trajectory_checker.h"
#include "ompl_kino_ro/collision/world.h"
#include "ompl_kino_ro/dynamics/triple_integrator.h"
#include "ompl_kino_ro/optimization/clearance_options.h"
#include "ompl_kino_ro/optimization/refine_result.h"
#include "ompl_kino_ro/optimization/solve_loop_options.h"
#include "ompl_kino_ro/optimization/spline_qp.h"
#include "ompl_kino_ro/optimization/trajectory_refiner.h"

namespace ompl_kino_ro::optimization {

struct ProposedRefinerOptions {
  /// QP solves at most 30 (the paper's version of the authors' code; docs/reference.md).
  SolveLoopOptions loop{30};
  /// Weights before the first colliding iterate and after it (the authors' values, docs/reference.md).
  QPWeights weights{3.0, 97.0, 200.0};
  QPWeights weights_after_collision{1.0, 49.5, 99.0};
  /// Half-width (s) of an attracting window and the spacing of the points along a collision.
  double window_s = 0.2;
  /// Spacing (s) of the candidate colliding times inside a collision interval.
  double sample_dt_s = 0.02;
  /// The attracting point's reflection P_a = P_r + g (P_r - P_c): false, g = 1 (the paper's
  /// version); true, g = 2 (the authors' later code below 2 m of deviation; its growth beyond is
  /// left out). The later rule is the default: on front-ends that pass obstacles at a few
  /// centimetres (kRRT* shortcuts) the paper's reflection stalls with the iterate still in contact
  /// (docs/optimizer.md, "Faster back-end").
  bool later_mirror_rule = true;
  /// true: an attracting window near a junction continues into the neighbouring piece (as the
  /// regional optimizer's); false: it is clipped to its own piece (the paper's version), which
  /// leaves a contact next to a junction pulled from one side only.
  bool carry_windows = true;
  /// true: a free iterate over the limits that starts and ends at rest is traversed
  /// slower instead (p(t / s), the smallest s that meets the limits): the same curve, so it needs
  /// neither a re-solve nor a new check (counts as an enlargement). false (default), or moving end
  /// states: the durations are enlarged with the boundary states kept and the QP re-solved (the
  /// paper's way; smoother: in the study slowing saved ~3 % CPU for +14 % ∫j²).
  bool time_scale_at_rest = false;
  /// > 0: each attracting point is also moved out of the obstacle nearest to its colliding point,
  /// along the direction away from it, by the depth plus this margin (m); 0 = the mirror alone
  /// (the paper's rule).
  double normal_push_m = 0.15;
  /// > 0: the front-end is first split into equal pieces of at most this duration (s), the same
  /// curve (the target, the first guess and P_r are unchanged), so that an attracting point can
  /// bend a part of a long front-end edge without moving the whole edge; 0 = one piece per
  /// front-end segment (the paper's version).
  double max_piece_s = 0.0;
  /// The clearance step after a successful refinement (off by default: target_margin_m = 0).
  ClearanceOptions clearance;
  /// true (default): an iterate's segments are certified free by their distance to the last
  /// marched free segment of the same index (collision::IncrementalChecker) and only the others are
  /// marched; false: every iterate is marched whole. The collision intervals, hence every result,
  /// are the same either way; only the time differs (docs/optimizer.md, "Checking the iterates").
  bool incremental_check = true;
  /// true (default): an iterate is first searched for collisions by exact point tests every
  /// `sample_dt_s` (collision::sampledCollisionIntervals); a colliding sample proves it collides and
  /// the runs of colliding samples are the intervals its attracting points are placed on, without a
  /// certified march. Only an iterate with no colliding sample is checked by the certified checker
  /// (incremental or marching), so every success is certified as before. false: every iterate is
  /// checked by the certified checker (its exact intervals; the method as first measured).
  bool sampled_collision_search = true;
  /// With sampled_collision_search: an iterate with no colliding sample that is over the limits is
  /// enlarged without the certified check (it cannot be returned; the enlarged iterate is checked).
  /// A contact the samples missed is then found on a later iterate instead.
  bool certify_only_within_limits = true;
  /// With incremental_check: march the front-end first, so that the first iterate can already be
  /// certified by its distance to it (costs one march of the front-end).
  bool remember_front_end = false;
  /// With incremental_check: a segment that no remembered march certifies is tried with the
  /// supporting half-spaces of the obstacles near it (collision::IncrementalChecker) before it is
  /// marched. Off by default: same results, but on kRRT* front-ends it cost more than it saved
  /// (docs/optimizer.md, "Faster back-end").
  bool half_space_certificate = false;
  /// The iterates' checker's collision::TrajectoryCheckOptions::exit_step_m (m): inside a collision
  /// the exit is searched in steps of at least this (the default 1 mm would take hundreds of
  /// samples through a shallow contact). Only the attracting points' sample times can change;
  /// whether an iterate is free does not.
  double exit_step_m = 0.01;

  /// Throws std::invalid_argument unless the loop and the clearance options are valid, window_s and
  /// sample_dt_s are > 0 and both resemblance weights are > 0 (the QP needs them).
  void validate() const;
};

class ProposedRefiner : public TrajectoryRefiner {
 public:
  /// `rho` is the planner's time weight (kept for reporting; the QP does not use it). Throws
  /// std::invalid_argument on a null world, invalid limits or options.
  ProposedRefiner(std::shared_ptr<const collision::World> world, const dynamics::DynamicLimits& limits, double rho,
                  const ProposedRefinerOptions& options = {});

  RefineResult refine(const core::PiecewiseTrajectory& front_end) const override;
  /// As refine(front_end), but `should_stop` is asked before every QP solve that follows a
  /// colliding iterate (an enlargement re-solve costs microseconds and is not interrupted); when it
  /// returns true the refiner gives up with status kInterrupted and the input unchanged. The
  /// planner uses it to keep its deadline.
  RefineResult refine(const core::PiecewiseTrajectory& front_end, const std::function<bool()>& should_stop) const;
  std::string name() const override { return "Proposed"; }

  const ProposedRefinerOptions& options() const { return options_; }
  double rho() const { return rho_; }

 private:
  std::shared_ptr<const collision::World> world_;
  collision::TrajectoryChecker checker_;
  dynamics::DynamicLimits limits_;
  double rho_;
  ProposedRefinerOptions options_;
};

}  // namespace ompl_kino_ro::optimization
