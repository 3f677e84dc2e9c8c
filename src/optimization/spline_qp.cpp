#include "ompl_kino_ro/optimization/spline_qp.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include "optimization/block_tridiagonal.h"
#include "optimization/quintic_hermite.h"

namespace ompl_kino_ro::optimization {
namespace {

using Mat63 = Eigen::Matrix<double, 6, 3>;
using Mat66 = Eigen::Matrix<double, 6, 6>;

SplineQP::JunctionState toJunction(const dynamics::KinoState& x) {
  SplineQP::JunctionState J;
  J.row(0) = x.p.transpose();
  J.row(1) = x.v.transpose();
  J.row(2) = x.a.transpose();
  return J;
}

// D_k = diag(1, T, T², 1, T, T²): ŷ = D_k y (quintic_hermite.h).
Eigen::Matrix<double, 6, 1> scaling(double T) {
  Eigen::Matrix<double, 6, 1> d;
  d << 1.0, T, T * T, 1.0, T, T * T;
  return d;
}

// Ascending coefficients in t (3x6, row = axis) of the piece with scaled boundary ŷ:
// c_i = (B ŷ)_i / T^i, with B's rows (quintic_hermite.h kBasis) written out.
core::PolySegment segmentFromScaled(const Mat63& y, double T) {
  core::PolySegment s;
  s.duration = T;
  const Eigen::RowVector3d dp = y.row(3) - y.row(0);
  const double inv_T = 1.0 / T, inv_T2 = inv_T * inv_T, inv_T3 = inv_T2 * inv_T;
  s.coeffs.col(0) = y.row(0).transpose();
  s.coeffs.col(1) = y.row(1).transpose() * inv_T;
  s.coeffs.col(2) = y.row(2).transpose() * (0.5 * inv_T2);
  s.coeffs.col(3) =
      (10.0 * dp - 6.0 * y.row(1) - 1.5 * y.row(2) - 4.0 * y.row(4) + 0.5 * y.row(5)).transpose() * inv_T3;
  s.coeffs.col(4) =
      (-15.0 * dp + 8.0 * y.row(1) + 1.5 * y.row(2) + 7.0 * y.row(4) - y.row(5)).transpose() * (inv_T3 * inv_T);
  s.coeffs.col(5) =
      (6.0 * dp - 3.0 * y.row(1) - 0.5 * y.row(2) - 3.0 * y.row(4) + 0.5 * y.row(5)).transpose() * (inv_T3 * inv_T2);
  return s;
}

void requireFinite(const dynamics::KinoState& x, const char* what) {
  if (!x.isFinite()) throw std::invalid_argument(std::string("SplineQP: non-finite ") + what);
}

}  // namespace

void SplineQP::reset(const std::vector<core::PolySegment>& reference) {
  if (reference.empty()) throw std::invalid_argument("SplineQP::reset: empty reference");
  const std::size_t m = reference.size();
  durations_.resize(m);
  data_.assign(m, PieceData{});
  junctions_.resize(m + 1);
  fixed_position_.assign(m + 1, 0);
  points_.clear();
  for (std::size_t k = 0; k < m; ++k) {
    const core::PolySegment& s = reference[k];
    if (!s.isFinite())
      throw std::invalid_argument("SplineQP::reset: piece " + std::to_string(k) +
                                  " has a non-finite coefficient or a duration <= 0");
    const double T = s.duration;
    durations_[k] = T;
    Mat63& t = data_[k].target;
    t.row(0) = s.position(0.0).transpose();
    t.row(1) = T * s.velocity(0.0).transpose();
    t.row(2) = T * T * s.acceleration(0.0).transpose();
    t.row(3) = s.position(T).transpose();
    t.row(4) = T * s.velocity(T).transpose();
    t.row(5) = T * T * s.acceleration(T).transpose();
    data_[k].target_rhs.noalias() = hermite::asMatrix(hermite::kPositionGram) * t;
  }
  // Initial junction states: the reference's (piece k's start; the last piece's end).
  for (std::size_t k = 0; k < m; ++k) junctions_[k] = toJunction(dynamics::stateAt(reference[k], 0.0));
  junctions_[m] = toJunction(dynamics::stateAt(reference[m - 1], reference[m - 1].duration));
}

void QPWeights::validate() const {
  for (const double v : {smooth, resemblance, collision})
    if (!(v >= 0.0) || !std::isfinite(v)) throw std::invalid_argument("QPWeights: weights must be finite and >= 0");
}

void SplineQP::setWeights(const QPWeights& w) {
  w.validate();
  weights_ = w;
}

void SplineQP::setStartState(const dynamics::KinoState& x) {
  requireFinite(x, "start state");
  junctions_.front() = toJunction(x);
}

void SplineQP::setEndState(const dynamics::KinoState& x) {
  requireFinite(x, "end state");
  junctions_.back() = toJunction(x);
}

void SplineQP::scaleDurations(double factor) {
  if (!(factor > 0.0) || !std::isfinite(factor))
    throw std::invalid_argument("SplineQP::scaleDurations: factor must be finite and > 0");
  // ŷ* and the normalized attracting moments are invariant under re-timing t -> t / factor.
  for (double& T : durations_) T *= factor;
  for (AttractingPoint& ap : points_) {
    ap.t_begin *= factor;
    ap.t_end *= factor;
  }
}

void SplineQP::checkJunctionIndex(int junction) const {
  if (junction < 1 || junction >= pieces())
    throw std::invalid_argument("SplineQP: internal junction index " + std::to_string(junction) + " outside 1.." +
                                std::to_string(pieces() - 1));
}

void SplineQP::fixJunctionPosition(int junction, const Eigen::Vector3d& p) {
  checkJunctionIndex(junction);
  if (!p.allFinite()) throw std::invalid_argument("SplineQP::fixJunctionPosition: non-finite position");
  fixed_position_[static_cast<std::size_t>(junction)] = 1;
  junctions_[static_cast<std::size_t>(junction)].row(0) = p.transpose();
}

bool SplineQP::isJunctionPositionFixed(int junction) const {
  checkJunctionIndex(junction);
  return fixed_position_[static_cast<std::size_t>(junction)] != 0;
}

void SplineQP::addAttractingPoint(const AttractingPoint& ap_in) {
  if (ap_in.piece < 0 || ap_in.piece >= pieces())
    throw std::invalid_argument("SplineQP::addAttractingPoint: piece " + std::to_string(ap_in.piece) + " outside 0.." +
                                std::to_string(pieces() - 1));
  if (!ap_in.position.allFinite() || !std::isfinite(ap_in.t_begin) || !std::isfinite(ap_in.t_end))
    throw std::invalid_argument("SplineQP::addAttractingPoint: non-finite value");
  const double T = durations_[static_cast<std::size_t>(ap_in.piece)];
  AttractingPoint ap = ap_in;
  ap.t_begin = std::max(0.0, ap.t_begin);
  ap.t_end = std::min(T, ap.t_end);
  if (!(ap.t_end > ap.t_begin)) throw std::invalid_argument("SplineQP::addAttractingPoint: empty window");
  // J_ap = T [ŷᵀ Bᵀ H(σ) B ŷ - 2 ŷᵀ Bᵀ μ qᵀ + |q|² μ_0] on σ = window / T (quintic_hermite.h).
  const std::array<double, 11> mu = hermite::windowMoments(ap.t_begin / T, ap.t_end / T);
  Mat66 hankel;
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j) hankel(i, j) = mu[static_cast<std::size_t>(i + j)];
  Eigen::Matrix<double, 6, 1> moments;
  for (int i = 0; i < 6; ++i) moments(i) = mu[static_cast<std::size_t>(i)];
  const auto B = hermite::asMatrix(hermite::kBasis);
  PieceData& d = data_[static_cast<std::size_t>(ap.piece)];
  d.ap_gram.noalias() += B.transpose() * (hankel * B);
  d.ap_rhs.noalias() += (B.transpose() * moments) * ap.position.transpose();
  d.ap_constant += mu[0] * ap.position.squaredNorm();
  ++d.point_count;
  points_.push_back(ap);
}

