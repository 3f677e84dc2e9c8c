#pragma once
// The independent test oracle: does a trajectory solve the problem? One call,
//
//   oracle::Report r = oracle::check(scene_json_path, trajectory, limits, start, goal);
//
// judges a piecewise-quintic trajectory (ascending coefficients per axis, as in result.json)
// against the scene file and the problem's limits. It shares no code with the library: the scene
// is parsed from the file (oracle_scene.h), maxima and extrema come from our own certified
// maximisation (oracle_polynomial.h), and collision is decided by our own closed-form distances.
//
//  - finite: non-empty, finite numbers, positive durations;
//  - continuous: p, v, a agree to 1e-6 at the joints; starts at `start`, ends at `goal` (1e-6);
//  - within limits: certified max |v|, |a|, |j| per segment <= limit (1 + 1e-9);
//  - in bounds: certified max / min of each coordinate within the bounds (1e-9 m slack);
//  - collision free, exact by a Lipschitz certificate: at a sample with robot clearance c (sphere
//    vs primitives), the centre moves at most V δ in time δ (V the certified max speed of the
//    segment), so the clearance stays >= c - V δ; the next sample is at most min(c - ε/2, 1 cm)/V
//    later. A sample with c < ε = 1e-9 m is a contact. Accepted: clearance >= ε/2 everywhere.
#include <nlohmann/json.hpp>

#include <array>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "oracle_polynomial.h"
#include "oracle_scene.h"

