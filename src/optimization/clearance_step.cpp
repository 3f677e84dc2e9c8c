#include "optimization/clearance_step.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>
#include <vector>

#include "ompl_kino_ro/dynamics/derivative_limits.h"
#include "ompl_kino_ro/dynamics/trajectory_cost.h"
#include "optimization/attracting_points.h"
#include "optimization/solve_loop.h"

namespace ompl_kino_ro::optimization {

namespace {

// The ascent's step lengths (m): the first step is at most kMaxStepM, a step is halved when it does
// not raise the clearance, and the ascent ends below kMinStepM (its resolution).
constexpr double kMaxStepM = 0.05;
constexpr double kMinStepM = 1e-3;
constexpr int kMaxAscentSteps = 60;
// A blended shift that would bring its sample closer to an obstacle is halved at most this often,
// then dropped (the sample held in place).
constexpr int kMaxShiftHalvings = 4;
// A gradient whose part normal to the tangent is shorter than this has no sideways direction.
constexpr double kMinNormalGradient = 1e-3;
// Speeds (m/s) below this give no tangent (the trajectory is at rest there).
constexpr double kMinTangentSpeedMps = 1e-6;
constexpr double kPi = 3.14159265358979323846;
// The shifted places keep this distance (m) from the scene's bounds faces (the robot's centre must
// stay inside them, and World::clearance does not see them): a shift never asks to go closer.
constexpr double kBoundsInsetM = 0.02;
// An iterate is taken only when it shortens the total shortfall by more than this (m).
constexpr double kMinGainM = 1e-4;
// The step gives up when a round would ask for less than this fraction of the shift.
constexpr double kMinShiftFraction = 0.1;
// Resolution (m) of the least clearance the acceptance test compares (TrajectoryChecker::
// minClearance is at most this above the true minimum): the step's promise holds to it.
constexpr double kAcceptResolutionM = 1e-4;

struct ShortSample {
  int index = 0;  ///< sample index (time = index · sample_dt_s, clipped to the duration)
  Eigen::Vector3d shift = Eigen::Vector3d::Zero();  ///< target position - trajectory position (m)
  double shortfall_m = 0.0;                         ///< target clearance - clearance there
  double clearance_m = 0.0;                         ///< clearance there
};

struct ClearanceProfile {
  int samples = 0;  ///< sample indices 0..samples-1
  std::vector<ShortSample> short_samples;
  double worst_shortfall_m = 0.0;
  double total_shortfall_m = 0.0;  ///< sum over the short samples
  double min_clearance_m = 0.0;    ///< least sample clearance (target_margin_m if all have it)
  double min_local_target_m = 0.0;
};

/// An iterate is better when its least clearance (the fine checker's, continuous) is not below the
/// step's input's and either rises by at least the ascent's resolution (the worst place first, even
/// if the total shortfall grows a little elsewhere), or does not drop by more than that while the
/// total shortfall shrinks.
bool better(const ClearanceProfile& a, double a_min_clearance_m, const ClearanceProfile& b, double b_min_clearance_m,
            double input_min_clearance_m) {
  if (a_min_clearance_m < input_min_clearance_m) return false;
  if (a_min_clearance_m >= b_min_clearance_m + kMinStepM) return true;
  return a.total_shortfall_m < b.total_shortfall_m - kMinGainM && a_min_clearance_m >= b_min_clearance_m - kMinStepM;
}

/// q clamped into the bounds shrunk by kBoundsInsetM.
Eigen::Vector3d insideInset(const collision::Bounds& b, const Eigen::Vector3d& q) {
  return q.cwiseMax(b.min + Eigen::Vector3d::Constant(kBoundsInsetM))
      .cwiseMin(b.max - Eigen::Vector3d::Constant(kBoundsInsetM));
}

double sampleTime(int index, double dt_s, double duration_s) { return std::min(duration_s, index * dt_s); }

ClearanceProfile profileOf(const core::PiecewiseTrajectory& traj, const collision::World& world,
                           const ClearanceOptions& o) {
  ClearanceProfile prof;
  prof.min_local_target_m = o.target_margin_m;
  prof.min_clearance_m = o.target_margin_m;
  const double T = traj.duration();
  prof.samples = std::max(1, static_cast<int>(std::ceil(T / o.sample_dt_s))) + 1;
  for (int i = 0; i < prof.samples; ++i) {
    const double t = sampleTime(i, o.sample_dt_s, T);
    const Eigen::Vector3d p = traj.position(t);
    if (world.clearanceLowerBound(p) >= o.target_margin_m) continue;  // one grid lookup in open space
    const double c = world.clearance(p);
    prof.min_clearance_m = std::min(prof.min_clearance_m, c);
    if (c >= o.target_margin_m - o.tolerance_m) continue;
    const Eigen::Vector3d v = traj.velocity(t);
    const double speed = v.norm();
    const Eigen::Vector3d tangent = speed > kMinTangentSpeedMps ? Eigen::Vector3d(v / speed) : Eigen::Vector3d::Zero();
    const ClearanceTarget target = localClearanceTarget(world, p, tangent, o.target_margin_m);
    prof.min_local_target_m = std::min(prof.min_local_target_m, target.clearance_m);
    const double shortfall = target.clearance_m - c;
    if (shortfall <= o.tolerance_m) continue;
    prof.worst_shortfall_m = std::max(prof.worst_shortfall_m, shortfall);
    prof.total_shortfall_m += shortfall;
    prof.short_samples.push_back({i, target.position - p, shortfall, c});
  }
  return prof;
}

/// One round's points on a QP whose reference is `traj`: the shift field δ(t) blends the short
/// samples' shifts δ_i with raised-cosine weights τ_i(t) of half-width taper_s and urgencies
/// u_i = tol / (c_i + tol) (c_i the sample's clearance, tol = tolerance_m),
/// δ(t) = min(1, Σ τ_i) Σ τ_i u_i δ_i / Σ τ_i u_i (the shift itself inside a run of short samples,
/// tapering to 0 beyond it; where the shifts of two nearby obstacles disagree, the closer one
/// decides, so that the least clearance rises first), faded in and out at the trajectory's ends, and one point per
/// sample at traj(t) + gain δ(t) over that sample's time step, δ(t) halved (at most kMaxShiftHalvings times, then
/// dropped) while traj(t) + δ(t) is closer to an obstacle than min(target, the clearance at traj(t)), and the point
/// kept 2 cm inside the bounds. With resemblance weight λr (to traj) and collision weight λc, gain = (λr + λc) / λc
/// puts the QP's pointwise equilibrium at traj + δ; the smoothness term keeps it a little short, which the next round
/// corrects.
int addShiftPoints(const core::PiecewiseTrajectory& traj, const ClearanceProfile& prof, const collision::World& world,
                   const ClearanceOptions& o, double fraction, SplineQP& qp) {
  const collision::Bounds& bounds = world.bounds();
  const double dt = o.sample_dt_s, T = traj.duration();
  const int reach = static_cast<int>(std::ceil(o.taper_s / dt));
  // weight: Σ τ_i (the coverage); urgent_weight: Σ τ_i u_i; shift: Σ τ_i u_i δ_i.
  std::vector<double> weight(static_cast<std::size_t>(prof.samples), 0.0), urgent_weight = weight;
  std::vector<Eigen::Vector3d> shift(static_cast<std::size_t>(prof.samples), Eigen::Vector3d::Zero());
  for (const ShortSample& s : prof.short_samples) {
    const double urgency = o.tolerance_m / (std::max(0.0, s.clearance_m) + o.tolerance_m);
    for (int j = std::max(0, s.index - reach); j <= std::min(prof.samples - 1, s.index + reach); ++j) {
      const double u = (j - s.index) * dt / o.taper_s;
      if (std::abs(u) >= 1.0) continue;
      const double taper = 0.5 * (1.0 + std::cos(kPi * u));
      const std::size_t k = static_cast<std::size_t>(j);
      weight[k] += taper;
      urgent_weight[k] += taper * urgency;
      shift[k] += taper * urgency * s.shift;
    }
  }
  const QPWeights& w = qp.weights();
  const double gain = (w.resemblance + w.collision) / w.collision;
  std::vector<AttractingPoint> tuples;
  int points = 0;
  for (int j = 0; j < prof.samples; ++j) {
    // The start and end states are fixed: the shift fades in and out over taper_s from each end, or
    // the QP would bend the first and last pieces sharply (over the jerk limit).
    const double t = sampleTime(j, dt, T), from_end = std::min(1.0, std::min(t, T - t) / o.taper_s);
    const double envelope = 0.5 * (1.0 - std::cos(kPi * from_end));
    const std::size_t k = static_cast<std::size_t>(j);
    const Eigen::Vector3d p = traj.position(t);
    Eigen::Vector3d delta = Eigen::Vector3d::Zero();
    if (weight[k] > 0.0) delta = fraction * envelope * std::min(1.0, weight[k]) / urgent_weight[k] * shift[k];
    // A sample moved by its neighbours' shift (a bump is 2 taper_s wide) must not end up closer to
    // an obstacle than it was or than the target: its shift is halved until it does not.
    if (weight[k] > 0.0 && delta.squaredNorm() > 0.0) {
      const double keep = std::min(o.target_margin_m, world.clearance(p)) - kMinStepM;
      for (int halvings = 0; world.clearance(p + delta) < keep; ++halvings) {
        if (halvings == kMaxShiftHalvings) {
          delta.setZero();  // held in place
          break;
        }
        delta *= 0.5;
      }
    }
    const Eigen::Vector3d shifted = p + gain * delta;
    // Kept inside the bounds: a part that runs along a face (where the QP's smoothing alone can
    // carry it out by a millimetre) is held at the inset too.
    const Eigen::Vector3d q = shifted + envelope * (insideInset(bounds, shifted) - shifted);
    if (!(weight[k] > 0.0) && q == p) continue;
    appendWindowOverPieces(q, t - 0.5 * dt, t + 0.5 * dt, qp.durations(), tuples);
    ++points;
  }
  for (const AttractingPoint& ap : tuples) qp.addAttractingPoint(ap);
  return points;
}

}  // namespace

void ClearanceOptions::validate() const {
  if (!(target_margin_m >= 0.0 && target_margin_m <= 10.0))
    throw std::invalid_argument("ClearanceOptions: target_margin_m must be in [0, 10] m");
  if (max_rounds < 1 || max_solves < 1 || max_solves_per_round < 1)
    throw std::invalid_argument("ClearanceOptions: max_rounds, max_solves and max_solves_per_round must be >= 1");
  for (const double v : {sample_dt_s, tolerance_m, taper_s, max_piece_s})
    if (!(v > 0.0) || !std::isfinite(v))
      throw std::invalid_argument(
          "ClearanceOptions: sample_dt_s, tolerance_m, taper_s and max_piece_s must be finite and > 0");
  if (!(enlarge_factor > 1.0) || !std::isfinite(enlarge_factor) || max_enlargements < 0)
    throw std::invalid_argument("ClearanceOptions: enlarge_factor must be finite and > 1, max_enlargements >= 0");
  if (!(max_cost_increase >= 0.0) || !std::isfinite(max_cost_increase))
    throw std::invalid_argument("ClearanceOptions: max_cost_increase must be finite and >= 0");
  weights.validate();
  if (!(weights.resemblance > 0.0) || !(weights.collision > 0.0))
    throw std::invalid_argument("ClearanceOptions: the resemblance and collision weights must be > 0");
}

ClearanceTarget localClearanceTarget(const collision::World& world, const Eigen::Vector3d& p,
                                     const Eigen::Vector3d& tangent, double target_m) {
  ClearanceTarget best;
  best.position = p;
  Eigen::Vector3d gradient;
  best.clearance_m = world.clearance(p, &gradient);
  double step = std::min(kMaxStepM, std::max(kMinStepM, target_m - best.clearance_m));
  for (int i = 0; i < kMaxAscentSteps && best.clearance_m < target_m && step >= kMinStepM; ++i) {
    Eigen::Vector3d d = gradient - gradient.dot(tangent) * tangent;
    const double len = d.norm();
    if (!(len > kMinNormalGradient)) break;
    d /= len;
    // Projected onto the bounds' inset box: along a face the ascent slides on it.
    const Eigen::Vector3d q = insideInset(world.bounds(), best.position + step * d);
    Eigen::Vector3d g;
    const double c = world.clearance(q, &g);
    if (c > best.clearance_m && (q - p).norm() <= 2.0 * target_m) {
      best.position = q;
      best.clearance_m = c;
      gradient = g;
      step = std::min(kMaxStepM, std::max(kMinStepM, target_m - c));
    } else {
      step *= 0.5;  // past the ridge (the middle of a gap), or too far
    }
  }
  return best;
}

core::PiecewiseTrajectory subdivided(const core::PiecewiseTrajectory& t, double max_piece_s) {
  core::PiecewiseTrajectory out;
  for (const core::PolySegment& s : t.segments()) {
    const int parts = std::max(1, static_cast<int>(std::ceil(s.duration / max_piece_s)));
    for (int i = 0; i < parts; ++i) out.append(s.subSegment(s.duration * i / parts, s.duration * (i + 1) / parts));
  }
  return out;
}

ClearanceReport improveClearance(core::PiecewiseTrajectory& trajectory, const ClearanceStepInput& in,
                                 const ClearanceOptions& o) {
  const collision::TrajectoryChecker& checker = *in.checker;
  const collision::World& world = checker.world();
  // The acceptance test's checker: the same world (not owned: it outlives the call), a finer
  // resolution of minClearance() than the repair's checker.
  collision::TrajectoryCheckOptions fine_options = checker.options();
  fine_options.min_step_m = std::min(fine_options.min_step_m, kAcceptResolutionM);
  const collision::TrajectoryChecker fine(
      std::shared_ptr<const collision::World>(std::shared_ptr<const collision::World>(), &world), fine_options);
  ClearanceReport report;
  report.attempted = true;
  report.cost_before = dynamics::trajectoryCost(trajectory, in.rho);
  report.min_clearance_before_m = fine.minClearance(trajectory);
  const double max_cost = (1.0 + o.max_cost_increase) * report.cost_before;

  ClearanceProfile profile = profileOf(trajectory, world, o);
  double current_min_m = report.min_clearance_before_m;
  // Short pieces give the QP the freedom to move one part sideways without the rest.
  core::PiecewiseTrajectory current = subdivided(trajectory, o.max_piece_s), candidate;
  SplineQP qp;
  int solves_left = o.max_solves;
  double fraction = 1.0;  // of the shift a round asks for; halved after a round that fails
  const auto stop = [&in, &report] {
    if (in.should_stop && *in.should_stop && (*in.should_stop)()) report.stopped = true;
    return report.stopped;
  };
  while (report.rounds < o.max_rounds && solves_left > 0 && !profile.short_samples.empty() &&
         fraction >= kMinShiftFraction && !stop()) {
    // Each round stays like the last accepted iterate, shifted where it is short.
    qp.reset(current);
    qp.setWeights(o.weights);
    report.points += addShiftPoints(current, profile, world, o, fraction, qp);
    ++report.rounds;
    SolveLoopOptions loop = in.loop;
    loop.max_iterations = std::min(solves_left, o.max_solves_per_round);
    // A taut trajectory is at its limits: a shift that lengthens it a little takes a little more
    // time (a fine enlargement, not the refiner's 11 % steps).
    loop.enlarge_factor = o.enlarge_factor;
    loop.max_enlargements = o.max_enlargements;
    const SolveLoopResult r = solveUntilFeasible(
        qp, checker, in.limits, loop, candidate,
        [&](const core::PiecewiseTrajectory& traj, const std::vector<collision::CollisionInterval>& intervals,
            SplineQP& q) {
          // Shifted into another obstacle: mirror back about the last accepted (free) iterate.
          if (stop()) return false;
          return addMirroredPoints(traj, intervals, current.segments(), in.window_s, in.sample_dt_s, q) > 0;
        });
    solves_left -= r.iterations;
    report.solves += r.iterations;
    if (report.stopped) break;
    if (r.status != SolveLoopStatus::kFeasible || dynamics::trajectoryCost(candidate, in.rho) > max_cost) {
      fraction *= 0.5;  // asked too much at once (into another obstacle, over the limits or the budget)
      continue;
    }
    const ClearanceProfile next = profileOf(candidate, world, o);
    const double next_min_m = fine.minClearance(candidate);
    if (!better(next, next_min_m, profile, current_min_m, report.min_clearance_before_m)) {
      fraction *= 0.5;
      continue;
    }
    current = candidate;
    profile = next;
    current_min_m = next_min_m;
    trajectory = current;
    report.improved = true;
    fraction = std::min(1.0, 2.0 * fraction);  // it worked: ask for more again
  }
  report.min_local_target_m = profile.min_local_target_m;
  report.cost_after = report.improved ? dynamics::trajectoryCost(trajectory, in.rho) : report.cost_before;
  report.min_clearance_after_m = current_min_m;
  return report;
}

void applyClearanceStep(RefineResult& result, const ClearanceStepInput& in, const ClearanceOptions& o) {
  if (!o.enabled() || result.status == RefineStatus::kInvalidInput) return;
  // A failed refinement leaves its input in result.trajectory: the step may start from it when it
  // is feasible itself (a front-end trajectory is).
  if (!result.success && !(in.checker->collisionIntervals(result.trajectory).empty() &&
                           dynamics::withinLimits(result.trajectory, in.limits)))
    return;
  result.clearance = improveClearance(result.trajectory, in, o);
  result.iterations += result.clearance.solves;
  if (!result.success && result.clearance.improved) {
    result.success = true;
    result.status = RefineStatus::kSuccess;
  }
}

}  // namespace ompl_kino_ro::optimization
