#pragma once
// Test oracle: the spline QP solved the way the authors' code does it (docs/reference.md §7.2-§7.3), densely.
//
// Coefficients c (6 per piece per axis, ascending in t), boundary-derivative matrix A (6m x 6m,
// rows [p(0), p(T), v(0), v(T), a(0), a(T)] per piece) inverted densely, selection C with d = C D,
// M = A⁻¹ C, objective cᵀQc - 2cᵀZ with the §7.3 matrices in coefficient space, reduced system
// R_pp D_p = z_p - R_pf D_f. O(m³). It shares no code with SplineQP (different basis, different
// assembly); it only reads the problem description through SplineQP's public accessors.
// Header-only so that the micro benchmark can time it beside the O(m) solver.

#include <Eigen/Dense>
#include <vector>

#include "ompl_kino_ro/optimization/spline_qp.h"

namespace okr_test {

struct DenseProblem {
  std::vector<double> durations;
  std::vector<Eigen::Matrix<double, 3, 6>> reference;  // c* per piece (rows = axes)
  ompl_kino_ro::optimization::QPWeights weights;
  std::vector<ompl_kino_ro::optimization::AttractingPoint> points;
  std::vector<Eigen::Matrix3d> junctions;  // m + 1; entries 0, m and fixed positions are inputs
  std::vector<bool> fixed_position;        // m + 1

  static DenseProblem from(const ompl_kino_ro::optimization::SplineQP& qp) {
    DenseProblem p;
    const int m = qp.pieces();
    p.durations = qp.durations();
    for (int k = 0; k < m; ++k) p.reference.push_back(qp.referencePiece(k).coeffs);
    p.weights = qp.weights();
    p.points = qp.attractingPoints();
    for (int i = 0; i <= m; ++i) {
      p.junctions.push_back(qp.junction(i));
      p.fixed_position.push_back(i > 0 && i < m && qp.isJunctionPositionFixed(i));
    }
    return p;
  }
};

template <typename Scalar>
class DenseSplineQP {
 public:
  using Mat = Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>;

  explicit DenseSplineQP(const DenseProblem& p) : p_(p) {
    const int m = static_cast<int>(p.durations.size());
    const int nc = 6 * m;
    // Variable numbering: (junction i, order d) -> index; fixed ones first.
    var_.assign(static_cast<std::size_t>(3 * (m + 1)), -1);
    int next = 0;
    for (int pass = 0; pass < 2; ++pass)
      for (int i = 0; i <= m; ++i)
        for (int d = 0; d < 3; ++d) {
          const bool fixed = i == 0 || i == m || (d == 0 && p.fixed_position[static_cast<std::size_t>(i)]);
          if (fixed == (pass == 0)) var_[static_cast<std::size_t>(3 * i + d)] = next++;
          if (pass == 0 && d == 2 && i == m) n_fixed_ = next;
        }
    n_vars_ = next;
    Mat A = Mat::Zero(nc, nc), C = Mat::Zero(nc, n_vars_);
    Q_ = Mat::Zero(nc, nc);
    Z_ = Mat::Zero(nc, 3);
    c0_ = 0;
    for (int k = 0; k < m; ++k) {
      const Scalar T = Scalar(p.durations[static_cast<std::size_t>(k)]);
      const int o = 6 * k;
      for (int i = 0; i < 3; ++i) {
        A(o + 2 * i, o + i) = factorial(i);
        for (int j = i; j < 6; ++j) A(o + 2 * i + 1, o + j) = factorial(j) / factorial(j - i) * pow(T, j - i);
        C(o + 2 * i, var_[static_cast<std::size_t>(3 * k + i)]) = 1;
        C(o + 2 * i + 1, var_[static_cast<std::size_t>(3 * (k + 1) + i)]) = 1;
      }
      Mat Qs = Mat::Zero(6, 6), Qr(6, 6);
      for (int i = 0; i < 6; ++i)
        for (int j = 0; j < 6; ++j) {
          if (i >= 3 && j >= 3)
            Qs(i, j) = Scalar(i * (i - 1) * (i - 2) * j * (j - 1) * (j - 2)) / Scalar(i + j - 5) * pow(T, i + j - 5);
          Qr(i, j) = pow(T, i + j + 1) / Scalar(i + j + 1);
        }
      Mat cstar = p.reference[static_cast<std::size_t>(k)].transpose().cast<Scalar>();  // 6 x 3
      Q_.block(o, o, 6, 6) += Scalar(p.weights.smooth) * Qs + Scalar(p.weights.resemblance) * Qr;
      Z_.block(o, 0, 6, 3) += Scalar(p.weights.resemblance) * Qr * cstar;
      c0_ += Scalar(p.weights.resemblance) * (cstar.transpose() * Qr * cstar).trace();
    }
    for (const auto& ap : p.points) {
      const int o = 6 * ap.piece;
      Mat Qa(6, 6);
      for (int i = 0; i < 6; ++i)
        for (int j = 0; j < 6; ++j)
          Qa(i, j) = (pow(Scalar(ap.t_end), i + j + 1) - pow(Scalar(ap.t_begin), i + j + 1)) / Scalar(i + j + 1);
      Mat cap = Mat::Zero(6, 3);
      cap.row(0) = ap.position.transpose().cast<Scalar>();
      Q_.block(o, o, 6, 6) += Scalar(p.weights.collision) * Qa;
      Z_.block(o, 0, 6, 3) += Scalar(p.weights.collision) * Qa * cap;
      c0_ += Scalar(p.weights.collision) * (cap.transpose() * Qa * cap).trace();
    }
    M_ = A.inverse() * C;  // the reference code's dense inverse (calMatrixA)
    R_ = M_.transpose() * Q_ * M_;
    z_ = M_.transpose() * Z_;
  }

