// HalfSpaceCertificate: Bernstein hulls against supporting half-spaces (see the header).
#include "half_space_certificate.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "bernstein_bounds.h"

namespace ompl_kino_ro::collision::detail {

bool HalfSpaceCertificate::certifiesFree(const core::PolySegment& s, std::vector<Part>* parts) {
  if (!s.coeffs.allFinite() || !std::isfinite(s.duration) || !(s.duration >= 0.0)) return false;
  if (parts) parts->clear();
  const core::PolySegment::Coefficients scaled = normalizedCoefficients(s);
  const double r = world_.robotRadius();
  struct Span {
    double u, w;
  };
  std::array<Span, kMaxParts> stack;
  int top = 0, examined = 0;
  stack[static_cast<std::size_t>(top++)] = {0.0, 1.0};
  while (top > 0) {
    const Span span = stack[static_cast<std::size_t>(--top)];
    if (++examined > kMaxParts) return false;
    const core::PolySegment::Coefficients b = controlPoints(scaled, span.u, span.w);
    // x = the curve at the middle of the span: the Bernstein basis at 1/2 is C(5, j) / 32.
    constexpr std::array<double, 6> kMiddle{1.0 / 32, 5.0 / 32, 10.0 / 32, 10.0 / 32, 5.0 / 32, 1.0 / 32};
    Eigen::Vector3d x = Eigen::Vector3d::Zero();
    for (int j = 0; j < 6; ++j) x += kMiddle[static_cast<std::size_t>(j)] * b.col(j);
    const double rho = std::sqrt((b.colwise() - x).colwise().squaredNorm().maxCoeff());
    double bound = world_.clearanceLowerBound(x) - rho;  // the ball's
    if (!(bound > kMarginM)) {
      bound = -1.0;
      const double reach = std::min(rho + r + kReachSlackM, world_.halfSpaceRange());
      if (reach > rho + r + kMarginM) {
        if (!world_.obstacleHalfSpaces(x, reach, planes_)) return false;  // x inside an obstacle
        bound = reach - rho - r;                                          // every obstacle without a plane is farther
        for (const ObstacleHalfSpace& h : planes_) {
          // n · x - h is x's distance to the obstacle: the robot touches it at x, so no verdict.
          if (!(h.normal.dot(x) - h.offset > r + kMarginM)) return false;
          bound = std::min(bound, (h.normal.transpose() * b).minCoeff() - h.offset - r);
        }
      }
    }
    if (bound > kMarginM) {
      if (parts) parts->push_back({span.u, span.w, bound - kMarginM});
      continue;
    }
    const double mid = 0.5 * (span.u + span.w);
    if (!(mid > span.u && mid < span.w) || top + 2 > kMaxParts) return false;
    stack[static_cast<std::size_t>(top++)] = {mid, span.w};
    stack[static_cast<std::size_t>(top++)] = {span.u, mid};
  }
  return true;
}

}  // namespace ompl_kino_ro::collision::detail
