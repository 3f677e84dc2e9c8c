#include "ompl_kino_ro/dynamics/bvp_steer.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "ompl_kino_ro/core/real_roots.h"

namespace ompl_kino_ro::dynamics {
namespace {

// Minimum jerk energy at fixed T as a Laurent polynomial: E(T) = sum_{k=1..5} e[k] T^-k.
// Formulas of docs/reference.md §1.2 (variant 1), §1.3 (variant 2), §1.4 (variant 3), with
// Δ = p0 - p1, re-derived from min ∫|j|² under the stated boundary conditions.
struct EnergyLaurent {
  double e[6] = {0, 0, 0, 0, 0, 0};
  bool isZero() const { return e[1] == 0 && e[2] == 0 && e[3] == 0 && e[4] == 0 && e[5] == 0; }
  bool isFinite() const {
    return std::isfinite(e[1]) && std::isfinite(e[2]) && std::isfinite(e[3]) && std::isfinite(e[4]) &&
           std::isfinite(e[5]);
  }
  double at(double T) const {
    const double u = 1.0 / T;
    return ((((e[5] * u + e[4]) * u + e[3]) * u + e[2]) * u + e[1]) * u;
  }
};

EnergyLaurent energyLaurent(const KinoState& x0, const KinoState& x1, BoundaryVariant variant) {
  const Eigen::Vector3d d = x0.p - x1.p;
  const Eigen::Vector3d &v0 = x0.v, &v1 = x1.v, &a0 = x0.a, &a1 = x1.a;
  EnergyLaurent L;
  switch (variant) {
    case BoundaryVariant::kFullyConstrained: {
      const double t9 = d.squaredNorm();
      const double t8 = d.dot(v0 + v1);
      const double t7 = 8.0 * (v0.squaredNorm() + v1.squaredNorm()) + 14.0 * v0.dot(v1) + 5.0 * d.dot(a0 - a1);
      const double t4 = 3.0 * (v0.dot(a0) - v1.dot(a1)) + 2.0 * (a0.dot(v1) - v0.dot(a1));
      const double t2 = 3.0 * (a0.squaredNorm() + a1.squaredNorm()) - 2.0 * a0.dot(a1);
      L.e[5] = 720.0 * t9;
      L.e[4] = 720.0 * t8;
      L.e[3] = 24.0 * t7;
      L.e[2] = 24.0 * t4;
      L.e[1] = 3.0 * t2;
      break;
    }
    case BoundaryVariant::kEndAccelerationFree:
      L.e[5] = 320.0 * d.squaredNorm();
      L.e[4] = 80.0 * d.dot(5.0 * v0 + 3.0 * v1);
      L.e[3] = 16.0 * (8.0 * v0.squaredNorm() + 3.0 * v1.squaredNorm() + 9.0 * v0.dot(v1) + 5.0 * a0.dot(d));
      L.e[2] = 8.0 * (7.0 * v0.dot(a0) + 3.0 * a0.dot(v1));
      L.e[1] = 8.0 * a0.squaredNorm();
      break;
    case BoundaryVariant::kStartAccelerationFree:
      L.e[5] = 320.0 * d.squaredNorm();
      L.e[4] = 80.0 * d.dot(3.0 * v0 + 5.0 * v1);
      L.e[3] = 16.0 * (8.0 * v1.squaredNorm() + 3.0 * v0.squaredNorm() + 9.0 * v0.dot(v1) - 5.0 * a1.dot(d));
      L.e[2] = -8.0 * (7.0 * v1.dot(a1) + 3.0 * a1.dot(v0));
      L.e[1] = 8.0 * a1.squaredNorm();
      break;
  }
  return L;
}

// T⁶ J'(T)/ρ with J = ρT + ½E: T⁶ - (1/2ρ) Σ k e_k T^(5-k)  (no T⁵ term).
core::Polynomial stationarity(const EnergyLaurent& L, double rho) {
  core::Polynomial p;
  const double kappa = 0.5 / rho;
  p.setCoefficient(6, 1.0);
  for (int k = 1; k <= 5; ++k) p.setCoefficient(5 - k, -k * L.e[k] * kappa);
  return p;
}

bool validInput(const KinoState& from, const KinoState& to, const SteerOptions& o) {
  return from.isFinite() && to.isFinite() && std::isfinite(o.rho) && o.rho > 0.0 && std::isfinite(o.max_duration_s) &&
         o.max_duration_s > 0.0;
}

// Start and goal coincide in every value the variant fixes: the zero-duration edge is optimal
// (J = 0), even when a loop back to a moving state would be a stationary point of J(T) > 0.
bool identicalStates(const KinoState& from, const KinoState& to, BoundaryVariant variant) {
  if (from.p != to.p || from.v != to.v) return false;
  return variant != BoundaryVariant::kFullyConstrained || from.a == to.a;
}

// Fast path for τ* (the common case): find a root r of the stationarity polynomial p by
// safeguarded Halley iteration inside its positive-root bounds, then prove it is the global minimiser of J
// on (0, T_max]. Because E >= 0, J(T) >= ρT, so no T > J(r)/ρ can beat r; on (0, J(r)/ρ] a
// Bernstein certificate (core::isOnlyRootIn) shows r is p's only root, and as p(0) < 0 < p(∞)
// J falls before r and rises after it. Returns false (undecided) to fall back on full isolation.
bool certifiedSingleMinimum(const core::Polynomial& p, const EnergyLaurent& L, double rho, double Tmax, double& T,
                            double& E) {
  if (!(L.e[5] > 0.0)) return false;  // p(0) = -5 e5 / (2ρ) < 0 is needed below
  const core::RootBounds bounds = core::positiveRootBounds(p);
  // p < 0 below its smallest positive root (bounds.lower) and > 0 above its largest (bounds.upper),
  // so those ends need no evaluation; T_max inside the bounds does.
  const double hi = std::min(Tmax, bounds.upper);
  if (hi < bounds.upper && !(p(hi) > 0.0)) return false;
  const double lo = (1.0 - 1e-9) * bounds.lower;
  if (!(lo < hi)) return false;
  const double r = core::rootInBracket(p, lo, hi, -1.0, 1.0);
  const double Er = L.at(r);
  // τ* > 0 with a finite energy; a root at 0 (bounds.lower underflowed) is left to full isolation.
  if (!(r > 0.0) || !std::isfinite(Er)) return false;
  const double horizon = std::min(Tmax, (r + 0.5 * Er / rho) * (1.0 + 1e-9));
  if (!(r < horizon) || !core::isOnlyRootIn(p, r, 0.0, horizon)) return false;
  T = r;
  E = Er;
  return true;
}

// τ* and J(τ*): the global minimiser of J over the stationary points in (0, T_max] and T_max.
SteerResult solveDuration(const KinoState& from, const KinoState& to, const SteerOptions& o) {
  SteerResult r;
  if (!validInput(from, to, o)) {
    r.status = SteerStatus::kInvalidInput;
    return r;
  }
  if (identicalStates(from, to, o.variant)) {
    r.status = SteerStatus::kIdenticalStates;
    return r;
  }
  const EnergyLaurent L = energyLaurent(from, to, o.variant);
  if (L.isZero()) {  // differences so small that every energy term underflows
    r.status = SteerStatus::kIdenticalStates;
    return r;
  }
  const double Tmax = o.max_duration_s;
  const core::Polynomial p = stationarity(L, o.rho);
  double sum = 0.0;  // any inf or NaN coefficient makes the sum non-finite
  for (int i = 0; i <= 6; ++i) sum += p.coefficient(i);
  if (!std::isfinite(sum) || !L.isFinite()) {  // |Δ|² or 1/ρ overflows: no meaningful optimum in double precision
    r.status = SteerStatus::kInvalidInput;
    return r;
  }
  double T = 0.0, E = 0.0;
  if (certifiedSingleMinimum(p, L, o.rho, Tmax, T, E)) {
    r.status = SteerStatus::kOk;
    r.duration = T;
    r.jerk_energy = E;
    r.cost = o.rho * T + 0.5 * E;
    return r;
  }
  const core::RootSet roots = core::realRootsInInterval(p, 0.0, Tmax);
  double bestT = 0.0, bestE = 0.0, bestJ = std::numeric_limits<double>::infinity();
  for (const double t : roots) {
    if (!(t > 0.0)) continue;  // τ* lies in (0, T_max]; p(0) = 0 when e5 underflows to 0
    const double e = L.at(t);
    const double J = o.rho * t + 0.5 * e;
    if (J < bestJ) {
      bestJ = J;
      bestT = t;
      bestE = e;
    }
  }
  const double Emax = L.at(Tmax);
  const double Jmax = o.rho * Tmax + 0.5 * Emax;
  if (!std::isfinite(bestJ) && !std::isfinite(Jmax)) {
    // J overflows at every candidate (e.g. T_max so short that E(T_max) ~ |Δ|²/T⁵ is inf).
    r.status = SteerStatus::kInvalidInput;
    return r;
  }
  if (!std::isfinite(bestJ) || Jmax < bestJ) {
    // J still decreases at T_max: the unconstrained optimum lies beyond it.
    r.status = SteerStatus::kNoRootInRange;
    r.duration = Tmax;
    r.cost = Jmax;
    r.jerk_energy = Emax;
    return r;
  }
  r.status = SteerStatus::kOk;
  r.duration = bestT;
  r.cost = bestJ;
  r.jerk_energy = bestE;
  return r;
}

void checkDuration(double T, const char* who) {
  if (!(T > 0.0) || !std::isfinite(T))
    throw std::invalid_argument(std::string(who) + ": the duration T must be finite and > 0");
}

}  // namespace

const char* toString(SteerStatus s) {
  switch (s) {
    case SteerStatus::kOk:
      return "ok";
    case SteerStatus::kIdenticalStates:
      return "identical states";
    case SteerStatus::kNoRootInRange:
      return "no optimal duration in (0, T_max]";
    case SteerStatus::kInvalidInput:
      return "invalid input (non-finite state, rho <= 0 or T_max <= 0, or values so large the cost overflows)";
  }
  return "unknown";
}

core::PolySegment minimumJerkSegment(const KinoState& x0, const KinoState& x1, double T, BoundaryVariant variant) {
  checkDuration(T, "minimumJerkSegment");
  core::PolySegment s;
  s.duration = T;
  const Eigen::Vector3d d = x0.p - x1.p;
  const Eigen::Vector3d &v0 = x0.v, &v1 = x1.v, &a0 = x0.a, &a1 = x1.a;
  // One division: the 1/T^k factors are powers of 1/T.
  const double T2 = T * T, u = 1.0 / T, u2 = u * u, u3 = u2 * u, u4 = u3 * u, u5 = u4 * u;
  s.coeffs.col(0) = x0.p;
  s.coeffs.col(1) = v0;
  switch (variant) {
    case BoundaryVariant::kFullyConstrained:  // docs/reference.md §1.2
      s.coeffs.col(2) = 0.5 * a0;
      s.coeffs.col(3) = -(20.0 * d + T * (12.0 * v0 + 8.0 * v1) + T2 * (3.0 * a0 - a1)) * (0.5 * u3);
      s.coeffs.col(4) = (30.0 * d + T * (16.0 * v0 + 14.0 * v1) + T2 * (3.0 * a0 - 2.0 * a1)) * (0.5 * u4);
      s.coeffs.col(5) = -(12.0 * d + 6.0 * T * (v0 + v1) + T2 * (a0 - a1)) * (0.5 * u5);
      break;
    case BoundaryVariant::kEndAccelerationFree:  // docs/reference.md §1.3, j(T) = 0
      s.coeffs.col(2) = 0.5 * a0;
      s.coeffs.col(3) = -(20.0 * d + T * (14.0 * v0 + 6.0 * v1) + 4.0 * T2 * a0) * (u3 / 3.0);
      s.coeffs.col(4) = (50.0 * d + T * (32.0 * v0 + 18.0 * v1) + 7.0 * T2 * a0) * (u4 / 6.0);
      s.coeffs.col(5) = -(8.0 * d + T * (5.0 * v0 + 3.0 * v1) + T2 * a0) * (u5 / 3.0);
      break;
    case BoundaryVariant::kStartAccelerationFree:  // docs/reference.md §1.4, j(0) = 0
      s.coeffs.col(2) = -(20.0 * d + T * (12.0 * v0 + 8.0 * v1) - T2 * a1) * (u2 / 6.0);
      s.coeffs.col(3).setZero();
      s.coeffs.col(4) = (10.0 * d + T * (4.0 * v0 + 6.0 * v1) - T2 * a1) * (0.5 * u4);
      s.coeffs.col(5) = -(8.0 * d + T * (3.0 * v0 + 5.0 * v1) - T2 * a1) * (u5 / 3.0);
      break;
  }
  return s;
}

double costForDuration(const KinoState& from, const KinoState& to, double T, double rho, BoundaryVariant variant) {
  checkDuration(T, "costForDuration");
  return rho * T + 0.5 * energyLaurent(from, to, variant).at(T);
}

core::Polynomial stationarityPolynomial(const KinoState& from, const KinoState& to, double rho,
                                        BoundaryVariant variant) {
  if (!(rho > 0.0) || !std::isfinite(rho))
    throw std::invalid_argument("stationarityPolynomial: rho must be finite and > 0");
  return stationarity(energyLaurent(from, to, variant), rho);
}

SteerResult steerCost(const KinoState& from, const KinoState& to, const SteerOptions& options) {
  return solveDuration(from, to, options);
}

SteerResult steer(const KinoState& from, const KinoState& to, const SteerOptions& options) {
  SteerResult r = solveDuration(from, to, options);
  if (r.status == SteerStatus::kOk || r.status == SteerStatus::kNoRootInRange) {
    r.segment = minimumJerkSegment(from, to, r.duration, options.variant);
  } else if (r.status == SteerStatus::kIdenticalStates) {
    // The zero-duration edge: the state itself (the free acceleration is the other end's).
    r.segment.duration = 0.0;
    r.segment.coeffs.col(0) = from.p;
    r.segment.coeffs.col(1) = from.v;
    r.segment.coeffs.col(2) = 0.5 * (options.variant == BoundaryVariant::kStartAccelerationFree ? to.a : from.a);
  }
  return r;
}

}  // namespace ompl_kino_ro::dynamics
