#pragma once
// Internal (Base 3): one NLopt L-BFGS (NLOPT_LD_LBFGS) run on the free control points of a uniform
// B-spline (all but the first and last three, which the end states fix), with the cost of
// bspline_cost.h and its exact gradient.

#include "ompl_kino_ro/collision/world.h"
#include "optimization/bspline_cost.h"
#include "optimization/uniform_bspline.h"

namespace ompl_kino_ro::optimization::detail {

struct LbfgsLimits {
  int max_evaluations = 300;
  double max_time_s = 0.0;  ///< 0 = no cap
  double xtol_rel = 1e-4;
  double variable_box_m = 10.0;  ///< per-axis move allowed around the starting point
  /// L-BFGS memory (stored correction pairs). 0 = NLopt's heuristic, which for these sizes is
  /// max_evaluations pairs: megabytes allocated and cleared on every run.
  int memory = 10;
};

enum class LbfgsStop {
  kConverged,  ///< a tolerance was met (or round-off stopped progress at a minimum)
  kBudget,     ///< max_evaluations or max_time_s reached
  kFailed,     ///< NLopt reported an error, or the cost became non-finite
};

struct LbfgsRun {
  LbfgsStop stop = LbfgsStop::kFailed;
  int evaluations = 0;
  double cost_before = 0.0, cost_after = 0.0;
};

/// Minimizes `cost` over the free control points of `b` in place, each coordinate kept within
/// variable_box_m of its starting value and 1 mm inside `bounds` (a starting value outside is
/// clamped first). On kFailed `b` holds the best point NLopt reported, if finite, else its
/// starting value.
LbfgsRun minimizeControlPoints(UniformBspline& b, const BsplineCost& cost, const collision::Bounds& bounds,
                               const LbfgsLimits& limits);

}  // namespace ompl_kino_ro::optimization::detail