void SplineQP::clearAttractingPoints() {
  points_.clear();
  for (PieceData& d : data_) {
    d.ap_gram.setZero();
    d.ap_rhs.setZero();
    d.ap_constant = 0.0;
    d.point_count = 0;
  }
}

core::PolySegment SplineQP::referencePiece(int k) const {
  return segmentFromScaled(data_.at(static_cast<std::size_t>(k)).target, durations_.at(static_cast<std::size_t>(k)));
}

SplineQP::Mat63 SplineQP::scaledBoundary(int k) const {
  const std::size_t i = static_cast<std::size_t>(k);
  Mat63 y;
  y.topRows<3>() = junctions_[i];
  y.bottomRows<3>() = junctions_[i + 1];
  return scaling(durations_[i]).asDiagonal() * y;
}

void SplineQP::pieceSystem(int k, Mat66& H, Mat63& g) const {
  const PieceData& d = data_[static_cast<std::size_t>(k)];
  const double T = durations_[static_cast<std::size_t>(k)];
  const double T2 = T * T;
  const double ws = weights_.smooth / (T2 * T2 * T), wr = weights_.resemblance * T;
  H = ws * hermite::asMatrix(hermite::kJerkGram) + wr * hermite::asMatrix(hermite::kPositionGram);
  g = wr * d.target_rhs;
  if (d.point_count > 0) {
    const double wc = weights_.collision * T;
    H += wc * d.ap_gram;
    g += wc * d.ap_rhs;
  }
}

