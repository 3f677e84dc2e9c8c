#pragma once
// Internal (Base 3): the soft-constrained cost of B-spline trajectory optimization on the control
// points Q_0 .. Q_{N-1} of a uniform cubic B-spline with knot span dt (uniform_bspline.h):
//
//   f = w_s f_s + w_d f_d + w_f f_f
//   f_s = sum_i |Q_{i+3} - 3 Q_{i+2} + 3 Q_{i+1} - Q_i|^2              (jerk smoothness)
//   f_d = sum_{free i} (c(Q_i) - c0)^2 for c(Q_i) < c0                (clearance penalty)
//   f_f = sum_i pos(|V_i|^2 - v_max^2)^2 + sum_i pos(|A_i|^2 - a_max^2)^2  (feasibility)
//
// with V_i = (Q_{i+1} - Q_i) / dt, A_i = (Q_{i+2} - 2 Q_{i+1} + Q_i) / dt^2 the velocity and
// acceleration control points, pos(x) = max(x, 0), c the clearance field and c0 the clearance
// threshold. The third differences are the spans' constant jerks times dt^3, so
// f_s = dt^5 * integral |j|^2 dt of the spline. Every term is C1, so L-BFGS can use the exact
// gradient. Feasibility is on the Euclidean norms (our limits), which by the convex hull property
// bounds |v(t)| and |a(t)| on the whole curve when no term is active. The clearance term covers
// the free control points only; the fixed ones (the first and last three) cannot move.
//
// @par External documentation
// B. Zhou, F. Gao, L. Wang, C. Liu, S. Shen, "Robust and Efficient Quadrotor Trajectory Generation
// for Fast Autonomous Flight", RA-L 2019, Sec. IV (smoothness, collision and feasibility costs).

#include <Eigen/Core>
#include <vector>

#include "optimization/clearance_field.h"

namespace ompl_kino_ro::optimization::detail {

struct BsplineCostParams {
  double smoothness_weight = 10.0;
  double distance_weight = 5.0;
  double feasibility_weight = 1e-5;
  double clearance_threshold_m = 0.1;  ///< c0: the clearance below which the penalty acts
  double v_max = 7.0, a_max = 5.0;     ///< m/s, m/s^2
};

class BsplineCost {
 public:
  /// `field` must outlive the cost.
  BsplineCost(const ClearanceField& field, const BsplineCostParams& params) : field_(field), p_(params) {}

  /// Total cost of the control points `q` at knot span `dt_s`; if `gradient` is non-null it is
  /// resized to q.size() and receives df/dQ_i for every control point (fixed ones included).
  double evaluate(const std::vector<Eigen::Vector3d>& q, double dt_s, std::vector<Eigen::Vector3d>* gradient) const;

  /// The single terms times `weight`, each adding weight x its gradient to `gradient` if
  /// non-null (which must have q.size() entries). Public for the gradient tests.
  static double smoothness(const std::vector<Eigen::Vector3d>& q, double weight,
                           std::vector<Eigen::Vector3d>* gradient);
  double clearancePenalty(const std::vector<Eigen::Vector3d>& q, double weight,
                          std::vector<Eigen::Vector3d>* gradient) const;
  double feasibility(const std::vector<Eigen::Vector3d>& q, double dt_s, double weight,
                     std::vector<Eigen::Vector3d>* gradient) const;

  const BsplineCostParams& params() const { return p_; }

 private:
  const ClearanceField& field_;
  BsplineCostParams p_;
};

}  // namespace ompl_kino_ro::optimization::detail
