#pragma once
// The optimal-time two-point BVP steer of the triple integrator (paper §III-A, Eq. 1-3).
//
// Cost  J = ∫_0^T (ρ + ½|j(t)|²) dt = ρT + ½E(T),  E = min jerk energy at fixed T.
// For fixed T the minimiser is a quintic per axis; J(T) is a Laurent polynomial in T and the
// optimal duration τ* is a root of  T⁶ J'(T)/ρ = 0, a degree-6 polynomial with no T⁵ term
// (docs/reference.md §1.1-§1.4; coefficient 2880, not the authors' 2800).
// The paper's "cost/100" column equals J/ρ with ρ = 50 (= T + 0.01 E).
//
// Solving for τ*: J(T) >= ρT (E >= 0), so only T <= J(r)/ρ can beat a stationary point r. The
// common case is one Newton/Halley solve for a root r of the stationarity polynomial plus a
// Bernstein certificate that r is its only root on (0, min(T_max, J(r)/ρ)]
// (core::isOnlyRootIn); when the certificate is undecided, every real root in (0, T_max] is
// isolated and J is compared at each and at T_max. Either way τ* is the global minimiser.

#include "ompl_kino_ro/core/piecewise_trajectory.h"
#include "ompl_kino_ro/core/polynomial.h"
#include "ompl_kino_ro/dynamics/trajectory_cost.h"
#include "ompl_kino_ro/dynamics/triple_integrator.h"

namespace ompl_kino_ro::dynamics {

/// Which boundary values are fixed.
enum class BoundaryVariant {
  kFullyConstrained,       ///< p, v, a fixed at both ends (ACC_KNOWN)
  kEndAccelerationFree,    ///< end acceleration free; natural condition j(T) = 0 (ACC_UNKNOWN)
  kStartAccelerationFree,  ///< start acceleration free; natural condition j(0) = 0
};

enum class SteerStatus {
  kOk,
  /// start == goal in every value the variant fixes (p, v, and a unless it is free): zero
  /// duration, zero cost, no motion needed. steer() returns the zero-duration segment at the
  /// state. (A loop back to a moving state would be a stationary point of J but costs more.)
  kIdenticalStates,
  /// The minimum of J over (0, T_max] is at T_max (J still decreases there): the unconstrained
  /// optimum lies beyond T_max. duration = T_max, cost = J(T_max); steer() returns that segment.
  kNoRootInRange,
  /// A non-finite entry, ρ <= 0 or not finite, T_max <= 0 or not finite, or values so extreme
  /// that the cost overflows at every candidate duration (e.g. |Δp| > 1e150 m, or T_max = 1e-270 s).
  /// duration = cost = 0, no segment.
  kInvalidInput,
};

const char* toString(SteerStatus s);

struct SteerOptions {
  double rho = kDefaultRho;       ///< time weight ρ of J = ∫(ρ + ½|j|²)dt (1/s^?: cost units per s)
  double max_duration_s = 100.0;  ///< T_max: τ* is searched in (0, T_max]
  BoundaryVariant variant = BoundaryVariant::kFullyConstrained;
};

struct SteerResult {
  SteerStatus status = SteerStatus::kInvalidInput;
  double duration = 0.0;      ///< τ* (s)
  double cost = 0.0;          ///< J(τ*) = ρτ* + ½E(τ*)
  double jerk_energy = 0.0;   ///< E(τ*) = ∫|j|² (m²/s⁵)
  core::PolySegment segment;  ///< the optimal quintic (ascending coefficients)
  bool ok() const { return status == SteerStatus::kOk; }
};

/// The quintic that joins `from` and `to` in exactly T seconds with minimum jerk energy (for a
/// free-acceleration variant the free end gets the natural condition j = 0). Throws
/// std::invalid_argument unless T is finite and > 0. Non-finite states give a non-finite segment.
core::PolySegment minimumJerkSegment(const KinoState& from, const KinoState& to, double T, BoundaryVariant variant);

/// J(T) = ρT + ½E(T) for the minimum-jerk quintic of duration T (closed form). Throws
/// std::invalid_argument unless T is finite and > 0.
double costForDuration(const KinoState& from, const KinoState& to, double T, double rho, BoundaryVariant variant);

/// The stationarity polynomial T⁶ J'(T)/ρ (degree 6); its positive roots are τ* candidates.
/// Throws std::invalid_argument unless ρ is finite and > 0.
core::Polynomial stationarityPolynomial(const KinoState& from, const KinoState& to, double rho,
                                        BoundaryVariant variant);

/// Optimal duration and trajectory: τ* = global minimiser of J over (0, T_max].
SteerResult steer(const KinoState& from, const KinoState& to, const SteerOptions& options = {});

/// Only τ* and J(τ*) (no coefficients): for near-set filtering and cost-to-go bounds.
SteerResult steerCost(const KinoState& from, const KinoState& to, const SteerOptions& options = {});

}  // namespace ompl_kino_ro::dynamics
