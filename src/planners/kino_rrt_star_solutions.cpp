// KinoRRTstar: what reaches the ProblemDefinition. Every tree improvement is checked independently
// (evaluation::TrajectoryValidator against the problem's limits, start and goal states) before it
// is published as exact, so a caller or callback never sees an unchecked exact path. After the
// search: the optional refiner within its budget, checked the same way, then the status.
#include <ompl/base/ProblemDefinition.h>
#include <ompl/util/Console.h>
#include <algorithm>
#include <chrono>
#include <limits>

#include "ompl_kino_ro/adapters/time_jerk_objective.h"
#include "ompl_kino_ro/adapters/trajectory_path.h"
#include "ompl_kino_ro/dynamics/trajectory_cost.h"
#include "ompl_kino_ro/evaluation/trajectory_validator.h"
#include "ompl_kino_ro/optimization/proposed_refiner.h"
#include "ompl_kino_ro/planners/kino_rrt_star.h"
#include "planners/edge_connector.h"
#include "planners/kino_tree.h"
#include "planners/planner_support.h"

namespace ompl_kino_ro::planners {

namespace ob = ::ompl::base;
namespace oc = ::ompl::control;

namespace {
double secondsSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}
}  // namespace

double KinoRRTstar::elapsed() const { return secondsSince(solve_start_); }

bool KinoRRTstar::roBudgetOnWorkClock() const {
  return options_.budget.deterministic || options_.regional.budget_clock != "wall";
}

bool KinoRRTstar::searchBudgetLeft(const ob::PlannerTerminationCondition& ptc) {
  if (tree_->size() >= static_cast<std::size_t>(options_.max_tree_size)) return false;
  if (options_.budget.max_iterations > 0 && stats_.iterations >= options_.budget.max_iterations) {
    stats_.stopped_by_iterations = true;
    return false;
  }
  return !ptc;
}

bool KinoRRTstar::stopRequested() const { return ptc_ && (*ptc_)(); }

TreeNode* KinoRRTstar::bestGoal() const {
  TreeNode* best = nullptr;
  for (const GoalTarget& g : goals_)
    if (g.node && (!best || g.node->cost < best->cost)) best = g.node;
  return best;
}

bool KinoRRTstar::passesCheck(const core::PiecewiseTrajectory& t, const dynamics::KinoState& start,
                              const dynamics::KinoState& goal) {
  const auto t0 = std::chrono::steady_clock::now();
  const evaluation::ValidationReport report = validator_->validate(t, start, goal);
  stats_.validation_time_s += secondsSince(t0);
  ++stats_.checks;
  if (!report.valid) {
    ++stats_.checks_failed;
    stats_.validation_message = report.message;
  }
  return report.valid;
}

void KinoRRTstar::publish(const core::PiecewiseTrajectory& t, double cost, bool approximate, double difference) {
  publishTrajectory(pdef_, si_, getName(), {rho_, objective_}, t, cost, approximate, difference);
}

void KinoRRTstar::reportIntermediate(const TreeNode* goal) {
  // OMPL's intermediate-solution report (specs_.canReportIntermediateSolutions): the tree states
  // from the root to the goal, in that order, and the tree cost.
  if (const auto& report = pdef_->getIntermediateSolutionCallback()) {
    std::vector<const ob::State*> states;
    for (const TreeNode* n = goal; n; n = n->parent) states.push_back(n->state);
    std::reverse(states.begin(), states.end());
    report(this, states, ob::Cost(goal->cost));
  }
}

void KinoRRTstar::publishIfImproved() {
  const TreeNode* g = bestGoal();
  if (!g || !(g->cost < published_cost_ - 1e-9 * std::max(1.0, g->cost))) return;
  published_cost_ = g->cost;  // checked once, whatever the verdict
  if (stats_.first_solution_time_s < 0) {
    stats_.first_solution_time_s = elapsed();
    stats_.first_solution_cost = g->cost;
  }
  core::PiecewiseTrajectory t = tree_->trajectoryTo(g);
  const TreeNode* root = g;
  while (root->parent) root = root->parent;
  if (!passesCheck(t, root->x, g->x)) {
    OMPL_ERROR("%s: a tree solution failed the independent check (%s); not published", getName().c_str(),
               stats_.validation_message.c_str());
    return;
  }
  checked_ = std::move(t);
  checked_cost_ = g->cost;
  checked_start_ = root->x;
  checked_goal_ = g->x;
  best_cost_ = g->cost;
  ++stats_.improvements;
  if (stats_.first_exact_solution_time_s < 0) stats_.first_exact_solution_time_s = elapsed();
  ro_path_edges_ = regionalEdgesOnPath(g);
  publish(checked_, g->cost, false, 0.0);
  reportIntermediate(g);
}

void KinoRRTstar::refineFrontEnd() {
  const auto t0 = std::chrono::steady_clock::now();
  optimization::ProposedRefinerOptions refiner_options;
  refiner_options.clearance = options_.refine_clearance;
  const optimization::ProposedRefiner refiner(world_, limits_, rho_, refiner_options);
  std::function<bool()> stop;  // deterministic mode: the refiner's QP solve cap alone
  if (!options_.budget.deterministic) {
    const double budget_s = options_.budget.refine_time_s;
    stop = [t0, budget_s] { return secondsSince(t0) > budget_s; };
  }
  const optimization::RefineResult rr = refiner.refine(front_end_, stop);
  stats_.refine_time_s = secondsSince(t0);
  stats_.refine_status = optimization::toString(rr.status);
  stats_.clearance = rr.clearance;
  if (!rr.success) return;
  if (!passesCheck(rr.trajectory, checked_start_, checked_goal_)) {
    OMPL_INFORM("%s: refined trajectory rejected by the independent check (%s); returning the front-end one",
                getName().c_str(), stats_.validation_message.c_str());
    return;
  }
  pdef_->clearSolutionPaths();
  publish(rr.trajectory, dynamics::trajectoryCost(rr.trajectory, rho_), false, 0.0);
  solution_ = rr.trajectory;
  stats_.refined = true;
}

ob::PlannerStatus KinoRRTstar::finish() {
  const auto search_end = std::chrono::steady_clock::now();
  ob::PlannerStatus status = ob::PlannerStatus::TIMEOUT;
  if (!checked_.empty()) {
    // Already checked and published when the tree found it.
    front_end_ = checked_;
    stats_.front_end_cost = checked_cost_;
    stats_.ro_path_edges = ro_path_edges_;
    solution_ = checked_;
    stats_.validated = true;
    if (options_.refine) refineFrontEnd();
    status = ob::PlannerStatus::EXACT_SOLUTION;
  } else if (closest_ && closest_->parent) {
    const core::PiecewiseTrajectory t = tree_->trajectoryTo(closest_);
    publish(t, closest_->cost, true, closest_distance_);
    solution_ = t;
    status = ob::PlannerStatus::APPROXIMATE_SOLUTION;
  }
  stats_.finish_time_s = secondsSince(search_end);
  stats_.solve_time_s = elapsed();
  return status;
}

}  // namespace ompl_kino_ro::planners
