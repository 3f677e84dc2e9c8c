#pragma once
// Internal: the rules that place attracting points (paper §III-C "Collision Cost", §III-D).
//
// An attracting point pulls one time window of one piece toward a fixed position:
// J_ap = ∫_{t_begin}^{t_end} |p(t) - q|² dt (piece-local time). Each point is stored as a
// (piece, position, window) tuple, so a point can never be applied to another piece than the one it
// was made for (the reference code's per-piece bookkeeping could misassign them).
// Units: m, s. Frame: world.

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "ompl_kino_ro/collision/trajectory_checker.h"
#include "ompl_kino_ro/core/piecewise_trajectory.h"
#include "ompl_kino_ro/optimization/spline_qp.h"

namespace ompl_kino_ro::optimization {

/// The regional optimizer's rule (paper Fig. 2a):
/// P_a = P_m + max(|P_m - P_c|, min_push_m) · (P_m - P_c) / |P_m - P_c|,
/// with P_m the middle of a free path around the collision and P_c the colliding trajectory point.
/// nullopt when P_m and P_c coincide (no direction).
std::optional<Eigen::Vector3d> regionalAttractingPosition(const Eigen::Vector3d& path_middle,
                                                          const Eigen::Vector3d& colliding_point, double min_push_m);

/// The back-end's rule (Fig. 2b): the colliding point mirrored through its reference point,
/// P_a = P_r + g (P_r - P_c), with g = 1 (the paper's version) or, with `later_revision`, g = 2
/// (the authors' later code for deviations below 2 m; its gain |P_r - P_c| / 1 m beyond 2 m is left
/// out: it placed points tens of metres away and the iterates diverged).
Eigen::Vector3d mirroredAttractingPosition(const Eigen::Vector3d& reference_point,
                                           const Eigen::Vector3d& colliding_point, bool later_revision = false);

/// The back-end rule along the collision intervals of `trajectory` (the current iterate of `qp`, global
/// times): per interval a point at the entry and then one whenever more than `window_s` of colliding
/// time has passed on the same piece (candidate times every `sample_dt_s`). For a colliding point P_c
/// at local time t of piece k, P_r is `reference[k]` at the same normalized time (durations may have
/// been enlarged since), P_a = mirroredAttractingPosition(P_r, P_c), window [t - window_s, t + window_s]
/// on piece k (with `carry_over_pieces`, the window [t - window_s, t + window_s] continues into
/// the neighbouring pieces, as appendWindowOverPieces). Returns the number of points added to `qp`.
struct MirrorRule {
  bool later_revision = false;     ///< mirroredAttractingPosition's gain
  bool carry_over_pieces = false;  ///< windows cross piece boundaries
  /// With a world and normal_push_m > 0: P_a moves further by (normal_push_m - c) along the unit
  /// vector from the obstacle nearest to P_c to P_c, c = the (negative) clearance at P_c, so the
  /// pull also points out of the obstacle by the depth plus this margin (m). No world: the mirror only.
  const collision::World* world = nullptr;
  double normal_push_m = 0.0;
};
int addMirroredPoints(const core::PiecewiseTrajectory& trajectory,
                      const std::vector<collision::CollisionInterval>& intervals,
                      const std::vector<core::PolySegment>& reference, double window_s, double sample_dt_s,
                      SplineQP& qp, const MirrorRule& rule = {});

/// Splits the global window [t_begin, t_end] (clipped to [0, Σ durations]) over consecutive pieces
/// of the given durations and appends one tuple per piece it touches (unlike the
/// reference code, the padding of a window carries across piece boundaries).
void appendWindowOverPieces(const Eigen::Vector3d& position, double t_begin, double t_end,
                            const std::vector<double>& durations, std::vector<AttractingPoint>& out);

}  // namespace ompl_kino_ro::optimization
