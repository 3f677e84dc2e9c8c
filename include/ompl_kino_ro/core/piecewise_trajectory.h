#pragma once
// A 3-D piecewise-polynomial trajectory: segments of quintics (degree <= 5 per axis).
// Units: time in s, position in m; derivatives in m/s, m/s^2, m/s^3. Frame: the world frame.

#include <Eigen/Core>
#include <vector>

#include "ompl_kino_ro/core/polynomial.h"

namespace ompl_kino_ro::core {

/// One segment: duration T (s) and per-axis coefficients in ascending powers of local time
/// t in [0, T]: row k holds c0..c5 of axis k (x, y, z), so p_k(t) = sum_i C(k, i) t^i.
struct PolySegment {
  using Coefficients = Eigen::Matrix<double, 3, 6>;
  double duration = 0.0;
  Coefficients coeffs = Coefficients::Zero();

  Eigen::Vector3d position(double t) const;
  Eigen::Vector3d velocity(double t) const;
  Eigen::Vector3d acceleration(double t) const;
  Eigen::Vector3d jerk(double t) const;
  Eigen::Vector3d snap(double t) const;
  /// Derivative `order` (0..5) at t.
  Eigen::Vector3d derivative(int order, double t) const;
  /// Axis k as a Polynomial (derivative `order`).
  Polynomial axis(int k, int order = 0) const;
  /// Exact integral of |jerk|^2 over [0, T] (closed form on c3..c5).
  double jerkIntegral() const;
  /// The piece on local times [t0, t1], re-expanded to start at 0 (Taylor shift).
  PolySegment subSegment(double t0, double t1) const;
  /// True if duration and every coefficient are finite and duration > 0.
  bool isFinite() const;
};

/// Segments played back to back. Global time starts at 0.
class PiecewiseTrajectory {
 public:
  PiecewiseTrajectory() = default;
  explicit PiecewiseTrajectory(std::vector<PolySegment> segments);

  const std::vector<PolySegment>& segments() const { return segments_; }
  std::size_t size() const { return segments_.size(); }
  bool empty() const { return segments_.empty(); }
  void append(const PolySegment& s);
  void append(const PiecewiseTrajectory& t);

  double duration() const;
  /// Segment index and local time of global time t (clamped to [0, duration]).
  std::pair<std::size_t, double> locate(double t) const;
  /// Start time of segment i.
  double segmentStartTime(std::size_t i) const;

  Eigen::Vector3d position(double t) const;
  Eigen::Vector3d velocity(double t) const;
  Eigen::Vector3d acceleration(double t) const;
  Eigen::Vector3d jerk(double t) const;

  /// Arc length (m): adaptive Gauss-Legendre quadrature of |v| per segment, ~1e-9 relative.
  double length() const;
  /// Exact integral of |jerk|^2 (m^2/s^5).
  double jerkIntegral() const;
  /// Positions at t = 0, dt, 2dt, ..., and the final time.
  std::vector<Eigen::Vector3d> samplePositions(double dt) const;

 private:
  std::vector<PolySegment> segments_;
};

}  // namespace ompl_kino_ro::core
