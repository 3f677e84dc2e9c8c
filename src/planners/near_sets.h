#pragma once
// Internal: what the kinodynamic sampling planners' cost-bounded neighbourhoods share. A state b is
// a near neighbour of a (forward) when the optimal steer a -> b costs J* <= ρR; the candidates are
// the indexed states within v_max·R of a (PositionIndex), pruned by the lower bound below, and only
// the max_near_candidates with the smallest bound get a steer call.

#include <algorithm>
#include <cstddef>
#include <vector>

#include "ompl_kino_ro/dynamics/triple_integrator.h"

namespace ompl_kino_ro::planners {

/// A lower bound on J of every edge a -> b within `limits`: a feasible edge lasts at least T_lb,
/// since |Δp| <= v_max T and |Δv| <= a_max T, and J >= ρT.
inline double edgeCostLowerBound(const dynamics::KinoState& a, const dynamics::KinoState& b,
                                 const dynamics::DynamicLimits& limits, double rho) {
  const double t = std::max((b.p - a.p).norm() / limits.v_max, (b.v - a.v).norm() / limits.a_max);
  return rho * t;
}

/// Keeps the `k` elements of `items` that are smallest under `less` (in no particular order).
template <class T, class Less>
void keepSmallest(std::vector<T>& items, std::size_t k, Less less) {
  if (items.size() <= k) return;
  std::nth_element(items.begin(), items.begin() + static_cast<std::ptrdiff_t>(k), items.end(), less);
  items.resize(k);
}

}  // namespace ompl_kino_ro::planners
