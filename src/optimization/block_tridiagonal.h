#pragma once
// Symmetric positive definite block-tridiagonal systems with 3x3 blocks, solved in O(n) by block
// Cholesky elimination (block Thomas algorithm).
//
//   | D_0   U_0                 | |x_0    |   |r_0    |
//   | U_0ᵀ  D_1   U_1           | |x_1    |   |r_1    |
//   |       U_1ᵀ  D_2   ...     | |...    | = |...    |
//   |                  U_{n-2}ᵀ D_{n-1} | |x_{n-1}|   |r_{n-1}|
//
// Forward:  C_0 = D_0;  C_i = D_i - U_{i-1}ᵀ C_{i-1}⁻¹ U_{i-1},  r̃_i = r_i - U_{i-1}ᵀ C_{i-1}⁻¹ r̃_{i-1}.
// Backward: x_{n-1} = C_{n-1}⁻¹ r̃_{n-1};  x_i = C_i⁻¹ r̃_i - (C_i⁻¹ U_i) x_{i+1}.
// Every C_i is a Schur complement of an SPD matrix, hence SPD: each step is a 3x3 Cholesky.
// The right-hand side has 3 columns (the x, y, z axes share the matrix).

#include <Eigen/Core>
#include <cmath>

namespace ompl_kino_ro::optimization {

/// 3x3 Cholesky factor C = L Lᵀ written out (Eigen's generic LLT takes the dynamic-size
/// triangular-solve path even for fixed 3x3 blocks, which dominated the QP's time).
class Cholesky3 {
 public:
  /// False if C is not (numerically) positive definite.
  bool compute(const Eigen::Matrix3d& C) {
    const double c00 = C(0, 0);
    if (!(c00 > 0.0)) return false;
    l00_ = std::sqrt(c00);
    i00_ = 1.0 / l00_;
    l10_ = C(1, 0) * i00_;
    l20_ = C(2, 0) * i00_;
    const double d1 = C(1, 1) - l10_ * l10_;
    if (!(d1 > 0.0)) return false;
    const double l11 = std::sqrt(d1);
    i11_ = 1.0 / l11;
    l21_ = (C(2, 1) - l20_ * l10_) * i11_;
    const double d2 = C(2, 2) - l20_ * l20_ - l21_ * l21_;
    if (!(d2 > 0.0)) return false;
    i22_ = 1.0 / std::sqrt(d2);
    return true;
  }
  /// X <- C⁻¹ X (forward then backward substitution, column by column).
  void solveInPlace(Eigen::Matrix3d& X) const {
    for (int j = 0; j < 3; ++j) {
      const double y0 = X(0, j) * i00_;
      const double y1 = (X(1, j) - l10_ * y0) * i11_;
      const double y2 = (X(2, j) - l20_ * y0 - l21_ * y1) * i22_;
      const double x2 = y2 * i22_;
      const double x1 = (y1 - l21_ * x2) * i11_;
      X(0, j) = (y0 - l10_ * x1 - l20_ * x2) * i00_;
      X(1, j) = x1;
      X(2, j) = x2;
    }
  }

 private:
  double l00_ = 1, l10_ = 0, l20_ = 0, l21_ = 0, i00_ = 1, i11_ = 1, i22_ = 1;
};

/// Solves in place: on return rhs[i] holds x_i, and diag/upper are overwritten (scratch).
/// `upper` has n - 1 blocks. Returns false if a pivot block is not positive definite.
inline bool solveBlockTridiagonalInPlace(int n, Eigen::Matrix3d* diag, Eigen::Matrix3d* upper, Eigen::Matrix3d* rhs) {
  Cholesky3 llt;
  for (int i = 0; i < n; ++i) {
    if (i > 0) {
      // Set by the previous step: diag[i-1] = U_{i-1}, upper[i-1] = C_{i-1}⁻¹ U_{i-1},
      // rhs[i-1] = C_{i-1}⁻¹ r̃_{i-1}.
      diag[i].noalias() -= diag[i - 1].transpose() * upper[i - 1];
      rhs[i].noalias() -= diag[i - 1].transpose() * rhs[i - 1];
    }
    if (!llt.compute(diag[i])) return false;
    llt.solveInPlace(rhs[i]);
    if (i + 1 < n) {
      diag[i] = upper[i];  // keep U_i for the next row's update
      llt.solveInPlace(upper[i]);
    }
  }
  for (int i = n - 2; i >= 0; --i) rhs[i].noalias() -= upper[i] * rhs[i + 1];
  return true;
}

}  // namespace ompl_kino_ro::optimization
