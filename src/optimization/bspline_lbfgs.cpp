#include "optimization/bspline_lbfgs.h"

#include <nlopt.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <vector>

namespace ompl_kino_ro::optimization::detail {
namespace {

constexpr std::size_t kFirstFree = kBoundaryControlPoints;
// Free control points stay this far (m) inside the bounds. The curve lies in the convex hull of
// its control points, but a curve running along a face with its points exactly on it evaluates a
// rounding error outside (seen: z = -1e-19 on the floor), which the bounds test rejects.
constexpr double kInsideBoundsM = 1e-3;

struct Objective {
  const BsplineCost* cost;
  UniformBspline* spline;  // scratch: the free points are overwritten with x on every evaluation
  std::vector<Eigen::Vector3d> gradient;
  int evaluations = 0;
  bool non_finite = false;
  nlopt_opt opt = nullptr;
};

double objective(unsigned n, const double* x, double* grad, void* data) {
  auto& o = *static_cast<Objective*>(data);
  ++o.evaluations;
  std::vector<Eigen::Vector3d>& q = o.spline->control_points;
  for (unsigned k = 0; k < n / 3; ++k) q[kFirstFree + k] = Eigen::Vector3d(x[3 * k], x[3 * k + 1], x[3 * k + 2]);
  const double f = o.cost->evaluate(q, o.spline->knot_span_s, grad ? &o.gradient : nullptr);
  if (grad)
    for (unsigned k = 0; k < n / 3; ++k)
      for (int a = 0; a < 3; ++a) grad[3 * k + static_cast<unsigned>(a)] = o.gradient[kFirstFree + k](a);
  if (!std::isfinite(f)) {
    o.non_finite = true;
    nlopt_force_stop(o.opt);
  }
  return f;
}

}  // namespace

LbfgsRun minimizeControlPoints(UniformBspline& b, const BsplineCost& cost, const collision::Bounds& bounds,
                               const LbfgsLimits& limits) {
  LbfgsRun run;
  const std::size_t points = b.control_points.size() - 2 * kBoundaryControlPoints;
  const unsigned n = static_cast<unsigned>(3 * points);
  std::vector<double> x(n), lower(n), upper(n);
  const Eigen::Vector3d inner_min = bounds.min.array() + kInsideBoundsM;
  const Eigen::Vector3d inner_max = (bounds.max.array() - kInsideBoundsM).max(inner_min.array());
  for (std::size_t k = 0; k < points; ++k) {
    Eigen::Vector3d& q = b.control_points[kFirstFree + k];
    q = q.cwiseMax(inner_min).cwiseMin(inner_max);
    for (int a = 0; a < 3; ++a) {
      const std::size_t i = 3 * k + static_cast<std::size_t>(a);
      x[i] = q(a);
      lower[i] = std::max(inner_min(a), q(a) - limits.variable_box_m);
      upper[i] = std::min(inner_max(a), q(a) + limits.variable_box_m);
    }
  }
  const std::vector<double> start = x;
  run.cost_before = cost.evaluate(b.control_points, b.knot_span_s, nullptr);

  const std::unique_ptr<nlopt_opt_s, void (*)(nlopt_opt)> opt(nlopt_create(NLOPT_LD_LBFGS, n), nlopt_destroy);
  Objective o{&cost, &b, {}, 0, false, opt.get()};
  double f = run.cost_before;
  nlopt_result r = NLOPT_FAILURE;
  if (opt && nlopt_set_min_objective(opt.get(), objective, &o) == NLOPT_SUCCESS &&
      nlopt_set_lower_bounds(opt.get(), lower.data()) == NLOPT_SUCCESS &&
      nlopt_set_upper_bounds(opt.get(), upper.data()) == NLOPT_SUCCESS &&
      nlopt_set_maxeval(opt.get(), limits.max_evaluations) == NLOPT_SUCCESS &&
      nlopt_set_maxtime(opt.get(), limits.max_time_s) == NLOPT_SUCCESS &&
      nlopt_set_xtol_rel(opt.get(), limits.xtol_rel) == NLOPT_SUCCESS &&
      nlopt_set_vector_storage(opt.get(), static_cast<unsigned>(limits.memory)) == NLOPT_SUCCESS)
    r = nlopt_optimize(opt.get(), x.data(), &f);
  run.evaluations = o.evaluations;

  const bool finite = std::all_of(x.begin(), x.end(), [](double v) { return std::isfinite(v); }) && std::isfinite(f);
  if (o.non_finite || !finite)
    run.stop = LbfgsStop::kFailed;
  else if (r == NLOPT_MAXEVAL_REACHED || r == NLOPT_MAXTIME_REACHED)
    run.stop = LbfgsStop::kBudget;
  else if (r > 0 || r == NLOPT_ROUNDOFF_LIMITED)
    run.stop = LbfgsStop::kConverged;
  else
    run.stop = LbfgsStop::kFailed;
  const std::vector<double>& keep = finite ? x : start;
  for (std::size_t k = 0; k < points; ++k)
    b.control_points[kFirstFree + k] = Eigen::Vector3d(keep[3 * k], keep[3 * k + 1], keep[3 * k + 2]);
  run.cost_after = cost.evaluate(b.control_points, b.knot_span_s, nullptr);
  return run;
}

}  // namespace ompl_kino_ro::optimization::detail
