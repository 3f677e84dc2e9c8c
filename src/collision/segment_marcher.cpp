// Certified marching along a polynomial segment.
#include "segment_marcher.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "bernstein_bounds.h"
#include "ompl_kino_ro/core/real_roots.h"

namespace ompl_kino_ro::collision::detail {

SegmentMarcher::SegmentMarcher(const World& world, const TrajectoryCheckOptions& options, const core::PolySegment& s)
    : world_(world), options_(options), s_(s) {
  if (!std::isfinite(s.duration) || s.duration < 0.0 || !s.coeffs.allFinite())
    throw std::invalid_argument("trajectory segment must have finite coefficients and a finite duration >= 0");
  exact_below_ = exactClearanceBelow(world, options);
}

double SegmentMarcher::exactClearanceBelow(const World& world, const TrajectoryCheckOptions& options) {
  constexpr double kCellDiagonalShare = 1.8;  // ~2 half diagonals (sqrt 3 / 2 cells each) of the grid's slack
  return options.exact_only ? std::numeric_limits<double>::infinity() : kCellDiagonalShare * world.resolution();
}

bool SegmentMarcher::freeAt(const Eigen::Vector3d& p) const {
  // Called inside in-bounds intervals only: clamp away the rounding of the root times.
  const Eigen::Vector3d q = p.cwiseMax(world_.bounds().min).cwiseMin(world_.bounds().max);
  return options_.exact_only ? world_.isFreeExact(q) : world_.isFree(q);
}

double SegmentMarcher::clearanceAt(const Eigen::Vector3d& p) const {
  return options_.exact_only ? world_.clearanceExact(p) : world_.clearance(p);
}

double SegmentMarcher::lowerBoundAt(const Eigen::Vector3d& p) const {
  return options_.exact_only ? world_.clearanceExact(p) : world_.clearanceLowerBound(p);
}

double SegmentMarcher::speedAt(double t, double& piece_end) {
  const double T = s_.duration;
  const double w = T / kPieces;
  const int i = std::clamp(static_cast<int>(t / w), 0, kPieces - 1);
  piece_end = i == kPieces - 1 ? T : (i + 1) * w;
  const auto k = static_cast<std::size_t>(i);
  if (!speed_known_[k]) {
    speed_[k] = speedBound(s_, i * w, piece_end);
    speed_known_[k] = true;
  }
  return speed_[k];
}

double SegmentMarcher::advance(double t, double dist, double limit) {
  double piece_end = 0.0;
  const double v = speedAt(t, piece_end);
  double next = v > 0.0 ? t + dist / v : piece_end;  // v == 0: the piece is one point
  next = std::min({next, piece_end, limit});
  if (!(next > t)) next = std::min(limit, std::nextafter(t, std::numeric_limits<double>::infinity()));
  return next;
}

IntervalSet SegmentMarcher::inBoundsIntervals() const {
  IntervalSet out;
  const Bounds& b = world_.bounds();
  const double T = s_.duration;
  if (T == 0.0) {
    if (b.contains(position(0.0))) out.push(0.0, 0.0);
    return out;
  }
  if (hullInsideBounds(s_, b)) {
    out.push(0.0, T);
    return out;
  }
  // Split [0, T] at every crossing of a bounds face; each piece is wholly in or out.
  std::array<double, 32> ts{};
  int n = 0;
  ts[static_cast<std::size_t>(n++)] = 0.0;
  for (int k = 0; k < 3; ++k)
    for (const double level : {b.min[k], b.max[k]}) {
      core::Polynomial p = s_.axis(k);
      p.setCoefficient(0, p.coefficient(0) - level);
      for (const double r : core::realRootsInInterval(p, 0.0, T)) ts[static_cast<std::size_t>(n++)] = r;
    }
  ts[static_cast<std::size_t>(n++)] = T;
  std::sort(ts.begin(), ts.begin() + n);
  for (int i = 0; i + 1 < n; ++i) {
    const double a = ts[static_cast<std::size_t>(i)], c = ts[static_cast<std::size_t>(i + 1)];
    if (!(c > a)) continue;
    if (!b.contains(position(0.5 * (a + c)))) continue;
    if (out.count > 0 && out.item[static_cast<std::size_t>(out.count - 1)].b >= a)
      out.item[static_cast<std::size_t>(out.count - 1)].b = c;
    else
      out.push(a, c);
  }
  return out;
}

std::optional<SegmentMarcher::Entry> SegmentMarcher::firstHit(double a, double b, bool refine) {
  double t = a, last_free = a;
  bool have_free = false;
  for (;;) {
    const Eigen::Vector3d p = position(t);
    tick();
    double c = lowerBoundAt(p);
    if (c < exact_below_) {
      c = clearanceAt(p);
      if (c <= 1e-12) {
        if (!freeAt(p)) break;  // collision at t
        c = 0.0;
      }
    }
    if (record_) {
      double piece_end = 0.0;
      record_->push_back({t, c, speedAt(t, piece_end)});
    }
    if (t >= b) return std::nullopt;
    last_free = t;
    have_free = true;
    t = advance(t, std::max(c, options_.min_step_m), b);
  }
  if (!have_free || !refine) return Entry{have_free ? last_free : t, t};
  // Bisect [free, colliding] down to the time tolerance.
  double lo = last_free, hi = t;
  while (hi - lo > options_.time_tolerance_s) {
    const double mid = 0.5 * (lo + hi);
    (freeAt(position(mid)) ? lo : hi) = mid;
  }
  return Entry{lo, hi};
}

std::optional<double> SegmentMarcher::firstExit(double a, double b) {
  double t = a, last_hit = a;
  const double min_step = options_.exit_step_m > 0.0 ? options_.exit_step_m : options_.min_step_m;
  for (;;) {
    const Eigen::Vector3d p = position(t);
    tick();
    if (freeAt(p)) break;
    if (t >= b) return std::nullopt;
    last_hit = t;
    // Depth r - d(p) certifies a colliding ball (d is 1-Lipschitz).
    const double depth = -clearanceAt(p);
    t = advance(t, std::max(depth, min_step), b);
  }
  if (t == a) return a;
  double lo = last_hit, hi = t;
  while (hi - lo > options_.time_tolerance_s) {
    const double mid = 0.5 * (lo + hi);
    (freeAt(position(mid)) ? hi : lo) = mid;
  }
  return hi;
}

void SegmentMarcher::tick() {
  if (++samples_ > kMaxSamples)
    throw std::runtime_error("TrajectoryChecker: a segment needed more than 1e7 samples (absurd speed or duration?)");
}

double SegmentMarcher::certifiedClearance(double t) {
  const Eigen::Vector3d p = position(t);
  tick();
  double c = lowerBoundAt(p);
  if (c >= exact_below_) return c;
  c = clearanceAt(p);
  if (c > 1e-12) return c;
  return freeAt(p) ? 0.0 : -1.0;
}

// Interval covering. A sample t with certified clearance c certifies [t - c / V, t + c / V] of its
// piece (V = the piece's speed bound); the segment is free once the certified intervals cover
// it. The first batch of samples is evenly spread and independent of each other, so their grid
// lookups overlap in the memory system instead of waiting on one another as the time-ordered
// march does; only the remaining gaps are bisected. A step below min_step_m is never required:
// as in firstHit, each sample certifies at least min_step_m / V.
bool SegmentMarcher::coveredFree() {
  const double T = s_.duration;
  if (T == 0.0) return certifiedClearance(0.0) >= 0.0;
  constexpr int kPer = 4;
  constexpr int kN = kPieces * kPer + 1;
  std::array<double, kN> ts{}, cs{};
  std::array<Eigen::Vector3d, kN> ps;
  for (int i = 0; i < kN; ++i) {
    ts[static_cast<std::size_t>(i)] = i == kN - 1 ? T : T * i / (kN - 1);
    ps[static_cast<std::size_t>(i)] = position(ts[static_cast<std::size_t>(i)]);
  }
  for (int i = 0; i < kN; ++i) cs[static_cast<std::size_t>(i)] = lowerBoundAt(ps[static_cast<std::size_t>(i)]);
  for (int i = 0; i < kN; ++i) {
    double& c = cs[static_cast<std::size_t>(i)];
    if (c >= exact_below_) continue;
    c = clearanceAt(ps[static_cast<std::size_t>(i)]);
    if (c <= 1e-12) {
      if (!freeAt(ps[static_cast<std::size_t>(i)])) return false;
      c = 0.0;
    }
  }
  for (int k = 0; k < kPieces; ++k) {
    double piece_end = 0.0;
    const double v = speedAt(ts[static_cast<std::size_t>(k * kPer)], piece_end);
    for (int j = k * kPer; j < (k + 1) * kPer; ++j)
      if (!coverGap(ts[static_cast<std::size_t>(j)], cs[static_cast<std::size_t>(j)],
                    ts[static_cast<std::size_t>(j) + 1], cs[static_cast<std::size_t>(j) + 1], v))
        return false;
  }
  return true;
}

bool SegmentMarcher::coverGap(double ta, double ca, double tb, double cb, double v) {
  if (!(v > 0.0)) return true;  // the piece is a single point, already certified
  struct Gap {
    double ta, ca, tb, cb;
  };
  std::array<Gap, 96> stack;
  int top = 0;
  stack[static_cast<std::size_t>(top++)] = {ta, ca, tb, cb};
  const double ms = options_.min_step_m;
  while (top > 0) {
    const Gap g = stack[static_cast<std::size_t>(--top)];
    if (g.ta + std::max(g.ca, ms) / v >= g.tb - std::max(g.cb, ms) / v) continue;  // covered
    const double m = 0.5 * (g.ta + g.tb);
    if (!(m > g.ta && m < g.tb) || top + 2 > static_cast<int>(stack.size())) {
      // Out of resolution or stack: finish this gap with the time-ordered march.
      if (firstHit(g.ta, g.tb, false)) return false;
      continue;
    }
    const double cm = certifiedClearance(m);
    if (cm < 0.0) return false;
    stack[static_cast<std::size_t>(top++)] = {m, cm, g.tb, g.cb};
    stack[static_cast<std::size_t>(top++)] = {g.ta, g.ca, m, cm};
  }
  return true;
}

double SegmentMarcher::minClearance(double best) {
  // Level-set marching: from t, clearance stays >= c(t) - V |dt|, so the next time that could
  // beat best - tol is (c - best + tol) / V away.
  const double tol = options_.min_step_m;
  const double floor_value = -world_.robotRadius();  // clearance never goes below -r
  const double T = s_.duration;
  double t = 0.0;
  for (;;) {
    const Eigen::Vector3d p = position(t);
    tick();
    double c = lowerBoundAt(p);
    if (!(c >= best)) {  // the bound cannot rule t out: evaluate exactly
      c = clearanceAt(p);
      best = std::min(best, c);
      if (best <= floor_value + 1e-12) return best;
    }
    if (t >= T) return best;
    if (!std::isfinite(c)) return best;  // no obstacles
    t = advance(t, c - best + tol, T);
  }
}

}  // namespace ompl_kino_ro::collision::detail
