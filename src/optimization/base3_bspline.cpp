#include "ompl_kino_ro/optimization/base3_bspline.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "ompl_kino_ro/dynamics/derivative_limits.h"
#include "optimization/bspline_cost.h"
#include "optimization/bspline_lbfgs.h"
#include "optimization/clearance_field.h"
#include "optimization/refine_support.h"
#include "optimization/uniform_bspline.h"

namespace ompl_kino_ro::optimization {
namespace {

// End states must match the front-end's to this (m, m/s, m/s^2): they hold by construction, up to
// the rounding of the control-point formulas.
constexpr double kEndStateTolerance = 1e-6;

bool endStatesMatch(const core::PiecewiseTrajectory& t, const dynamics::KinoState& start,
                    const dynamics::KinoState& end) {
  const dynamics::KinoState a = dynamics::stateAt(t.segments().front(), 0.0);
  const dynamics::KinoState b = dynamics::stateAt(t.segments().back(), t.segments().back().duration);
  return dynamics::statesClose(a, start, kEndStateTolerance) && dynamics::statesClose(b, end, kEndStateTolerance);
}

}  // namespace

void Base3Options::validate() const {
  auto positive = [](double v) { return v > 0.0 && std::isfinite(v); };
  auto nonNegative = [](double v) { return v >= 0.0 && std::isfinite(v); };
  if (!positive(control_point_spacing_m) || !positive(field_resolution_m) || !positive(variable_box_m))
    throw std::invalid_argument(
        "Base3Refiner: control_point_spacing_m, field_resolution_m and variable_box_m must be finite and > 0");
  if (!positive(smoothness_weight) || !nonNegative(distance_weight) || !nonNegative(feasibility_weight))
    throw std::invalid_argument("Base3Refiner: need smoothness_weight > 0, distance and feasibility weights >= 0");
  if (!nonNegative(clearance_threshold_m))
    throw std::invalid_argument("Base3Refiner: clearance_threshold_m must be finite and >= 0");
  if (!nonNegative(max_time_s) || !nonNegative(xtol_rel))
    throw std::invalid_argument("Base3Refiner: max_time_s and xtol_rel must be finite and >= 0");
  if (!(reallocation_margin >= 1.0) || !std::isfinite(reallocation_margin))
    throw std::invalid_argument("Base3Refiner: reallocation_margin must be finite and >= 1");
  if (lbfgs_memory < 0) throw std::invalid_argument("Base3Refiner: lbfgs_memory must be >= 0");
  if (field_max_vertices < 8) throw std::invalid_argument("Base3Refiner: field_max_vertices must be >= 8");
  if (max_evaluations < 1) throw std::invalid_argument("Base3Refiner: max_evaluations must be >= 1");
  if (max_reallocations < 0) throw std::invalid_argument("Base3Refiner: max_reallocations must be >= 0");
  if (!(max_duration_ratio > 1.0) || !std::isfinite(max_duration_ratio))
    throw std::invalid_argument("Base3Refiner: max_duration_ratio must be finite and > 1");
}

Base3Refiner::Base3Refiner(std::shared_ptr<const collision::World> world, const dynamics::DynamicLimits& limits,
                           double rho, const Base3Options& options)
    : world_(std::move(world)),
      checker_((checkRefinerArguments("Base3Refiner", world_, limits, rho), options.validate(), world_)),
      limits_(limits),
      options_(options),
      field_(detail::ClearanceField::shared(world_, options.field_resolution_m, options.field_max_vertices)) {}

Base3Refiner::~Base3Refiner() = default;

std::string Base3Refiner::name() const { return "Base3"; }

double Base3Refiner::distanceFieldTimeS() const { return field_->buildTimeS(); }

RefineResult Base3Refiner::refine(const core::PiecewiseTrajectory& front_end) const {
  const RefineClock clock;
  const Base3Options& o = options_;
  RefineResult result;
  result.trajectory = front_end;
  result.distance_field_time_s = field_->buildTimeS();
  auto finish = [&]() {
    clock.stop(result);
    return result;
  };
  result.status = checkRefineInput(front_end);
  // One segment is fine here: the spline has free control points whatever the input's segments.
  if (result.status == RefineStatus::kTooFewSegments) result.status = RefineStatus::kSuccess;
  if (result.status != RefineStatus::kSuccess) return finish();

  const auto& segs = front_end.segments();
  const dynamics::KinoState start = dynamics::stateAt(segs.front(), 0.0);
  const dynamics::KinoState end = dynamics::stateAt(segs.back(), segs.back().duration);
  const double duration = front_end.duration();
  const double span_limit_s = o.control_point_spacing_m / limits_.v_max;
  const int spans = std::max(detail::kMinSpans, static_cast<int>(std::floor(duration / span_limit_s)) + 1);
  detail::UniformBspline spline = detail::fitUniformBspline(front_end, spans);

  detail::BsplineCostParams params;
  params.smoothness_weight = o.smoothness_weight;
  params.distance_weight = o.distance_weight;
  params.feasibility_weight = o.feasibility_weight;
  params.clearance_threshold_m = o.clearance_threshold_m;
  params.v_max = limits_.v_max;
  params.a_max = limits_.a_max;
  const detail::BsplineCost cost(*field_, params);
  detail::LbfgsLimits lbfgs;
  lbfgs.max_evaluations = o.max_evaluations;
  lbfgs.max_time_s = o.max_time_s;
  lbfgs.xtol_rel = o.xtol_rel;
  lbfgs.variable_box_m = o.variable_box_m;
  lbfgs.memory = o.lbfgs_memory;

  bool reshaped = true;  // the curve (not only its timing) changed since the last collision check
  for (int reallocation = 0;; ++reallocation) {
    detail::LbfgsRun run;
    if (reshaped) {
      run = detail::minimizeControlPoints(spline, cost, world_->bounds(), lbfgs);
      result.iterations += run.evaluations;
    }
    const core::PiecewiseTrajectory candidate = detail::toPiecewiseTrajectory(spline);
    // After a pure knot-span change the same control points trace the same curve (to rounding):
    // its collision check stands.
    if (reshaped && !checker_.isFree(candidate)) {
      // The method has no collision recovery: a colliding optimum is a failure.
      result.status = run.stop == detail::LbfgsStop::kConverged ? RefineStatus::kNoImprovement
                      : run.stop == detail::LbfgsStop::kBudget  ? RefineStatus::kMaxIterations
                                                                : RefineStatus::kSolveFailed;
      return finish();
    }
    if (dynamics::withinLimits(candidate, limits_)) {
      if (!endStatesMatch(candidate, start, end)) {
        result.status = RefineStatus::kSolveFailed;
        return finish();
      }
      result.success = true;
      result.status = RefineStatus::kSuccess;
      result.enlargements = reallocation;
      result.trajectory = candidate;
      return finish();
    }
    const dynamics::SegmentMaxima m = dynamics::trajectoryMaxima(candidate);
    // Time reallocation: the uniform span grows by the factor that brings the worst derivative to
    // its limit (v ~ 1/k, a ~ 1/k^2, j ~ 1/k^3 for the same control points).
    const double ratio =
        o.reallocation_margin * std::max({m.max_speed / limits_.v_max, std::sqrt(m.max_acc / limits_.a_max),
                                          std::cbrt(m.max_jerk / limits_.j_max), 1.0});
    const double next_span = spline.knot_span_s * ratio;
    if (reallocation >= o.max_reallocations || spline.spans() * next_span > o.max_duration_ratio * duration) {
      result.status = RefineStatus::kLimitsNotMet;
      return finish();
    }
    spline.knot_span_s = next_span;
    // The end control points depend on the span unless the ends are at rest; if they moved, the
    // curve changed near the ends and the free points are re-optimized for it.
    reshaped = detail::imposeEndStates(spline, start, end) > 0.0;
  }
}

}  // namespace ompl_kino_ro::optimization