namespace oracle {

/// One segment: duration (s) and coefficients[axis][power] of local time t in [0, duration].
struct Segment {
  double duration = 0.0;
  std::array<std::array<double, 6>, 3> coefficients{};
};
using Trajectory = std::vector<Segment>;

struct Limits {
  double v_max = 0.0, a_max = 0.0, j_max = 0.0;  ///< m/s, m/s^2, m/s^3
};

struct State {
  Vec3 p{}, v{}, a{};
};

struct Report {
  bool valid = false;
  bool finite = false, continuous = false, starts_at_start = false, ends_at_goal = false;
  bool within_limits = false, in_bounds = false, collision_free = false;
  double max_speed = 0.0, max_acc = 0.0, max_jerk = 0.0;
  double min_clearance_m = std::numeric_limits<double>::infinity();  ///< smallest sampled
  double first_contact_s = -1.0;                                     ///< global time, -1 if none
  std::size_t distance_evaluations = 0;
  std::string message;  ///< every failure, "; "-separated
};

constexpr double kJointTolerance = 1e-6;    // m, m/s, m/s^2
constexpr double kLimitTolerance = 1e-9;    // relative
constexpr double kBoundsTolerance = 1e-9;   // m
constexpr double kContactTolerance = 1e-9;  // m
constexpr double kMaxSampleArcM = 0.01;     // m between samples at most

/// Axis polynomial, derivative `order`.
inline Poly axisPoly(const Segment& s, int axis, int order = 0) {
  Poly p(s.coefficients[static_cast<std::size_t>(axis)].begin(), s.coefficients[static_cast<std::size_t>(axis)].end());
  for (int k = 0; k < order; ++k) p = derivative(p);
  return p;
}

inline Vec3 evaluateAt(const Segment& s, int order, double t) {
  return {evaluate(axisPoly(s, 0, order), t), evaluate(axisPoly(s, 1, order), t), evaluate(axisPoly(s, 2, order), t)};
}

/// Certified max over the segment of |d^order p / dt^order|.
inline double maxDerivativeNorm(const Segment& s, int order) {
  Poly squared;
  for (int k = 0; k < 3; ++k) {
    const Poly q = axisPoly(s, k, order);
    squared = add(squared, multiply(q, q));
  }
  return std::sqrt(std::max(0.0, certifiedMax(squared, 0.0, s.duration)));
}

/// The "trajectory" object of result.json: {"segments": [{"duration", "coefficients"}]}.
inline Trajectory trajectoryFromJson(const nlohmann::json& j) {
  Trajectory t;
  for (const auto& js : j.at("segments")) {
    Segment s;
    s.duration = js.at("duration").get<double>();
    const auto& c = js.at("coefficients");
    for (std::size_t k = 0; k < 3; ++k)
      for (std::size_t i = 0; i < 6; ++i) s.coefficients[k][i] = c.at(k).at(i).get<double>();
    t.push_back(s);
  }
  return t;
}

namespace detail {

inline bool near(const Vec3& a, const Vec3& b) { return norm(minus(a, b)) <= kJointTolerance; }

inline bool sameState(const Segment& s, double t, const State& x) {
  return near(evaluateAt(s, 0, t), x.p) && near(evaluateAt(s, 1, t), x.v) && near(evaluateAt(s, 2, t), x.a);
}

// Marches one segment with the Lipschitz certificate; returns the local contact time or -1.
inline double firstContact(const Scene& scene, const Segment& s, double speed_bound, Report& r) {
  const double V = std::max(speed_bound, 1e-12);
  double t = 0.0;
  for (;;) {
    const double c = robotClearance(scene, evaluateAt(s, 0, t));
    ++r.distance_evaluations;
    r.min_clearance_m = std::min(r.min_clearance_m, c);
    if (!(c >= kContactTolerance)) return t;
    if (t >= s.duration) return -1.0;
    t = std::min(s.duration, t + std::min(c - 0.5 * kContactTolerance, kMaxSampleArcM) / V);
  }
}

}  // namespace detail

inline Report check(const Scene& scene, const Trajectory& traj, const Limits& limits, const State& start,
                    const State& goal) {
  Report r;
  std::ostringstream why;
  auto fail = [&why](const std::string& what) { why << (why.tellp() > 0 ? "; " : "") << what; };
  r.finite = !traj.empty();
  for (const Segment& s : traj) {
    bool ok = std::isfinite(s.duration) && s.duration > 0.0;
    for (const auto& axis : s.coefficients)
      for (const double c : axis) ok = ok && std::isfinite(c);
    r.finite = r.finite && ok;
  }
  if (!r.finite) {
    r.message = traj.empty() ? "empty trajectory" : "non-finite number or non-positive duration";
    return r;
  }
  r.continuous = true;
  for (std::size_t i = 0; i + 1 < traj.size(); ++i) {
    const Segment &a = traj[i], &b = traj[i + 1];
    State joint{evaluateAt(b, 0, 0.0), evaluateAt(b, 1, 0.0), evaluateAt(b, 2, 0.0)};
    if (!detail::sameState(a, a.duration, joint)) {
      r.continuous = false;
      fail("discontinuous at joint " + std::to_string(i));
    }
  }
  r.starts_at_start = detail::sameState(traj.front(), 0.0, start);
  r.ends_at_goal = detail::sameState(traj.back(), traj.back().duration, goal);
  if (!r.starts_at_start) fail("does not start at the start state");
  if (!r.ends_at_goal) fail("does not end at the goal state");

  r.in_bounds = true;
  for (const Segment& s : traj) {
    r.max_speed = std::max(r.max_speed, maxDerivativeNorm(s, 1));
    r.max_acc = std::max(r.max_acc, maxDerivativeNorm(s, 2));
    r.max_jerk = std::max(r.max_jerk, maxDerivativeNorm(s, 3));
    for (int k = 0; k < 3; ++k) {
      const Poly p = axisPoly(s, k);
      Poly negated = p;
      for (double& c : negated) c = -c;
      const double hi = certifiedMax(p, 0.0, s.duration), lo = -certifiedMax(negated, 0.0, s.duration);
      r.in_bounds = r.in_bounds && hi <= scene.bounds_max[static_cast<std::size_t>(k)] + kBoundsTolerance &&
                    lo >= scene.bounds_min[static_cast<std::size_t>(k)] - kBoundsTolerance;
    }
  }
  const double slack = 1.0 + kLimitTolerance;
  r.within_limits =
      r.max_speed <= limits.v_max * slack && r.max_acc <= limits.a_max * slack && r.max_jerk <= limits.j_max * slack;
  if (!r.within_limits) {
    std::ostringstream m;
    m << "over a limit: max |v| " << r.max_speed << " (limit " << limits.v_max << "), |a| " << r.max_acc << " ("
      << limits.a_max << "), |j| " << r.max_jerk << " (" << limits.j_max << ")";
    fail(m.str());
  }
  if (!r.in_bounds) fail("leaves the bounds");

  r.collision_free = true;
  double t0 = 0.0;
  for (const Segment& s : traj) {
    const double hit = detail::firstContact(scene, s, maxDerivativeNorm(s, 1), r);
    if (hit >= 0.0) {
      r.collision_free = false;
      r.first_contact_s = t0 + hit;
      std::ostringstream m;
      m << "collision (clearance below " << kContactTolerance << " m) at t = " << r.first_contact_s << " s";
      fail(m.str());
      break;
    }
    t0 += s.duration;
  }
  r.valid = r.continuous && r.starts_at_start && r.ends_at_goal && r.within_limits && r.in_bounds && r.collision_free;
  r.message = why.str();
  return r;
}

/// The single call: the scene from its JSON file.
inline Report check(const std::string& scene_json_path, const Trajectory& traj, const Limits& limits,
                    const State& start, const State& goal) {
  return check(loadScene(scene_json_path), traj, limits, start, goal);
}

}  // namespace oracle
