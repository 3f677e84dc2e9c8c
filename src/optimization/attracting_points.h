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

#include "ompl_kino_ro/optimization/spline_qp.h"

namespace ompl_kino_ro::optimization {

/// The regional optimizer's rule (paper Fig. 2a):
/// P_a = P_m + max(|P_m - P_c|, min_push_m) · (P_m - P_c) / |P_m - P_c|,
/// with P_m the middle of a free path around the collision and P_c the colliding trajectory point.
/// nullopt when P_m and P_c coincide (no direction).
std::optional<Eigen::Vector3d> regionalAttractingPosition(const Eigen::Vector3d& path_middle,
                                                          const Eigen::Vector3d& colliding_point, double min_push_m);

/// The back-end's rule (the paper's version, Fig. 2b): the colliding point
/// mirrored through its reference point, P_a = P_r + (P_r - P_c).
Eigen::Vector3d mirroredAttractingPosition(const Eigen::Vector3d& reference_point,
                                           const Eigen::Vector3d& colliding_point);

/// Splits the global window [t_begin, t_end] (clipped to [0, Σ durations]) over consecutive pieces
/// of the given durations and appends one tuple per piece it touches (unlike the
/// reference code, the padding of a window carries across piece boundaries).
void appendWindowOverPieces(const Eigen::Vector3d& position, double t_begin, double t_end,
                            const std::vector<double>& durations, std::vector<AttractingPoint>& out);

}  // namespace ompl_kino_ro::optimization
