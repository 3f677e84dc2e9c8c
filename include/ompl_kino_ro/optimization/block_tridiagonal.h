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
// Every C_i is a Schur complement of an SPD matrix, hence SPD: each step is a 3x3 LLT.
// The right-hand side has 3 columns (the x, y, z axes share the matrix: notes §7.2).

#include <Eigen/Cholesky>
#include <Eigen/Core>

namespace ompl_kino_ro::optimization {

/// Solves in place: on return rhs[i] holds x_i, and diag/upper are overwritten (scratch).
/// `upper` has n - 1 blocks. Returns false if a pivot block is not positive definite.
inline bool solveBlockTridiagonalInPlace(int n, Eigen::Matrix3d* diag, Eigen::Matrix3d* upper, Eigen::Matrix3d* rhs) {
  Eigen::LLT<Eigen::Matrix3d> llt;
  for (int i = 0; i < n; ++i) {
    if (i > 0) {
      // Set by the previous step: diag[i-1] = U_{i-1}, upper[i-1] = C_{i-1}⁻¹ U_{i-1},
      // rhs[i-1] = C_{i-1}⁻¹ r̃_{i-1}.
      diag[i].noalias() -= diag[i - 1].transpose() * upper[i - 1];
      rhs[i].noalias() -= diag[i - 1].transpose() * rhs[i - 1];
    }
    llt.compute(diag[i]);
    if (llt.info() != Eigen::Success) return false;
    rhs[i] = llt.solve(rhs[i]);
    if (i + 1 < n) {
      diag[i] = upper[i];  // keep U_i for the next row's update
      upper[i] = llt.solve(upper[i]);
    }
  }
  for (int i = n - 2; i >= 0; --i) rhs[i].noalias() -= upper[i] * rhs[i + 1];
  return true;
}

}  // namespace ompl_kino_ro::optimization
