#pragma once
// The closed-form trajectory QP of the paper (§III-C Eq. 4-7, §III-D), solved in O(m).
//
// An m-piece quintic spline with fixed durations T_0..T_{m-1} and fixed start and end states
// (p, v, a). The decision variables are p, v, a at the m - 1 internal junctions (one value shared by
// the two adjoining pieces, so p/v/a continuity holds by construction). The objective is
//
//   J = λs ∫|p'''|² dt  +  λr ∫|p - p*|² dt  +  λc Σ_ap ∫_{window(ap)} |p - q_ap|² dt,
//
// (smoothness, resemblance to a reference spline p* with the same durations, attracting points).
// J is a quadratic in the junction states whose Hessian is block tridiagonal (each piece couples
// only its two junctions) with 3x3 blocks, shared by the x, y, z axes. It is solved by block
// Cholesky elimination (block_tridiagonal.h) in the normalized Hermite basis (quintic_hermite.h):
// O(m) work, fixed-size 3x3/6x6 Eigen arithmetic, no per-solve allocation once the object has
// seen m pieces. The reference code instead inverts the dense 6m x 6m constraint matrix (O(m³)).
//
// Positive definiteness: λr > 0 (Q_r is PD on every piece) or λs > 0 (a zero-jerk perturbation is
// quadratic on each piece, and with the start state fixed it vanishes piece by piece), also with
// junction positions fixed (Base 2). With λs = λr = 0 solve() reports a failure.
//
// Units: s, m, m/s, m/s², m/s³. Frame: world. The object is a value type: one per thread.

#include <array>
#include <vector>

#include "ompl_kino_ro/core/piecewise_trajectory.h"
#include "ompl_kino_ro/dynamics/triple_integrator.h"

namespace ompl_kino_ro::optimization {

/// An attracting point: it pulls one time window of one piece toward a fixed position,
/// J_ap = ∫_{t_begin}^{t_end} |p(t) - q|² dt (piece-local time). Stored as a (piece, position,
/// window) tuple, so a point can never act on another piece than the one it was made for.
struct AttractingPoint {
  int piece = 0;                                       ///< index of the piece it acts on (0-based)
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  ///< q (m)
  double t_begin = 0.0;                                ///< window start, piece-local (s), >= 0
  double t_end = 0.0;                                  ///< window end, piece-local (s), <= piece duration
};

/// Weights of the three terms (each user sets its own: RegionalOptimizerOptions, ProposedRefinerOptions).
struct QPWeights {
  double smooth = 0.5;        ///< λs, on ∫|jerk|² (m²/s⁵)
  double resemblance = 50.0;  ///< λr, on ∫|p - p*|² (m²·s)
  double collision = 300.0;   ///< λc, on Σ ∫_window |p - q|² (m²·s)

  /// Throws std::invalid_argument unless every weight is finite and >= 0.
  void validate() const;
};

class SplineQP {
 public:
  /// Junction state: rows p, v, a; columns x, y, z.
  using JunctionState = Eigen::Matrix3d;

  SplineQP() = default;

  /// Starts a new problem on the reference spline: m = reference.size() pieces with its durations,
  /// resemblance target p* = reference, start/end states = reference's first/last state, every
  /// junction free, no attracting points, default weights kept. The reference may be discontinuous
  /// (each piece is a target on its own). Throws std::invalid_argument on an empty reference, a
  /// non-finite coefficient or a duration <= 0.
  void reset(const std::vector<core::PolySegment>& reference);
  void reset(const core::PiecewiseTrajectory& reference) { reset(reference.segments()); }

  int pieces() const { return static_cast<int>(durations_.size()); }
  /// Current piece durations (s).
  const std::vector<double>& durations() const { return durations_; }

  /// Throws std::invalid_argument on a negative or non-finite weight.
  void setWeights(const QPWeights& weights);
  const QPWeights& weights() const { return weights_; }

  /// Fixed boundary states (default: the reference's). Throws on non-finite input.
  void setStartState(const dynamics::KinoState& x);
  void setEndState(const dynamics::KinoState& x);

  /// Time enlargement (paper §III-D: "we increase the time duration of the whole trajectory"):
  /// T_k <- factor · T_k for every piece, with the boundary states kept fixed (never plain time
  /// scaling). The resemblance target becomes the reference path re-timed,
  /// p*(t / factor), and each attracting window scales with its piece. factor > 0.
  void scaleDurations(double factor);

  /// Fixes the position of internal junction i (1..m-1); v and a stay free (Base 2).
  void fixJunctionPosition(int junction, const Eigen::Vector3d& p);
  bool isJunctionPositionFixed(int junction) const;

  /// Adds an attracting point (accumulates). Its window is piece-local at the current
  /// durations and is clipped to [0, T_piece]. Throws std::invalid_argument on a bad piece index,
  /// a non-finite value or an empty window.
  void addAttractingPoint(const AttractingPoint& ap);
  /// The tuples added so far (windows in piece-local seconds at the current durations).
  const std::vector<AttractingPoint>& attractingPoints() const { return points_; }
  void clearAttractingPoints();

  /// The resemblance target of piece k at the current durations.
  core::PolySegment referencePiece(int k) const;

  /// Solves the QP. False if the reduced Hessian is not positive definite (see above); then the
  /// junction states are unspecified.
  bool solve();

  /// Junction i = 0..m (0: start, m: end); after solve() the optimal ones inside.
  dynamics::KinoState junctionState(int i) const;
  const JunctionState& junction(int i) const { return junctions_[static_cast<std::size_t>(i)]; }
  /// Piece k of the spline defined by the junction states.
  core::PolySegment piece(int k) const;
  /// All pieces, written into `out` (its capacity is reused).
  void pieces(std::vector<core::PolySegment>& out) const;
  core::PiecewiseTrajectory trajectory() const;
  /// J at the current junction states, constant terms included (the value of the cost, ≥ 0).
  double objective() const;

 private:
  using Mat63 = Eigen::Matrix<double, 6, 3>;
  using Mat66 = Eigen::Matrix<double, 6, 6>;

  // Per piece, all in normalized time (so that scaleDurations leaves them unchanged): the target in
  // scaled boundary form ŷ* and its right-hand side R ŷ*; the attracting points' accumulated Gram
  // matrix Σ Bᵀ H(σ) B, right-hand side Σ Bᵀ μ qᵀ and constant Σ |q|² μ_0 (quintic_hermite.h).
  // They are accumulated when a point is added, so a solve only combines them with the weights.
  struct PieceData {
    Mat63 target = Mat63::Zero();
    Mat63 target_rhs = Mat63::Zero();
    Mat66 ap_gram = Mat66::Zero();
    Mat63 ap_rhs = Mat63::Zero();
    double ap_constant = 0.0;
    int point_count = 0;
  };

  void checkJunctionIndex(int junction) const;
  // Scaled boundary vector ŷ of piece k from the junction states.
  Mat63 scaledBoundary(int k) const;
  // Ĥ and ĝ of piece k in scaled coordinates (see quintic_hermite.h).
  void pieceSystem(int k, Mat66& H, Mat63& g) const;

  std::vector<double> durations_;
  std::vector<PieceData> data_;
  std::vector<JunctionState> junctions_;  // m + 1
  std::vector<char> fixed_position_;      // m + 1 (entries 0 and m unused)
  std::vector<AttractingPoint> points_;
  QPWeights weights_;
  // Solve scratch (kept to avoid allocation per solve).
  std::vector<Eigen::Matrix3d> diag_, upper_, rhs_;
};

}  // namespace ompl_kino_ro::optimization
