// Bernstein control-point bounds of velocity and position (see bernstein_bounds.h).
#include "bernstein_bounds.h"

#include <algorithm>
#include <cmath>

namespace ompl_kino_ro::collision::detail {
namespace {

constexpr double kBinom[6][6] = {{1, 0, 0, 0, 0, 0}, {1, 1, 0, 0, 0, 0}, {1, 2, 1, 0, 0, 0},
                                 {1, 3, 3, 1, 0, 0}, {1, 4, 6, 4, 1, 0}, {1, 5, 10, 10, 5, 1}};

// Bernstein coefficients (degree n <= 5) of the polynomial with power coefficients alpha in tau.
void toBernstein(const double* alpha, int n, double* b) {
  for (int j = 0; j <= n; ++j) {
    double s = 0.0;
    for (int i = 0; i <= j; ++i) s += kBinom[j][i] / kBinom[n][i] * alpha[i];
    b[j] = s;
  }
}

}  // namespace

double speedBound(const core::PolySegment& s, double t0, double t1) {
  const double len = t1 - t0;
  double b[3][5];
  for (int k = 0; k < 3; ++k) {
    // Velocity coefficients in t: a_i = (i + 1) c_{i+1}; Taylor-shift to t0 (synthetic division).
    double a[5];
    for (int i = 0; i < 5; ++i) a[i] = (i + 1) * s.coeffs(k, i + 1);
    for (int i = 0; i < 5; ++i)
      for (int j = 3; j >= i; --j) a[j] += t0 * a[j + 1];
    // Scale to tau in [0, 1].
    double pw = 1.0;
    for (int i = 0; i < 5; ++i, pw *= len) a[i] *= pw;
    toBernstein(a, 4, b[k]);
  }
  double m2 = 0.0;
  for (int j = 0; j < 5; ++j) m2 = std::max(m2, b[0][j] * b[0][j] + b[1][j] * b[1][j] + b[2][j] * b[2][j]);
  return std::sqrt(m2);
}

bool hullInsideBounds(const core::PolySegment& s, const Bounds& bounds) {
  for (int k = 0; k < 3; ++k) {
    double a[6], b[6];
    double pw = 1.0;
    for (int i = 0; i < 6; ++i, pw *= s.duration) a[i] = s.coeffs(k, i) * pw;
    toBernstein(a, 5, b);
    for (int j = 0; j < 6; ++j)
      if (!(b[j] >= bounds.min[k] && b[j] <= bounds.max[k])) return false;
  }
  return true;
}

core::PolySegment::Coefficients normalizedCoefficients(const core::PolySegment& s) {
  core::PolySegment::Coefficients out = s.coeffs;
  double pw = 1.0;
  for (int i = 0; i < 6; ++i, pw *= s.duration) out.col(i) *= pw;
  return out;
}

core::PolySegment::Coefficients controlPoints(const core::PolySegment::Coefficients& scaled, double u, double w) {
  core::PolySegment::Coefficients out;
  const double len = w - u;
  for (int k = 0; k < 3; ++k) {
    double a[6], b[6];
    for (int i = 0; i < 6; ++i) a[i] = scaled(k, i);
    for (int i = 0; i < 5; ++i)  // Taylor shift to u (synthetic division)
      for (int j = 4; j >= i; --j) a[j] += u * a[j + 1];
    double pw = 1.0;
    for (int i = 0; i < 6; ++i, pw *= len) a[i] *= pw;
    toBernstein(a, 5, b);
    for (int j = 0; j < 6; ++j) out(k, j) = b[j];
  }
  return out;
}

}  // namespace ompl_kino_ro::collision::detail
