// Certified sweep: conservative advancement with FCL distances (certified_sweep.h).
#include "ompl_kino_ro/evaluation/certified_sweep.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "ompl_kino_ro/core/real_roots.h"

namespace ompl_kino_ro::evaluation {
namespace {

constexpr int kDegree = 5;
constexpr int kNewtonIterations = 4;  // from above; the secant step below certifies any iterate
constexpr double kMinTolerance = 1e-12, kMaxTolerance = 1e-2;  // m

// f(δ) = Σ_k a_k δ^k with a_k = |p^(k)(t)| / k! >= 0: the displacement bound at t.
class DisplacementBound {
 public:
  DisplacementBound(const core::PolySegment& s, double t) {
    double factorial = 1.0;
    for (int k = 1; k <= kDegree; ++k) {
      factorial *= k;
      a_[static_cast<std::size_t>(k)] = s.derivative(k, t).norm() / factorial;
    }
  }
  double operator()(double d) const {
    double v = 0.0;
    for (int k = kDegree; k >= 1; --k) v = (v + a_[static_cast<std::size_t>(k)]) * d;
    return v;
  }
  double slope(double d) const {
    double v = 0.0;
    for (int k = kDegree; k >= 1; --k) v = v * d + k * a_[static_cast<std::size_t>(k)];
    return v;
  }
  // The smallest δ at which one term alone reaches `budget`: there f(δ) >= budget.
  double upperGuess(double budget) const {
    double d = std::numeric_limits<double>::infinity();
    for (int k = 1; k <= kDegree; ++k) {
      const double ak = a_[static_cast<std::size_t>(k)];
      if (ak > 0.0) d = std::min(d, k == 1 ? budget / ak : std::pow(budget / ak, 1.0 / k));
    }
    return d;
  }

 private:
  std::array<double, kDegree + 1> a_{};
};

// A step δ in (0, remaining] with f(δ) <= budget (budget > 0). f is increasing and convex on
// δ >= 0 with f(0) = 0, so Newton's method from above stays above the root, and for any δ_hi the
// secant point δ_hi · budget / f(δ_hi) satisfies f <= budget (convexity: f(λδ) <= λ f(δ), λ <= 1).
double certifiedStep(const DisplacementBound& f, double budget, double remaining) {
  if (f(remaining) <= budget) return remaining;
  double hi = std::min(remaining, f.upperGuess(budget));
  for (int i = 0; i < kNewtonIterations; ++i) {
    const double v = f(hi), s = f.slope(hi);
    if (v <= budget || !(s > 0.0)) break;
    hi -= (v - budget) / s;
  }
  const double fh = f(hi);
  return fh <= budget ? hi : hi * (budget / fh);
}

bool outside(const Eigen::Vector3d& p, const collision::Bounds& b) { return !b.contains(p); }

// First local time in [0, T] at which the centre is outside the (closed) bounds, if any. Outside
// is an open set, so between consecutive crossing times (roots of p_k - min_k, p_k - max_k) the
// centre is either inside throughout or outside throughout: one midpoint decides each piece.
std::optional<double> firstBoundsExit(const core::PolySegment& s, const collision::Bounds& b) {
  if (outside(s.position(0.0), b)) return 0.0;
  const double T = s.duration;
  if (T <= 0.0) return std::nullopt;
  std::array<double, 6 * kDegree + 2> times{};
  std::size_t n = 0;
  times[n++] = 0.0;
  for (int k = 0; k < 3; ++k) {
    const core::Polynomial pk = s.axis(k);
    for (const double bound : {b.min[k], b.max[k]}) {
      core::Polynomial q = pk;
      q.setCoefficient(0, pk.coefficient(0) - bound);
      for (const double r : core::realRootsInInterval(q, 0.0, T)) times[n++] = r;
    }
  }
  times[n++] = T;
  std::sort(times.begin(), times.begin() + static_cast<std::ptrdiff_t>(n));
  for (std::size_t i = 0; i + 1 < n; ++i) {
    if (times[i + 1] > times[i] && outside(s.position(0.5 * (times[i] + times[i + 1])), b)) return times[i];
  }
  if (outside(s.position(T), b)) return T;
  return std::nullopt;
}

void checkSegment(const core::PolySegment& s) {
  if (!std::isfinite(s.duration) || s.duration < 0.0 || !s.coeffs.allFinite())
    throw std::invalid_argument("certifiedSweep: segment with a non-finite coefficient or a negative duration");
}

// Sweeps local times [0, end] of s with at most `max_queries` FCL queries.
SweepResult sweepSegment(const collision::World& world, const core::PolySegment& s, double end,
                         const CertifiedSweepOptions& o, std::size_t max_queries) {
  SweepResult r;
  const double eps = o.tolerance_m;
  double t = 0.0;
  for (;;) {
    if (r.queries >= max_queries) {
      r.verdict = SweepVerdict::kUndecided;
      r.time_s = t;
      return r;
    }
    const double c = world.clearanceExact(s.position(t));
    ++r.queries;
    if (!(c >= eps)) {
      r.verdict = SweepVerdict::kContact;
      r.time_s = t;
      r.clearance_m = c;
      return r;
    }
    const double step = certifiedStep(DisplacementBound(s, t), c - 0.5 * eps, end - t);
    if (step >= end - t) break;
    t += step;
  }
  r.verdict = SweepVerdict::kFree;
  return r;
}

SweepResult sweep(const collision::World& world, const core::PolySegment& s, const CertifiedSweepOptions& o,
                  std::size_t max_queries) {
  checkSegment(s);
  const std::optional<double> exit = firstBoundsExit(s, world.bounds());
  SweepResult r = sweepSegment(world, s, exit ? *exit : s.duration, o, max_queries);
  if (r.free() && exit) {
    r.verdict = SweepVerdict::kOutOfBounds;
    r.time_s = *exit;
  }
  return r;
}

}  // namespace

void CertifiedSweepOptions::validate() const {
  if (!(tolerance_m >= kMinTolerance && tolerance_m <= kMaxTolerance))
    throw std::invalid_argument("certifiedSweep: tolerance_m must be in [1e-12, 1e-2] m");
  if (max_queries < 1) throw std::invalid_argument("certifiedSweep: max_queries must be >= 1");
}

SweepResult certifiedSweep(const collision::World& world, const core::PolySegment& s,
                           const CertifiedSweepOptions& options) {
  options.validate();
  return sweep(world, s, options, options.max_queries);
}

SweepResult certifiedSweep(const collision::World& world, const core::PiecewiseTrajectory& t,
                           const CertifiedSweepOptions& options) {
  options.validate();
  for (const auto& s : t.segments()) checkSegment(s);
  SweepResult total;
  total.verdict = SweepVerdict::kFree;
  double t0 = 0.0;
  for (const auto& s : t.segments()) {
    SweepResult r = sweep(world, s, options, options.max_queries - total.queries);
    total.queries += r.queries;
    if (!r.free()) {
      r.queries = total.queries;
      r.time_s = t0 + r.time_s.value_or(0.0);
      return r;
    }
    t0 += s.duration;
  }
  return total;
}

}  // namespace ompl_kino_ro::evaluation