bool SplineQP::solve() {
  const int m = pieces();
  if (m < 1) throw std::logic_error("SplineQP::solve before reset");
  const int n = m - 1;  // free junctions 1..m-1 <-> system rows 0..n-1
  if (n == 0) return true;
  diag_.resize(static_cast<std::size_t>(n));
  upper_.resize(static_cast<std::size_t>(n));
  rhs_.resize(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    diag_[static_cast<std::size_t>(i)].setZero();
    rhs_[static_cast<std::size_t>(i)].setZero();
  }
  // Assemble: piece k joins junctions k and k+1, i.e. rows k-1 and k. Its energy in
  // y = [x_k; x_{k+1}] is yᵀ (D Ĥ D) y - 2 yᵀ D ĝ; stationarity in the free junctions gives the rows.
  Mat66 Hh;
  Mat63 gh;
  for (int k = 0; k < m; ++k) {
    pieceSystem(k, Hh, gh);
    const Eigen::Matrix<double, 6, 1> s = scaling(durations_[static_cast<std::size_t>(k)]);
    const Mat66 H = s.asDiagonal() * Hh * s.asDiagonal();
    const Mat63 g = s.asDiagonal() * gh;
    if (k >= 1) {  // junction k is free: row k-1
      Eigen::Matrix3d& r = rhs_[static_cast<std::size_t>(k - 1)];
      diag_[static_cast<std::size_t>(k - 1)] += H.topLeftCorner<3, 3>();
      r += g.topRows<3>();
      if (k + 1 <= n)
        upper_[static_cast<std::size_t>(k - 1)] = H.topRightCorner<3, 3>();
      else
        r.noalias() -= H.topRightCorner<3, 3>() * junctions_[static_cast<std::size_t>(m)];
    }
    if (k + 1 <= n) {  // junction k+1 is free: row k
      Eigen::Matrix3d& r = rhs_[static_cast<std::size_t>(k)];
      diag_[static_cast<std::size_t>(k)] += H.bottomRightCorner<3, 3>();
      r += g.bottomRows<3>();
      if (k == 0) r.noalias() -= H.bottomLeftCorner<3, 3>() * junctions_[0];
    }
  }
  // Fixed junction positions (Base 2): move their columns to the right-hand side using the
  // unmodified blocks, then replace their rows/columns by the identity.
  bool any_fixed = false;
  for (int i = 0; i < n; ++i) {
    if (!fixed_position_[static_cast<std::size_t>(i + 1)]) continue;
    any_fixed = true;
    const Eigen::RowVector3d val = junctions_[static_cast<std::size_t>(i + 1)].row(0);
    rhs_[static_cast<std::size_t>(i)].noalias() -= diag_[static_cast<std::size_t>(i)].col(0) * val;
    if (i > 0) rhs_[static_cast<std::size_t>(i - 1)].noalias() -= upper_[static_cast<std::size_t>(i - 1)].col(0) * val;
    if (i + 1 < n)
      rhs_[static_cast<std::size_t>(i + 1)].noalias() -= upper_[static_cast<std::size_t>(i)].row(0).transpose() * val;
  }
  if (any_fixed) {
    for (int i = 0; i < n; ++i) {
      if (!fixed_position_[static_cast<std::size_t>(i + 1)]) continue;
      Eigen::Matrix3d& D = diag_[static_cast<std::size_t>(i)];
      D.row(0).setZero();
      D.col(0).setZero();
      D(0, 0) = 1.0;
      rhs_[static_cast<std::size_t>(i)].row(0) = junctions_[static_cast<std::size_t>(i + 1)].row(0);
      if (i > 0) upper_[static_cast<std::size_t>(i - 1)].col(0).setZero();
      if (i + 1 < n) upper_[static_cast<std::size_t>(i)].row(0).setZero();
    }
  }
  if (!solveBlockTridiagonalInPlace(n, diag_.data(), upper_.data(), rhs_.data())) return false;
  for (int i = 0; i < n; ++i) junctions_[static_cast<std::size_t>(i + 1)] = rhs_[static_cast<std::size_t>(i)];
  return true;
}