  /// Junction states (rows p, v, a) of the optimum.
  std::vector<Eigen::Matrix3d> solve() const {
    const int nf = n_fixed_, np = n_vars_ - n_fixed_;
    const Mat Df = fixedValues();
    const Mat rhs = z_.bottomRows(np) - R_.block(nf, 0, np, nf) * Df;
    const Mat Dp = R_.block(nf, nf, np, np).llt().solve(rhs);
    Mat D(n_vars_, 3);
    D.topRows(nf) = Df;
    D.bottomRows(np) = Dp;
    return unpack(D);
  }

  /// Gradient of J with respect to the free variables at the given junction states (np x 3).
  Mat gradient(const std::vector<Eigen::Matrix3d>& junctions) const {
    const Mat D = pack(junctions);
    return (Scalar(2) * (R_ * D - z_)).bottomRows(n_vars_ - n_fixed_);
  }

  /// J (constants included) at the given junction states.
  Scalar objective(const std::vector<Eigen::Matrix3d>& junctions) const {
    const Mat c = M_ * pack(junctions);
    return (c.transpose() * Q_ * c).trace() - Scalar(2) * (c.transpose() * Z_).trace() + c0_;
  }

  int freeVariables() const { return n_vars_ - n_fixed_; }

 private:
  static Scalar factorial(int n) {
    Scalar r = 1;
    for (int i = 2; i <= n; ++i) r *= Scalar(i);
    return r;
  }
  static Scalar pow(Scalar x, int n) {
    Scalar r = 1;
    for (int i = 0; i < n; ++i) r *= x;
    return r;
  }
  Mat fixedValues() const { return pack(p_.junctions).topRows(n_fixed_); }
  Mat pack(const std::vector<Eigen::Matrix3d>& junctions) const {
    Mat D(n_vars_, 3);
    for (std::size_t i = 0; i < junctions.size(); ++i)
      for (int d = 0; d < 3; ++d) D.row(var_[3 * i + static_cast<std::size_t>(d)]) = junctions[i].row(d).cast<Scalar>();
    return D;
  }
  std::vector<Eigen::Matrix3d> unpack(const Mat& D) const {
    std::vector<Eigen::Matrix3d> J(p_.junctions.size());
    for (std::size_t i = 0; i < J.size(); ++i)
      for (int d = 0; d < 3; ++d)
        J[i].row(d) = D.row(var_[3 * i + static_cast<std::size_t>(d)]).template cast<double>();
    return J;
  }

  const DenseProblem& p_;
  std::vector<int> var_;
  int n_fixed_ = 0, n_vars_ = 0;
  Mat Q_, Z_, M_, R_, z_;
  Scalar c0_ = 0;
};

}  // namespace okr_test
