#pragma once
// The quintic Hermite basis on normalized time s = t / T ∈ [0, 1], and the Gram matrices of the
// three cost terms of the paper's QP (§III-C, Eq. 4-7) written in that basis.
//
// A quintic piece of duration T is fixed by its boundary states. With the *scaled* boundary
// vector  ŷ = [p(0), T v(0), T² a(0), p(T), T v(T), T² a(T)]  (one column per axis), its
// coefficients in s are  ĉ = B ŷ  (ĉ_i = c_i T^i, c = the ascending coefficients in t), with B the
// constant matrix below (invert the 6 boundary conditions at s = 0 and s = 1). Then, per axis,
//
//   ∫_0^T (p''')² dt            = T⁻⁵ ŷᵀ S ŷ,        S = Bᵀ S_m B,  S_m[i][j] = i(i-1)(i-2) j(j-1)(j-2) / (i+j-5)
//   ∫_0^T (p - p*)² dt           = T (ŷ - ŷ*)ᵀ R (ŷ - ŷ*),           R = Bᵀ H_m B,  H_m[i][j] = 1 / (i+j+1)
//   ∫_{σ_a T}^{σ_b T} (p - q)² dt = T [ŷᵀ Bᵀ H(σ) B ŷ - 2 q ŷᵀ Bᵀ μ + q² μ_0],  H(σ)[i][j] = μ_{i+j},
//
// where μ_n = (σ_b^{n+1} - σ_a^{n+1}) / (n+1) are the monomial moments of the window and q a constant
// attracting point. These are the matrices of docs/reference.md §7.3 (Q_s, Q_r, Q_ap in coefficients c) after the
// change of variables c = diag(T^-i) B ŷ; the S_m and H_m entries are §7.3's with T = 1.
// Working in ŷ removes the dense A⁻¹ of the reference code and keeps the numbers O(1).

#include <Eigen/Core>
#include <array>

namespace ompl_kino_ro::optimization::hermite {

/// Row-major 6x6 constant (index 6 i + j).
using Array66 = std::array<double, 36>;

/// ĉ = B ŷ for ŷ = [p0, v̂0, â0, p1, v̂1, â1]; rows c0..c5 (derived by hand, checked in the tests).
inline constexpr Array66 kBasis = {
    1.0,   0.0,  0.0,  0.0,   0.0,  0.0,   //
    0.0,   1.0,  0.0,  0.0,   0.0,  0.0,   //
    0.0,   0.0,  0.5,  0.0,   0.0,  0.0,   //
    -10.0, -6.0, -1.5, 10.0,  -4.0, 0.5,   //
    15.0,  8.0,  1.5,  -15.0, 7.0,  -1.0,  //
    -6.0,  -3.0, -0.5, 6.0,   -3.0, 0.5,
};

namespace detail {

// Bᵀ K B for a 6x6 monomial-space matrix K, at compile time.
constexpr Array66 congruence(const Array66& K) {
  Array66 KB{}, out{};
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j) {
      double s = 0.0;
      for (int k = 0; k < 6; ++k) s += K[6 * i + k] * kBasis[6 * k + j];
      KB[6 * i + j] = s;
    }
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j) {
      double s = 0.0;
      for (int k = 0; k < 6; ++k) s += kBasis[6 * k + i] * KB[6 * k + j];
      out[6 * i + j] = s;
    }
  return out;
}

constexpr Array66 monomialJerkGram() {
  Array66 K{};
  for (int i = 3; i < 6; ++i)
    for (int j = 3; j < 6; ++j)
      K[6 * i + j] = double(i * (i - 1) * (i - 2)) * double(j * (j - 1) * (j - 2)) / double(i + j - 5);
  return K;
}

constexpr Array66 monomialGram() {
  Array66 K{};
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j) K[6 * i + j] = 1.0 / double(i + j + 1);
  return K;
}

}  // namespace detail

/// S: jerk energy of the normalized Hermite basis (∫_0^1 of the squared third s-derivative).
inline constexpr Array66 kJerkGram = detail::congruence(detail::monomialJerkGram());
/// R: position Gram matrix of the normalized Hermite basis (∫_0^1 b bᵀ ds).
inline constexpr Array66 kPositionGram = detail::congruence(detail::monomialGram());

/// A row-major constant as an Eigen matrix.
inline Eigen::Map<const Eigen::Matrix<double, 6, 6, Eigen::RowMajor>> asMatrix(const Array66& a) {
  return Eigen::Map<const Eigen::Matrix<double, 6, 6, Eigen::RowMajor>>(a.data());
}

/// The 11 monomial moments μ_n = ∫_{σa}^{σb} s^n ds, n = 0..10, of a window inside [0, 1].
inline std::array<double, 11> windowMoments(double sigma_a, double sigma_b) {
  std::array<double, 11> mu{};
  double pa = sigma_a, pb = sigma_b;
  for (int n = 0; n < 11; ++n, pa *= sigma_a, pb *= sigma_b) mu[static_cast<std::size_t>(n)] = (pb - pa) / (n + 1);
  return mu;
}

}  // namespace ompl_kino_ro::optimization::hermite
