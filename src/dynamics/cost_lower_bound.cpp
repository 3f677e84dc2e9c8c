#include "ompl_kino_ro/dynamics/cost_lower_bound.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "ompl_kino_ro/core/real_roots.h"
#include "ompl_kino_ro/dynamics/bvp_steer.h"

namespace ompl_kino_ro::dynamics {

double minimumTime1D(double d, double s0, double s1, double V, double A) {
  if (!(V > 0.0 && A > 0.0) || !std::isfinite(V) || !std::isfinite(A) || !std::isfinite(d) || !std::isfinite(s0) ||
      !std::isfinite(s1))
    throw std::invalid_argument("minimumTime1D: needs finite inputs and v_max, a_max > 0");
  s0 = std::clamp(s0, -V, V);
  s1 = std::clamp(s1, -V, V);
  // A ramp at ±A from s0 to v and another from v to s1 covers (s0² + s1² - 2v²)/(2A) with a trough
  // v <= min(s0, s1), or (2v² - s0² - s1²)/(2A) with a peak v >= max(s0, s1) (signed distances).
  // The direct ramp (peak = max, trough = min) covers the same distance in both forms; beyond it
  // the optimum accelerates first (peak), short of it it brakes first (trough), and the peak or
  // trough is capped at ±V with a cruise in between.
  const double hi = std::max(s0, s1);
  const double direct = (2.0 * hi * hi - s0 * s0 - s1 * s1) / (2.0 * A);
  if (d >= direct) {
    const double peak = std::sqrt(std::max(0.0, (2.0 * A * d + s0 * s0 + s1 * s1) / 2.0));
    if (peak <= V) return (2.0 * peak - s0 - s1) / A;
    const double ramps = (2.0 * V * V - s0 * s0 - s1 * s1) / (2.0 * A);
    return (2.0 * V - s0 - s1) / A + (d - ramps) / V;
  }
  const double trough = -std::sqrt(std::max(0.0, (s0 * s0 + s1 * s1 - 2.0 * A * d) / 2.0));
  if (trough >= -V) return (s0 + s1 - 2.0 * trough) / A;
  const double ramps = (s0 * s0 + s1 * s1 - 2.0 * V * V) / (2.0 * A);
  return (s0 + s1 + 2.0 * V) / A + (ramps - d) / V;
}

double minimumDurationLowerBound(const KinoState& from, const KinoState& to, const DynamicLimits& limits) {
  const Eigen::Vector3d dp = to.p - from.p;
  const double dv_time = (to.v - from.v).norm() / limits.a_max;
  const double distance = dp.norm();
  if (!(distance > 0.0)) return dv_time;
  const Eigen::Vector3d u = dp / distance;
  return std::max(dv_time, minimumTime1D(distance, from.v.dot(u), to.v.dot(u), limits.v_max, limits.a_max));
}

double costLowerBound(const KinoState& from, const KinoState& to, double rho, const DynamicLimits& limits,
                      double max_duration_s) {
  if (!from.isFinite() || !to.isFinite()) throw std::invalid_argument("costLowerBound: non-finite state");
  if (!limits.isValid()) throw std::invalid_argument("costLowerBound: invalid limits");
  return costLowerBoundForDuration(from, to, rho, minimumDurationLowerBound(from, to, limits), max_duration_s);
}

double costLowerBoundForDuration(const KinoState& from, const KinoState& to, double rho, double t_lb,
                                 double max_duration_s) {
  if (!from.isFinite() || !to.isFinite()) throw std::invalid_argument("costLowerBound: non-finite state");
  if (!(rho > 0.0) || !std::isfinite(rho)) throw std::invalid_argument("costLowerBound: rho must be finite and > 0");
  if (!(t_lb >= 0.0) || !std::isfinite(t_lb))
    throw std::invalid_argument("costLowerBound: the duration bound must be finite and >= 0");
  SteerOptions so;
  so.rho = rho;
  so.max_duration_s = max_duration_s;
  const SteerResult r = steerCost(from, to, so);
  if (r.status == SteerStatus::kIdenticalStates) return 0.0;
  // Any trajectory longer than T_max costs more than ρ T_max (E >= 0).
  const double tail = rho * std::max(max_duration_s, t_lb);
  if (r.status == SteerStatus::kInvalidInput) return rho * t_lb;
  if (r.status == SteerStatus::kNoRootInRange) return std::min(r.cost, tail);
  if (r.duration >= t_lb) return std::min(r.cost, tail);
  if (t_lb >= max_duration_s) return tail;
  // τ* < T_lb: the minimum of J on [T_lb, T_max] is at T_lb or at a stationary point inside.
  double best = costForDuration(from, to, t_lb, rho, BoundaryVariant::kFullyConstrained);
  const core::Polynomial p = stationarityPolynomial(from, to, rho, BoundaryVariant::kFullyConstrained);
  for (const double t : core::realRootsInInterval(p, t_lb, max_duration_s))
    best = std::min(best, costForDuration(from, to, t, rho, BoundaryVariant::kFullyConstrained));
  return std::min(best, tail);
}

}  // namespace ompl_kino_ro::dynamics
