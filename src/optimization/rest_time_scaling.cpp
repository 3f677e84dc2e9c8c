#include "optimization/rest_time_scaling.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "ompl_kino_ro/dynamics/derivative_limits.h"

namespace ompl_kino_ro::optimization {
namespace {

bool atRest(const core::PolySegment& s, double t) {
  return s.velocity(t).norm() <= kAtRestTolerance && s.acceleration(t).norm() <= kAtRestTolerance;
}

}  // namespace

bool timeScaleAtRest(core::PiecewiseTrajectory& t, const dynamics::DynamicLimits& limits) {
  if (t.empty()) return false;
  const core::PolySegment& first = t.segments().front();
  const core::PolySegment& last = t.segments().back();
  if (!atRest(first, 0.0) || !atRest(last, last.duration)) return false;
  const dynamics::SegmentMaxima m = dynamics::trajectoryMaxima(t);
  if (!std::isfinite(m.max_speed) || !std::isfinite(m.max_acc) || !std::isfinite(m.max_jerk)) return false;
  constexpr double kRelativeMargin = 1e-6;  // lands just inside the limits despite rounding
  const double factor =
      (1.0 + kRelativeMargin) * std::max({1.0, m.max_speed / limits.v_max, std::sqrt(m.max_acc / limits.a_max),
                                          std::cbrt(m.max_jerk / limits.j_max)});
  std::vector<core::PolySegment> scaled = t.segments();
  for (core::PolySegment& s : scaled) {
    double power = 1.0;  // factor^-i for coefficient i
    for (int i = 0; i <= 5; ++i) {
      s.coeffs.col(i) *= power;
      power /= factor;
    }
    s.duration *= factor;
  }
  core::PiecewiseTrajectory result(std::move(scaled));
  if (!dynamics::withinLimits(result, limits)) return false;
  t = std::move(result);
  return true;
}

}  // namespace ompl_kino_ro::optimization
