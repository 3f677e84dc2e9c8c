#include "ompl_kino_ro/sim/reference_generator.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ompl_kino_ro::sim {

double wrapAngle(double a) {
  constexpr double kPi = 3.14159265358979323846;
  a = std::fmod(a + kPi, 2.0 * kPi);
  if (a <= 0.0) a += 2.0 * kPi;
  return a - kPi;
}

FlatReference sampleTrajectory(const core::PiecewiseTrajectory& traj, double t) {
  FlatReference r;
  const double T = traj.duration();
  if (t >= T) {
    r.position = traj.position(T);  // hover at the end (docs/reference.md §12.4); v, a, j stay 0
    return r;
  }
  t = std::max(t, 0.0);
  r.position = traj.position(t);
  r.velocity = traj.velocity(t);
  r.acceleration = traj.acceleration(t);
  r.jerk = traj.jerk(t);
  return r;
}

ReferenceGenerator::ReferenceGenerator(const core::PiecewiseTrajectory& traj, const YawOptions& options)
    : traj_(traj), options_(options) {
  initial_yaw_ = options_.mode == YawMode::kFixed ? options_.fixed_yaw_rad : lookAheadHeading(0.0, 0.0);
  yaw_ = initial_yaw_;
}

double ReferenceGenerator::lookAheadHeading(double t, double fallback) const {
  // docs/reference.md §12.4: Δ = min(1/|v|, remaining − 0.02 s), here also <= max_lookahead;
  // ψ* = atan2 of p(t + Δ) − p(t).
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
  if (options_.mode == YawMode::kLookAhead) {
    // Turn toward ψ* at the largest rate from which the yaw can still stop at ψ* under the
    // acceleration limit (sqrt(2 α |e|)), capped by the rate limit (§12.4); the rate itself moves
    // toward that by at most α·dt per update.
    const double error = wrapAngle(lookAheadHeading(t, yaw_) - yaw_);
    const double alpha = options_.max_acc_radps2;
    const double wanted =
        std::copysign(std::min(options_.max_rate_radps, std::sqrt(2.0 * alpha * std::abs(error))), error);
    yaw_rate_ += std::clamp(wanted - yaw_rate_, -alpha * dt, alpha * dt);
    yaw_ = wrapAngle(yaw_ + yaw_rate_ * dt);
    r.yaw_rate_radps = yaw_rate_;
  } else {
    yaw_ = options_.fixed_yaw_rad;
  }
  r.yaw_rad = yaw_;
  return r;
}

}  // namespace ompl_kino_ro::sim
