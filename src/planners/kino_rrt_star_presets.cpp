// KinoRRTstar's presets: "default" and "paper" (the authors' benchmark front end,
// docs/reference.md §2, §3.6, §3.8, §5.1).
#include <stdexcept>

#include "ompl_kino_ro/planners/kino_rrt_star_options.h"

namespace ompl_kino_ro::planners {

namespace {

// The authors' paper-version benchmark launch file (docs/reference.md §3.8).
constexpr double kPaperLateralSigmaM = 4.5, kPaperVerticalSigmaM = 1.0;
constexpr double kPaperNearCostBoundS = 4.0;
// Their ball radius at R = 4 (docs/reference.md §2): ~29.9 m from the scaled controllability Gramian.
constexpr double kPaperBallRadiusM = 29.9;
// Their regional optimizer makes at most max_iter_times - 1 = 29 solves (docs/reference.md §7.6).
constexpr int kPaperRoSolves = 29;
// NeedOptimize's progress test of the paper's version (docs/reference.md §3.6).
constexpr double kPaperMinProgressM = 3.0;

// The options a preset covers, copied from `from` into `to`.
void copyCovered(const KinoRRTstarOptions& from, KinoRRTstarOptions& to) {
  to.sampler = from.sampler;
  to.near_cost_bound_s = from.near_cost_bound_s;
  to.max_near_candidates = from.max_near_candidates;
  to.near_ball_radius_m = from.near_ball_radius_m;
  to.near_log_factor = from.near_log_factor;
  to.rewire_goal = from.rewire_goal;
  to.solution_sampler = from.solution_sampler;
  to.shortcut = from.shortcut;
  to.time_enlargement = from.time_enlargement;
  to.rewire = from.rewire;
  const bool enabled = to.regional.enabled;
  to.regional = from.regional;
  to.regional.enabled = enabled;
}

KinoRRTstarOptions paperPreset() {
  KinoRRTstarOptions o;
  o.sampler.uniform_fraction = 0.0;  // every sample from the guide
  o.sampler.speed_mean = 4.0;
  o.sampler.speed_sigma = 1.5;
  o.sampler.lateral_sigma = kPaperLateralSigmaM;
  o.sampler.vertical_sigma = kPaperVerticalSigmaM;
  o.sampler.heading_sigma = 0.3;
  o.sampler.frontier_fraction = 0.0;  // no frontier window
  // None of the convergence additions (docs/planner.md § Convergence): their speed prior only, no
  // informed full-state samples, no shortcutting, no log-growing near sets (balls instead), no
  // goal retry on rewire.
  o.sampler.fast_speed_fraction = 0.0;
  o.solution_sampler.fraction = 0.0;
  o.shortcut.fraction = 0.0;
  o.near_log_factor = 0.0;
  o.rewire_goal = false;
  o.near_cost_bound_s = kPaperNearCostBoundS;
  o.near_ball_radius_m = kPaperBallRadiusM;
  o.time_enlargement = false;      // their steer drops an edge over the limits (docs/reference.md §1.6)
  o.regional.max_attempts = 0;     // every eligible candidate until the first success
  o.regional.time_fraction = 1.0;  // no RO budget
  o.regional.budget_adapts = false;
  o.regional.gates.min_progress_m = kPaperMinProgressM;
  o.regional.goal_uses_gates = false;
  o.regional.optimizer.loop.max_iterations = kPaperRoSolves;
  o.regional.method = "paper";
  return o;
}

}  // namespace

const std::vector<std::string>& presetNames() {
  static const std::vector<std::string> names = {"default", "paper"};
  return names;
}

void applyPreset(KinoRRTstarOptions& options) {
  if (options.preset == "default")
    copyCovered(KinoRRTstarOptions{}, options);
  else if (options.preset == "paper")
    copyCovered(paperPreset(), options);
  else
    throw std::invalid_argument("KinoRRTstar: unknown preset \"" + options.preset + "\" (default, paper)");
}

}  // namespace ompl_kino_ro::planners
