#include "optimization/bspline_cost.h"

#include "optimization/uniform_bspline.h"

namespace ompl_kino_ro::optimization::detail {

double BsplineCost::evaluate(const std::vector<Eigen::Vector3d>& q, double dt_s,
                             std::vector<Eigen::Vector3d>* gradient) const {
  if (gradient) gradient->assign(q.size(), Eigen::Vector3d::Zero());
  return smoothness(q, p_.smoothness_weight, gradient) + clearancePenalty(q, p_.distance_weight, gradient) +
         feasibility(q, dt_s, p_.feasibility_weight, gradient);
}

double BsplineCost::smoothness(const std::vector<Eigen::Vector3d>& q, double weight,
                               std::vector<Eigen::Vector3d>* gradient) {
  double f = 0.0;
  for (std::size_t i = 0; i + 3 < q.size(); ++i) {
    const Eigen::Vector3d d3 = q[i + 3] - 3.0 * q[i + 2] + 3.0 * q[i + 1] - q[i];
    f += d3.squaredNorm();
    if (gradient) {
      const Eigen::Vector3d g = 2.0 * weight * d3;
      (*gradient)[i] -= g;
      (*gradient)[i + 1] += 3.0 * g;
      (*gradient)[i + 2] -= 3.0 * g;
      (*gradient)[i + 3] += g;
    }
  }
  return weight * f;
}

double BsplineCost::clearancePenalty(const std::vector<Eigen::Vector3d>& q, double weight,
                                     std::vector<Eigen::Vector3d>* gradient) const {
  double f = 0.0;
  Eigen::Vector3d grad_c;
  const std::size_t end = q.size() >= kBoundaryControlPoints ? q.size() - kBoundaryControlPoints : 0;
  for (std::size_t i = kBoundaryControlPoints; i < end; ++i) {
    const double e = field_.value(q[i], gradient ? &grad_c : nullptr) - p_.clearance_threshold_m;
    if (e >= 0.0) continue;
    f += e * e;
    if (gradient) (*gradient)[i] += 2.0 * weight * e * grad_c;
  }
  return weight * f;
}

double BsplineCost::feasibility(const std::vector<Eigen::Vector3d>& q, double dt_s, double weight,
                                std::vector<Eigen::Vector3d>* gradient) const {
  double f = 0.0;
  const double inv_dt = 1.0 / dt_s, inv_dt2 = inv_dt * inv_dt;
  const double v2 = p_.v_max * p_.v_max, a2 = p_.a_max * p_.a_max;
  for (std::size_t i = 0; i + 1 < q.size(); ++i) {
    const Eigen::Vector3d v = (q[i + 1] - q[i]) * inv_dt;
    const double e = v.squaredNorm() - v2;
    if (e <= 0.0) continue;
    f += e * e;
    if (gradient) {  // d(e^2)/dQ_{i+1} = 2 e * 2 v / dt
      const Eigen::Vector3d g = 4.0 * weight * e * inv_dt * v;
      (*gradient)[i] -= g;
      (*gradient)[i + 1] += g;
    }
  }
  for (std::size_t i = 0; i + 2 < q.size(); ++i) {
    const Eigen::Vector3d a = (q[i + 2] - 2.0 * q[i + 1] + q[i]) * inv_dt2;
    const double e = a.squaredNorm() - a2;
    if (e <= 0.0) continue;
    f += e * e;
    if (gradient) {  // d(e^2)/dQ_{i+2} = 2 e * 2 a / dt^2
      const Eigen::Vector3d g = 4.0 * weight * e * inv_dt2 * a;
      (*gradient)[i] += g;
      (*gradient)[i + 1] -= 2.0 * g;
      (*gradient)[i + 2] += g;
    }
  }
  return weight * f;
}

}  // namespace ompl_kino_ro::optimization::detail
