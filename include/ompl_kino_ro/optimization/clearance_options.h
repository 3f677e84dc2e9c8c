#pragma once
// The options and the report of the refiner's clearance step (docs/optimizer.md, "Clearance step"):
// from a collision-free trajectory within the limits (the refined one, or the refiner's input when
// the refinement fails but the input is feasible), attracting points shift the parts closer than
// `target_margin_m` to an obstacle sideways, away from it, as far as the local free space allows
// (towards the middle of a gap narrower than twice the margin). The margin is soft: every returned
// trajectory is collision-free by the continuous checker and within the limits, its least clearance
// is never below the starting trajectory's (to 0.1 mm), and if no iterate improves the clearance
// the starting trajectory is kept.
// Units: m, s. Clearances are for the refiner's world (its robot radius).

#include "ompl_kino_ro/optimization/spline_qp.h"

namespace ompl_kino_ro::optimization {

struct ClearanceOptions {
  /// Desired clearance (m) between the robot sphere and every obstacle; 0 turns the step off.
  double target_margin_m = 0.0;
  /// Rounds of "sample the clearance, add attracting points, re-solve until feasible" at most.
  int max_rounds = 10;
  /// QP solves in all (collision repairs and time enlargements included) at most.
  int max_solves = 50;
  /// QP solves of one round at most; a round that does not reach a better feasible iterate within
  /// them is retried from the last one with half the shift.
  int max_solves_per_round = 8;
  /// Spacing (s) of the clearance samples along the trajectory.
  double sample_dt_s = 0.02;
  /// A sample is short when its clearance is more than this (m) below what its place allows.
  double tolerance_m = 0.005;
  /// Half-width (s) of the smooth (raised-cosine) shift around a short sample. A sideways shift d
  /// over a bump of half-width W needs a jerk of about (d / 2)(π / W)³ and adds about
  /// (d / 2)² (π / W)⁶ W / 2 to J: wide bumps are cheap (d = 0.075 m, W = 0.8 s: 2.3 m/s³, J/ρ + 0.04 at ρ = 50).
  double taper_s = 0.8;
  /// Time enlargement within a round (the solve loop's, every duration times enlarge_factor) while
  /// an iterate is collision-free but over the limits, at most max_enlargements times: a taut
  /// trajectory runs at its speed limit, and a sideways shift lengthens it a little.
  double enlarge_factor = 1.01;
  int max_enlargements = 4;
  /// An iterate whose cost J exceeds the starting trajectory's by more than this fraction is not taken.
  double max_cost_increase = 0.25;
  /// The step re-solves on the trajectory split into pieces of at most this duration (s): one piece
  /// per front-end segment could only move a whole segment, not the part of it that is short.
  double max_piece_s = 0.25;

  /// QP weights of every round, the reference being the last iterate. Resemblance and collision
  /// (the shifted points) 100 x the refiner's, so that a round moves nearly the full shift; the
  /// smoothness term still spreads it (where two shifts in opposite directions follow closely,
  /// what the jerk allows).
  QPWeights weights{0.5, 5000.0, 30000.0};

  /// The cap of `--margin auto` (m): the largest clearance the step pursues there.
  static constexpr double kAutoMarginCapM = 0.15;

  bool enabled() const { return target_margin_m > 0.0; }
  /// Throws std::invalid_argument unless target_margin_m is finite and in [0, 10], max_rounds,
  /// max_solves and max_solves_per_round are >= 1, sample_dt_s, tolerance_m, taper_s, max_piece_s are finite and > 0
  /// and max_cost_increase is finite and >= 0, and the weights are valid with resemblance and collision > 0.
  void validate() const;
};

/// What the clearance step did (RefineResult::clearance).
struct ClearanceReport {
  bool attempted = false;  ///< the step ran (enabled, and a feasible trajectory to start from)
  bool improved = false;   ///< the returned trajectory is a clearance iterate, not the plain one
  int rounds = 0;          ///< rounds that added attracting points
  int solves = 0;          ///< QP solves of the step
  int points = 0;          ///< attracting points the step added
  bool stopped = false;    ///< the caller's stop predicate ended the step (the best iterate so far is returned)
  /// Minimum clearance (m, continuous: TrajectoryChecker::minClearance at 0.1 mm resolution) of the
  /// starting and of the returned trajectory; after >= before.
  double min_clearance_before_m = 0.0;
  double min_clearance_after_m = 0.0;
  /// Smallest target the trajectory's places allow (m): min over its samples of
  /// min(target_margin_m, the clearance the local free space gives); what "auto" can achieve there.
  double min_local_target_m = 0.0;
  /// Cost J = ∫(ρ + ½|j|²)dt of the starting and of the returned trajectory.
  double cost_before = 0.0;
  double cost_after = 0.0;
};

}  // namespace ompl_kino_ro::optimization
