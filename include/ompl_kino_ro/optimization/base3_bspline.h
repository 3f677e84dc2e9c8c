#pragma once
// Back-end baseline "Base 3" (paper §IV-D, Table II): Zhou et al.'s B-spline optimization
// (Fast-Planner's back-end) on the front-end trajectory.
//
// 1. A uniform cubic B-spline over the front-end's duration T: knot span
//    dt = T / (floor(T / (spacing / v_max)) + 1) (at least 4 spans), the first and last three
//    control points fixed by the front-end's start and end p, v, a (exactly), the others fitted by
//    least squares to the front-end's positions at the knots.
// 2. NLopt L-BFGS on the free control points minimizes smoothness + clearance penalty + feasibility
//    penalty (bspline_cost.h), the clearance read by trilinear interpolation from a signed distance
//    field of the robot's collision region built once per world on a grid (clearance_field.h; its
//    build time is reported on its own, `distance_field_time_s`), within an evaluation and a time
//    budget; each control point may move at most `variable_box_m` and stays inside the bounds.
// 3. The spline becomes one cubic PolySegment per span. A collision (TrajectoryChecker, exact) is
//    a failure. A trajectory over the limits (exact maxima) gets its knot span scaled by
//    margin x max(v / v_max, sqrt(a / a_max), cbrt(j / j_max)) and the end control points re-fixed
//    for the new span; if that moved them (ends not at rest), the free points are re-optimized
//    (warm-started) and the curve checked again, else the curve is the same, only slower, and only
//    the limits are re-checked. At most `max_reallocations` times and never past
//    `max_duration_ratio` x T: then it fails.
// Success = collision-free, within the limits and the end states equal to the front-end's. On
// failure the result holds the input unchanged. RefineResult::iterations counts objective
// evaluations (NLopt), summed over the reallocations.
//
// @par External documentation
// B. Zhou, F. Gao, L. Wang, C. Liu, S. Shen, "Robust and Efficient Quadrotor Trajectory Generation
// for Fast Autonomous Flight", RA-L 2019; S. G. Johnson, "The NLopt nonlinear-optimization
// package"; and the paper of this project, §IV-D.

#include <cstddef>
#include <memory>
#include <string>

#include "ompl_kino_ro/collision/trajectory_checker.h"
#include "ompl_kino_ro/collision/world.h"
#include "ompl_kino_ro/dynamics/triple_integrator.h"
#include "ompl_kino_ro/optimization/refine_result.h"
#include "ompl_kino_ro/optimization/trajectory_refiner.h"

namespace ompl_kino_ro::optimization {

namespace detail {
class ClearanceField;
}

struct Base3Options {
  /// Control-point spacing (m) at full speed: the knot span is at most spacing / v_max.
  double control_point_spacing_m = 0.5;
  double smoothness_weight = 10.0;   ///< λ1 (on the control points' third differences)
  double distance_weight = 5.0;      ///< λ2 (clearance penalty)
  double feasibility_weight = 1e-5;  ///< λ3 (velocity and acceleration penalty)
  /// The clearance penalty acts where the clearance (distance minus robot radius) is below this
  /// (m). 0.1 m with our 0.3 m robot radius = the reference's 0.4 m obstacle distance.
  double clearance_threshold_m = 0.1;
  double field_resolution_m = 0.1;              ///< vertex spacing of the distance field (m)
  std::size_t field_max_vertices = 30'000'000;  ///< coarser spacing beyond this (4 bytes each)
  int max_evaluations = 300;                    ///< objective evaluations per L-BFGS run
  /// Wall-time cap (s) per L-BFGS run; 0 = none. The reference uses 1 ms.
  double max_time_s = 0.0;
  double xtol_rel = 1e-4;  ///< L-BFGS relative step tolerance
  /// L-BFGS memory (correction pairs); 0 = NLopt's default heuristic (for these problem sizes as
  /// many pairs as max_evaluations, megabytes cleared per run, which only costs time here).
  int lbfgs_memory = 10;
  double variable_box_m = 10.0;       ///< a control point moves at most this far per axis (m)
  int max_reallocations = 2;          ///< knot-span enlargements at most
  double max_duration_ratio = 3.0;    ///< fail beyond this many times the front-end duration
  double reallocation_margin = 1.01;  ///< extra factor on each enlargement (>= 1)

  /// Throws std::invalid_argument naming the first option out of its range.
  void validate() const;
};

class Base3Refiner : public TrajectoryRefiner {
 public:
  /// Builds (or shares) the world's distance field: this is where its build time goes. Throws
  /// std::invalid_argument on a null world, invalid limits, rho <= 0 or invalid options.
  Base3Refiner(std::shared_ptr<const collision::World> world, const dynamics::DynamicLimits& limits, double rho,
               const Base3Options& options = {});
  ~Base3Refiner();

  /// Thread-safe (const, no shared scratch).
  RefineResult refine(const core::PiecewiseTrajectory& front_end) const override;
  std::string name() const override;
  const Base3Options& options() const { return options_; }
  /// Wall time (s) the distance field took to build (also in every RefineResult).
  double distanceFieldTimeS() const;

 private:
  std::shared_ptr<const collision::World> world_;
  collision::TrajectoryChecker checker_;
  dynamics::DynamicLimits limits_;
  Base3Options options_;
  std::shared_ptr<const detail::ClearanceField> field_;
};

}  // namespace ompl_kino_ro::optimization
