#include "ompl_kino_ro/sim/reference_generator.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace ompl_kino_ro::sim {

double wrapAngle(double a) {
  constexpr double kPi = 3.14159265358979323846;
  if (a > -kPi && a <= kPi) return a;  // already wrapped: returned exactly
  a = std::fmod(a + kPi, 2.0 * kPi);
  if (a <= 0.0) a += 2.0 * kPi;
  return a - kPi;
}

FlatReference sampleTrajectory(const core::PiecewiseTrajectory& traj, double t) {
  FlatReference r;
  const double T = traj.duration();
  if (t >= T) {
    r.position = traj.position(T);  // HOVER at the end; v, a, j, s stay 0
    return r;
  }
  const auto [i, local_t] = traj.locate(std::max(t, 0.0));
  const core::PolySegment& seg = traj.segments()[i];
  r.position = seg.position(local_t);
  r.velocity = seg.velocity(local_t);
  r.acceleration = seg.acceleration(local_t);
  r.jerk = seg.jerk(local_t);
  r.snap = seg.snap(local_t);
  return r;
}

ReferenceGenerator::ReferenceGenerator(const core::PiecewiseTrajectory& traj, const YawOptions& options)
    : traj_(traj), options_(options) {
  switch (options_.mode) {
    case YawMode::kFixed:
      initial_yaw_ = options_.fixed_yaw_rad;
      break;
    case YawMode::kProfile:
      if (options_.profile.empty()) throw std::invalid_argument("YawOptions: mode kProfile needs a yaw profile");
      initial_yaw_ = options_.profile.at(0.0).yaw_rad;
      break;
    case YawMode::kLookAhead:
      initial_yaw_ = lookAheadHeading(0.0, 0.0);
      break;
  }
  initial_yaw_ = wrapAngle(initial_yaw_);
  yaw_ = initial_yaw_;
}

double ReferenceGenerator::lookAheadHeading(double t, double fallback) const {
  // The authors' Δ = min(1/|v|, remaining − 0.02 s), here also <= max_lookahead; ψ* = atan2 of p(t + Δ) − p(t).
  const double remaining = traj_.duration() - t - options_.end_margin_s;
  const double speed = traj_.velocity(std::max(t, 0.0)).norm();
  const double dt = std::min(
      {speed > 0.0 ? 1.0 / speed : std::numeric_limits<double>::infinity(), remaining, options_.max_lookahead_s});
  if (!(dt > 0.0)) return fallback;
  const Eigen::Vector3d d = traj_.position(t + dt) - traj_.position(t);
  if (d.head<2>().norm() < options_.min_heading_distance_m) return fallback;
  return std::atan2(d.y(), d.x());
}

FlatReference ReferenceGenerator::next(double t, double dt) {
  FlatReference r = sampleTrajectory(traj_, t);
  switch (options_.mode) {
    case YawMode::kLookAhead: {
      // Turn toward ψ* at the largest rate from which the yaw can still stop at ψ* under the
      // acceleration limit (sqrt(2 α |e|)), capped by the rate limit and, near ψ*, by the linear
      // settling rate; the rate itself moves toward that by at most α·dt per step, and that change
      // over dt is the step's ψ̈.
      const double error = wrapAngle(lookAheadHeading(t, yaw_) - yaw_);
      const double alpha = options_.max_acc_radps2;
      const double magnitude = std::min({options_.max_rate_radps, std::sqrt(2.0 * alpha * std::abs(error)),
                                         options_.heading_gain_per_s * std::abs(error)});
      const double wanted = std::copysign(magnitude, error);
      const double rate_change = std::clamp(wanted - yaw_rate_, -alpha * dt, alpha * dt);
      yaw_rate_ += rate_change;
      yaw_ = wrapAngle(yaw_ + yaw_rate_ * dt);
      r.yaw_rate_radps = yaw_rate_;
      r.yaw_acceleration_radps2 = dt > 0.0 ? rate_change / dt : 0.0;
      break;
    }
    case YawMode::kFixed:
      yaw_ = options_.fixed_yaw_rad;
      break;
    case YawMode::kProfile: {
      const YawSample y = options_.profile.at(t);
      yaw_ = wrapAngle(y.yaw_rad);
      r.yaw_rate_radps = y.rate_radps;
      r.yaw_acceleration_radps2 = y.acceleration_radps2;
      break;
    }
  }
  r.yaw_rad = yaw_;
  return r;
}

}  // namespace ompl_kino_ro::sim
