#include "optimization/uniform_bspline.h"

#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>
#include <algorithm>
#include <stdexcept>

namespace ompl_kino_ro::optimization::detail {

std::array<Eigen::Vector3d, kBoundaryControlPoints> startControlPoints(const dynamics::KinoState& s, double dt) {
  const Eigen::Vector3d q1 = s.p - s.a * (dt * dt / 6.0);
  const Eigen::Vector3d mid = q1 + s.a * (0.5 * dt * dt);
  return {mid - s.v * dt, q1, mid + s.v * dt};
}

std::array<Eigen::Vector3d, kBoundaryControlPoints> endControlPoints(const dynamics::KinoState& s, double dt) {
  const auto r = startControlPoints(dynamics::KinoState(s.p, -s.v, s.a), dt);
  return {r[2], r[1], r[0]};
}

double imposeEndStates(UniformBspline& b, const dynamics::KinoState& start, const dynamics::KinoState& end) {
  const std::size_t n = b.control_points.size();
  if (n < 2 * kBoundaryControlPoints) throw std::invalid_argument("imposeEndStates: fewer than 6 control points");
  const auto head = startControlPoints(start, b.knot_span_s);
  const auto tail = endControlPoints(end, b.knot_span_s);
  double change = 0.0;
  for (int k = 0; k < kBoundaryControlPoints; ++k) {
    Eigen::Vector3d& h = b.control_points[static_cast<std::size_t>(k)];
    Eigen::Vector3d& t = b.control_points[n - kBoundaryControlPoints + static_cast<std::size_t>(k)];
    change = std::max(
        {change, (h - head[static_cast<std::size_t>(k)]).norm(), (t - tail[static_cast<std::size_t>(k)]).norm()});
    h = head[static_cast<std::size_t>(k)];
    t = tail[static_cast<std::size_t>(k)];
  }
  return change;
}

UniformBspline fitUniformBspline(const core::PiecewiseTrajectory& t, int spans) {
  if (t.empty()) throw std::invalid_argument("fitUniformBspline: empty trajectory");
  if (spans < kMinSpans) throw std::invalid_argument("fitUniformBspline: need at least 4 spans");
  const int m = spans, n = m + 3, free = m - 3;  // free points Q_3 .. Q_{m-1}
  UniformBspline b;
  b.knot_span_s = t.duration() / m;
  b.control_points.assign(static_cast<std::size_t>(n), Eigen::Vector3d::Zero());
  const auto& segs = t.segments();
  imposeEndStates(b, dynamics::stateAt(segs.front(), 0.0), dynamics::stateAt(segs.back(), segs.back().duration));

  // Rows: knots s = 1 .. m - 1, (Q_s + 4 Q_{s+1} + Q_{s+2}) / 6 = t(s dt); column j <-> Q_{j+3}.
  // Fixed points move to the right-hand side. The normal matrix is pentadiagonal.
  const int rows = m - 1;
  std::vector<Eigen::Triplet<double>> entries;
  Eigen::MatrixXd rhs(rows, 3);
  for (int s = 1; s <= m - 1; ++s) {
    const int r = s - 1;
    Eigen::Vector3d target = 6.0 * t.position(s * b.knot_span_s);
    const std::array<std::pair<int, double>, 3> terms{{{s, 1.0}, {s + 1, 4.0}, {s + 2, 1.0}}};
    for (const auto& [q, w] : terms) {
      if (q >= kBoundaryControlPoints && q < n - kBoundaryControlPoints)
        entries.emplace_back(r, q - kBoundaryControlPoints, w);
      else
        target -= w * b.control_points[static_cast<std::size_t>(q)];
    }
    rhs.row(r) = target.transpose();
  }
  Eigen::SparseMatrix<double> a(rows, free);
  a.setFromTriplets(entries.begin(), entries.end());
  const Eigen::SparseMatrix<double> normal = Eigen::SparseMatrix<double>(a.transpose()) * a;
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt(normal);
  if (ldlt.info() != Eigen::Success) throw std::runtime_error("fitUniformBspline: normal equations not SPD");
  const Eigen::MatrixXd x = ldlt.solve(Eigen::MatrixXd(a.transpose() * rhs));
  for (int j = 0; j < free; ++j)
    b.control_points[static_cast<std::size_t>(j + kBoundaryControlPoints)] = x.row(j).transpose();
  return b;
}

core::PiecewiseTrajectory toPiecewiseTrajectory(const UniformBspline& b) {
  const double dt = b.knot_span_s;
  std::vector<core::PolySegment> segments(static_cast<std::size_t>(std::max(0, b.spans())));
  for (int s = 0; s < b.spans(); ++s) {
    const auto q = [&](int k) -> const Eigen::Vector3d& { return b.control_points[static_cast<std::size_t>(s + k)]; };
    core::PolySegment& seg = segments[static_cast<std::size_t>(s)];
    seg.duration = dt;
    // Row k of the basis matrix, divided by dt^k (d/dt = (1 / dt) d/du).
    seg.coeffs.col(0) = (q(0) + 4.0 * q(1) + q(2)) / 6.0;
    seg.coeffs.col(1) = (q(2) - q(0)) / (2.0 * dt);
    seg.coeffs.col(2) = (q(0) - 2.0 * q(1) + q(2)) / (2.0 * dt * dt);
    seg.coeffs.col(3) = (q(3) - 3.0 * q(2) + 3.0 * q(1) - q(0)) / (6.0 * dt * dt * dt);
  }
  return core::PiecewiseTrajectory(std::move(segments));
}

}  // namespace ompl_kino_ro::optimization::detail
