// IncrementalChecker: remembered march bounds and the Bernstein deviation test (see the header).
#include "ompl_kino_ro/collision/incremental_checker.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "bernstein_bounds.h"
#include "half_space_certificate.h"
#include "segment_intervals.h"

namespace ompl_kino_ro::collision {
namespace {

// The largest norm of the columns (control points).
double largestNorm(const core::PolySegment::Coefficients& points) {
  return std::sqrt(points.colwise().squaredNorm().maxCoeff());
}

}  // namespace

IncrementalChecker::IncrementalChecker(const TrajectoryChecker& checker, bool half_space_certificate)
    : checker_(checker), half_space_certificate_(half_space_certificate) {}

bool IncrementalChecker::certifiesFree(std::size_t k, const core::PolySegment& s) const {
  if (k >= memory_.size() || !memory_[k].valid) return false;
  if (!s.coeffs.allFinite() || !std::isfinite(s.duration) || !(s.duration > 0.0)) return false;
  const Memory& m = memory_[k];
  if (!(m.min_bound > 0.0) && m.steps.empty()) return false;
  if (!detail::hullInsideBounds(s, checker_.world().bounds())) return false;
  const core::PolySegment::Coefficients difference = detail::normalizedCoefficients(s) - m.scaled;
  const double deviation = largestNorm(detail::controlPoints(difference, 0.0, 1.0));
  if (deviation < m.min_bound) return true;
  for (const Step& step : m.steps) {
    if (deviation < step.bound) continue;
    if (!(step.bound > 0.0)) return false;
    if (!(largestNorm(detail::controlPoints(difference, step.tau_a, step.tau_b)) < step.bound)) return false;
  }
  return true;
}

std::vector<CollisionInterval> IncrementalChecker::collisionIntervals(const core::PiecewiseTrajectory& t) {
  if (memory_.size() < t.size()) memory_.resize(t.size());
  // The checker's per-segment intervals, offsets and merging; a certified segment has none there.
  std::vector<CollisionInterval> out;
  std::vector<detail::MarchSample> samples;
  std::vector<detail::HalfSpaceCertificate::Part> parts;
  double t0 = 0.0;
  for (std::size_t k = 0; k < t.size(); ++k) {
    const core::PolySegment& s = t.segments()[k];
    if (certifiesFree(k, s)) {
      ++counts_.certified_segments;
      t0 += s.duration;
      continue;
    }
    if (half_space_certificate_ && detail::hullInsideBounds(s, checker_.world().bounds()) &&
        detail::HalfSpaceCertificate(checker_.world(), planes_).certifiesFree(s, &parts)) {
      ++counts_.certified_segments;
      ++counts_.half_space_certified_segments;
      t0 += s.duration;
      // The parts' bounds hold for every curve that close to this one: remember them like a march's.
      Memory& m = memory_[k];
      m.valid = true;
      m.scaled = detail::normalizedCoefficients(s);
      m.steps.clear();
      m.min_bound = std::numeric_limits<double>::infinity();
      for (const detail::HalfSpaceCertificate::Part& part : parts) {
        m.steps.push_back({part.tau_a, part.tau_b, part.bound});
        m.min_bound = std::min(m.min_bound, part.bound);
      }
      continue;
    }
    ++counts_.marched_segments;
    samples.clear();
    const std::vector<CollisionInterval> own =
        detail::segmentIntervals(checker_.world(), checker_.options(), s, &samples);
    for (CollisionInterval c : own) {
      c.t_entry += t0;
      c.t_exit += t0;
      detail::appendMerged(out, c);
    }
    t0 += s.duration;
    // Remember a free segment marched in one piece from 0 to T (the bounds of its steps).
    Memory& m = memory_[k];
    if (!own.empty() || !(s.duration > 0.0) || samples.size() < 2 || samples.front().t != 0.0 ||
        samples.back().t != s.duration)
      continue;
    m.valid = true;
    m.scaled = detail::normalizedCoefficients(s);
    m.steps.clear();
    m.min_bound = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i + 1 < samples.size(); ++i) {
      const detail::MarchSample& a = samples[i];
      const detail::MarchSample& b = samples[i + 1];
      const double bound = 0.5 * (a.c + b.c - a.v * (b.t - a.t)) - kBoundMarginM;
      m.steps.push_back({a.t / s.duration, b.t / s.duration, bound});
      m.min_bound = std::min(m.min_bound, bound);
    }
  }
  return out;
}

}  // namespace ompl_kino_ro::collision