dynamics::KinoState SplineQP::junctionState(int i) const {
  const JunctionState& J = junctions_.at(static_cast<std::size_t>(i));
  return {J.row(0).transpose(), J.row(1).transpose(), J.row(2).transpose()};
}

core::PolySegment SplineQP::piece(int k) const {
  if (k < 0 || k >= pieces()) throw std::out_of_range("SplineQP::piece: index out of range");
  return segmentFromScaled(scaledBoundary(k), durations_[static_cast<std::size_t>(k)]);
}

void SplineQP::pieces(std::vector<core::PolySegment>& out) const {
  out.resize(static_cast<std::size_t>(pieces()));
  for (int k = 0; k < pieces(); ++k) out[static_cast<std::size_t>(k)] = piece(k);
}

core::PiecewiseTrajectory SplineQP::trajectory() const {
  std::vector<core::PolySegment> s;
  pieces(s);
  return core::PiecewiseTrajectory(std::move(s));
}

double SplineQP::objective() const {
  // Per piece, in scaled coordinates: the energy ŷᵀĤŷ - 2ŷᵀĝ plus the constants of the
  // resemblance and attracting terms (quintic_hermite.h).
  double J = 0.0;
  Mat66 H;
  Mat63 g;
  for (int k = 0; k < pieces(); ++k) {
    const PieceData& d = data_[static_cast<std::size_t>(k)];
    const double T = durations_[static_cast<std::size_t>(k)];
    pieceSystem(k, H, g);
    const Mat63 y = scaledBoundary(k);
    J += (y.transpose() * H * y).trace() - 2.0 * (y.transpose() * g).trace();
    J += weights_.resemblance * T * (d.target.transpose() * d.target_rhs).trace();
    if (d.point_count > 0) J += weights_.collision * T * d.ap_constant;
  }
  return J;
}

}  // namespace ompl_kino_ro::optimization
