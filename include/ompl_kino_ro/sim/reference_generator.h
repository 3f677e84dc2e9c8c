#pragma once
// Turns a planned trajectory into the controller's reference at each attitude-loop step: p, v, a, j,
// s from the polynomial, and the yaw, the fourth flat output: by default a heading that looks ahead
// along the path with rate and acceleration limits (as the authors' trajectory server does, with the
// rate limit only), or a fixed yaw, or a given yaw profile.
// Units: s, m, m/s, m/s², m/s³, m/s⁴, rad, rad/s, rad/s². Frame: world.

#include "ompl_kino_ro/core/piecewise_trajectory.h"
#include "ompl_kino_ro/sim/se3_controller.h"
#include "ompl_kino_ro/sim/yaw_profile.h"

namespace ompl_kino_ro::sim {

enum class YawMode {
  kLookAhead,  ///< face the direction of travel, rate- and acceleration-limited (the default)
  kFixed,      ///< hold YawOptions::fixed_yaw_rad
  kProfile,    ///< follow YawOptions::profile (ψ, ψ̇, ψ̈ from its polynomials; no limits applied)
};

struct YawOptions {
  YawMode mode = YawMode::kLookAhead;
  double fixed_yaw_rad = 0.0;
  YawProfile profile;  ///< kProfile: must not be empty
  /// Rate limit (rad/s). The authors' 0.02 rad per update at 200 Hz is 4 rad/s.
  double max_rate_radps = 4.0;
  /// Acceleration limit (rad/s²); the authors have none. Their rate-limited yaw can step its rate by
  /// 4 rad/s within one update, which asks for a yaw moment (k_Ω·4 ≈ 0.4 N·m) about three times
  /// what the motors can give near hover (≈ 0.13 N·m, i.e. ≈ 25 rad/s² on J_z), so the mixer clamps
  /// and roll/pitch tracking suffers. With this limit the yaw (and its rate, which the flatness
  /// feed-forward uses) is smooth; the yaw brakes so as to stop at the heading, not overshoot.
  double max_acc_radps2 = 8.0;
  /// Near the heading the yaw rate is this gain times the heading error (1/s), below the braking
  /// curve sqrt(2 α |e|): the yaw then settles smoothly instead of switching its acceleration between
  /// ±α at every step, which matters because the angular-acceleration feed-forward flies ψ̈.
  double heading_gain_per_s = 4.0;
  /// Longest look-ahead (s). The authors' Δ = 1/|v| is unbounded at rest, where it looks at the
  /// trajectory's end point; capping it gives the heading of the first metre or so instead.
  double max_lookahead_s = 1.0;
  /// The look-ahead ends this long before the trajectory does (s), and the point looked at must
  /// be at least min_heading_distance_m away horizontally, else the yaw is held.
  double end_margin_s = 0.02;
  double min_heading_distance_m = 1e-3;
};

/// p, v, a, j, s of the trajectory at time t (s), with t clamped to [0, duration]; after the end
/// the reference holds the final position at rest (v = a = j = s = 0: the authors' HOVER switch).
FlatReference sampleTrajectory(const core::PiecewiseTrajectory& traj, double t_s);

/// The stateful part: the yaw, which is rate-limited and so depends on its previous value.
class ReferenceGenerator {
 public:
  /// `traj` must outlive the generator. Sets the initial yaw to the look-ahead heading at t = 0
  /// (kLookAhead; 0 if it is undefined), the fixed yaw or the profile's start, so the flight starts
  /// without a turn. Throws std::invalid_argument for kProfile with an empty profile.
  ReferenceGenerator(const core::PiecewiseTrajectory& traj, const YawOptions& options);

  /// The reference at t (s): p, v, a, j, s from sampleTrajectory() and the yaw (wrapped to (−π, π]).
  /// kLookAhead turns toward the look-ahead heading ψ* = atan2(p(t + Δ) − p(t)), Δ = min(1/|v(t)|,
  /// T − t − end_margin, max_lookahead): the wanted rate is sign(e)·min(max_rate, sqrt(2 α |e|),
  /// heading_gain |e|) for the heading error e, and the rate moves toward it by at most α dt_s per
  /// step (so |ψ̇| <= max_rate, |ψ̈| <= α); ψ̈ is the rate change of this step over dt_s. Call with
  /// increasing t, every dt_s.
  FlatReference next(double t_s, double dt_s);

  double initialYaw() const { return initial_yaw_; }

 private:
  /// The look-ahead heading at t, or `fallback` where it is undefined.
  double lookAheadHeading(double t_s, double fallback) const;

  const core::PiecewiseTrajectory& traj_;
  YawOptions options_;
  double initial_yaw_ = 0.0;
  double yaw_ = 0.0;
  double yaw_rate_ = 0.0;
};

/// a − b wrapped to (−π, π].
double wrapAngle(double a_minus_b);

}  // namespace ompl_kino_ro::sim
