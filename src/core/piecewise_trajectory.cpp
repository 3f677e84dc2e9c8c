#include "ompl_kino_ro/core/piecewise_trajectory.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace ompl_kino_ro::core {
namespace {

// Falling factorial n (n-1) ... (n-k+1): the factor of t^(n-k) in d^k/dt^k t^n.
constexpr double fallingFactorial(int n, int k) {
  double r = 1.0;
  for (int i = 0; i < k; ++i) r *= (n - i);
  return r;
}

// 8-point Gauss-Legendre nodes and weights on [-1, 1].
constexpr double kGLx[8] = {-0.9602898564975363, -0.7966664774136267, -0.5255324099163290, -0.1834346424956498,
                            0.1834346424956498,  0.5255324099163290,  0.7966664774136267,  0.9602898564975363};
constexpr double kGLw[8] = {0.1012285362903763, 0.2223810344533745, 0.3137066458778873, 0.3626837833783620,
                            0.3626837833783620, 0.3137066458778873, 0.2223810344533745, 0.1012285362903763};

double speedQuadrature(const PolySegment& s, double a, double b) {
  const double h = 0.5 * (b - a), m = 0.5 * (a + b);
  double sum = 0.0;
  for (int i = 0; i < 8; ++i) sum += kGLw[i] * s.velocity(m + h * kGLx[i]).norm();
  return sum * h;
}

double adaptiveLength(const PolySegment& s, double a, double b, double whole, int depth) {
  const double m = 0.5 * (a + b);
  const double left = speedQuadrature(s, a, m), right = speedQuadrature(s, m, b);
  if (depth >= 18 || std::abs(left + right - whole) <= 1e-11 * std::max(1e-12, std::abs(whole))) return left + right;
  return adaptiveLength(s, a, m, left, depth + 1) + adaptiveLength(s, m, b, right, depth + 1);
}

}  // namespace

Eigen::Vector3d PolySegment::derivative(int order, double t) const {
  Eigen::Vector3d r = Eigen::Vector3d::Zero();
  for (int i = 5; i >= order; --i) r = r * t + coeffs.col(i) * fallingFactorial(i, order);
  return r;
}

Eigen::Vector3d PolySegment::position(double t) const { return derivative(0, t); }
Eigen::Vector3d PolySegment::velocity(double t) const { return derivative(1, t); }
Eigen::Vector3d PolySegment::acceleration(double t) const { return derivative(2, t); }
Eigen::Vector3d PolySegment::jerk(double t) const { return derivative(3, t); }
Eigen::Vector3d PolySegment::snap(double t) const { return derivative(4, t); }

Polynomial PolySegment::axis(int k, int order) const {
  Polynomial p;
  for (int i = order; i <= 5; ++i) p.setCoefficient(i - order, coeffs(k, i) * fallingFactorial(i, order));
  return p;
}

double PolySegment::jerkIntegral() const {
  // jerk = 6 c3 + 24 c4 t + 60 c5 t^2; integral of its square over [0, T] (Gram matrix of
  // {6, 24t, 60t^2}): [[36T, 72T^2, 120T^3], [72T^2, 192T^3, 360T^4], [120T^3, 360T^4, 720T^5]].
  const double T = duration, T2 = T * T, T3 = T2 * T, T4 = T3 * T, T5 = T4 * T;
  double e = 0.0;
  for (int k = 0; k < 3; ++k) {
    const double c3 = coeffs(k, 3), c4 = coeffs(k, 4), c5 = coeffs(k, 5);
    e += 36 * T * c3 * c3 + 144 * T2 * c3 * c4 + 240 * T3 * c3 * c5 + 192 * T3 * c4 * c4 + 720 * T4 * c4 * c5 +
         720 * T5 * c5 * c5;
  }
  return e;
}

PolySegment PolySegment::subSegment(double t0, double t1) const {
  PolySegment r;
  r.duration = t1 - t0;
  for (int k = 0; k < 3; ++k) {
    const Polynomial q = axis(k).shifted(t0);
    for (int i = 0; i < 6; ++i) r.coeffs(k, i) = q.coefficient(i);
  }
  return r;
}

bool PolySegment::isFinite() const { return std::isfinite(duration) && duration > 0.0 && coeffs.allFinite(); }

PiecewiseTrajectory::PiecewiseTrajectory(std::vector<PolySegment> segments) : segments_(std::move(segments)) {}

void PiecewiseTrajectory::append(const PolySegment& s) { segments_.push_back(s); }

void PiecewiseTrajectory::append(const PiecewiseTrajectory& t) {
  segments_.insert(segments_.end(), t.segments_.begin(), t.segments_.end());
}

double PiecewiseTrajectory::duration() const {
  double d = 0.0;
  for (const auto& s : segments_) d += s.duration;
  return d;
}

double PiecewiseTrajectory::segmentStartTime(std::size_t i) const {
  double t = 0.0;
  for (std::size_t k = 0; k < i && k < segments_.size(); ++k) t += segments_[k].duration;
  return t;
}

std::pair<std::size_t, double> PiecewiseTrajectory::locate(double t) const {
  if (segments_.empty()) throw std::logic_error("PiecewiseTrajectory::locate on an empty trajectory");
  if (!(t > 0.0)) return {0, 0.0};
  for (std::size_t i = 0; i < segments_.size(); ++i) {
    if (t <= segments_[i].duration || i + 1 == segments_.size()) return {i, std::min(t, segments_[i].duration)};
    t -= segments_[i].duration;
  }
  return {segments_.size() - 1, segments_.back().duration};
}

Eigen::Vector3d PiecewiseTrajectory::position(double t) const {
  const auto [i, lt] = locate(t);
  return segments_[i].position(lt);
}
Eigen::Vector3d PiecewiseTrajectory::velocity(double t) const {
  const auto [i, lt] = locate(t);
  return segments_[i].velocity(lt);
}
Eigen::Vector3d PiecewiseTrajectory::acceleration(double t) const {
  const auto [i, lt] = locate(t);
  return segments_[i].acceleration(lt);
}
Eigen::Vector3d PiecewiseTrajectory::jerk(double t) const {
  const auto [i, lt] = locate(t);
  return segments_[i].jerk(lt);
}

double PiecewiseTrajectory::length() const {
  double L = 0.0;
  for (const auto& s : segments_) {
    if (s.duration <= 0.0) continue;
    L += adaptiveLength(s, 0.0, s.duration, speedQuadrature(s, 0.0, s.duration), 0);
  }
  return L;
}

double PiecewiseTrajectory::jerkIntegral() const {
  double e = 0.0;
  for (const auto& s : segments_) e += s.jerkIntegral();
  return e;
}

std::vector<Eigen::Vector3d> PiecewiseTrajectory::samplePositions(double dt) const {
  if (!(dt > 0.0)) throw std::invalid_argument("samplePositions: dt must be > 0");
  std::vector<Eigen::Vector3d> out;
  const double T = duration();
  const auto n = static_cast<std::size_t>(std::floor(T / dt));
  out.reserve(n + 2);
  for (std::size_t k = 0; k <= n; ++k) out.push_back(position(static_cast<double>(k) * dt));
  if (static_cast<double>(n) * dt < T) out.push_back(position(T));
  return out;
}

}  // namespace ompl_kino_ro::core
