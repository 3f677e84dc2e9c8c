// KinoFMTstar: the solve loop, its batches of samples from KinoRRTstar's guide-biased sampler (the
// dynamic programming over them is in kino_fmt_star_batch.cpp), then the independent check and
// what reaches the ProblemDefinition.
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/goals/GoalSampleableRegion.h>
#include <ompl/util/Console.h>
#include <algorithm>
#include <cmath>

#include "ompl_kino_ro/adapters/triple_integrator_state_space.h"
#include "ompl_kino_ro/evaluation/trajectory_validator.h"
#include "ompl_kino_ro/planners/kino_fmt_star.h"
#include "planners/edge_connector.h"
#include "planners/guide_path.h"
#include "planners/guide_sampler.h"
#include "planners/kino_fmt_star_batch.h"
#include "planners/planner_support.h"

namespace ompl_kino_ro::planners {

namespace ob = ::ompl::base;

double KinoFMTstar::elapsed() const { return std::chrono::duration<double>(Clock::now() - solve_start_).count(); }

ob::PlannerStatus KinoFMTstar::solve(const ob::PlannerTerminationCondition& ptc) {
  checkValidity();
  solve_start_ = Clock::now();
  ob::PlannerStatus status;
  if (!initialize(ptc, status)) return status;
  bool solved = false;
  while (!solved && !ptc()) {
    // The first batch has batchSize() samples; each failed batch grows by as many as drawn so far
    // (its tree is kept), so few growths reach any density.
    std::size_t n = samples_.empty() ? batchSize() : std::max(batchSize(), samples_.size());
    if (options_.max_samples > 0) {
      if (stats_.samples >= options_.max_samples) {
        stats_.stopped_by_samples = true;
        break;
      }
      n = std::min<std::size_t>(n, options_.max_samples - stats_.samples);
    }
    const auto sampling_start = Clock::now();
    drawSamples(n, ptc);
    stats_.sample_time_s += std::chrono::duration<double>(Clock::now() - sampling_start).count();
    if (ptc()) break;
    ++stats_.batches;
    batches_count_ = stats_.batches;
    growBatch();
    solved = runBatch(ptc);
    OMPL_INFORM("%s: batch %lu over %zu samples: %s (%zu states connected, closest %.2f from the goal)",
                getName().c_str(), stats_.batches, samples_.size(), solved ? "reached the goal" : "no solution",
                batch_->tree.size(), batch_->closest_distance);
  }
  const EdgeCounters& c = connector_->counters();
  stats_.steer_cost_calls = c.steer_cost_calls;
  stats_.steer_calls = c.steer_calls;
  stats_.ro_calls = c.ro_calls;
  stats_.ro_successes = c.ro_successes;
  if (batch_) stats_.tree_size = batch_->tree.size();
  return finish();
}

bool KinoFMTstar::initialize(const ob::PlannerTerminationCondition& ptc, ob::PlannerStatus& status) {
  if (!rng_seeded_) {
    rng_.seed(plannerSeed(options_.seed));  // a seed set after the last clear()
    rng_seeded_ = true;
  }
  // Every solve() starts afresh (the planner is not anytime): the problem's states, a new guide.
  freeBatch();
  starts_.clear();
  goals_.clear();
  samples_.clear();
  solution_ = {};
  stats_ = Statistics{};
  connector_->resetCounters();
  const ResolvedObjective r = resolveObjective(si_, pdef_, options_.rho);
  rho_ = r.rho;
  objective_ = r.objective;
  while (const ob::State* st = pis_.nextStart()) starts_.push_back(adapters::toKinoState(st));
  pis_.restart();  // the next solve() reads the start states again
  if (starts_.empty()) {
    OMPL_ERROR("%s: no valid start state", getName().c_str());
    status = ob::PlannerStatus::INVALID_START;
    return false;
  }
  if (!dynamic_cast<const ob::GoalSampleableRegion*>(pdef_->getGoal().get())) {
    OMPL_ERROR("%s: the goal must be a GoalState or a GoalSampleableRegion (full goal states)", getName().c_str());
    status = ob::PlannerStatus::UNRECOGNIZED_GOAL_TYPE;
    return false;
  }
  const bool count_based = options_.deterministic || options_.max_samples > 0;
  goals_ = goalStates(pis_, ptc, count_based);
  if (goals_.empty()) {
    OMPL_ERROR("%s: no valid goal state", getName().c_str());
    status = ob::PlannerStatus::INVALID_GOAL;
    return false;
  }
  const Eigen::Vector3d start = starts_.front().p, goal = goals_.front().p;
  guide_path_ = {start, goal};
  if (options_.guide) {
    GuideOptions guide = options_.guide_path;
    if (options_.deterministic) guide.max_time_s = std::numeric_limits<double>::infinity();  // expansion cap
    const GuideResult gr = findGuidePath(*world_, start, goal, guide, [&ptc] { return ptc(); });
    stats_.guide_time_s = gr.time_s;
    if (gr.found) guide_path_ = gr.waypoints;
  }
  return true;
}

std::size_t KinoFMTstar::batchSize() const {
  if (options_.batch.size > 0) return static_cast<std::size_t>(options_.batch.size);
  double length_m = 0.0;
  for (std::size_t i = 1; i < guide_path_.size(); ++i) length_m += (guide_path_[i] - guide_path_[i - 1]).norm();
  const double n = std::ceil(options_.batch.samples_per_meter * length_m);
  return static_cast<std::size_t>(std::clamp(n, static_cast<double>(options_.batch.min_auto_size),
                                             static_cast<double>(options_.batch.max_auto_size)));
}

void KinoFMTstar::drawSamples(std::size_t n, const ob::PlannerTerminationCondition& ptc) {
  // KinoRRTstar's sampler without its frontier window: a batch has no tree whose progress the
  // window could follow, so the guided samples cover the whole guide.
  GuideSamplerOptions sampler_options = options_.sampler;
  sampler_options.frontier_fraction = 0.0;
  GuideSampler sampler(world_, edge_limits_, guide_path_, sampler_options);
  constexpr std::size_t kPollPeriod = 64;  // draws between two polls of the termination condition
  for (std::size_t i = 0; i < n; ++i) {
    if (i % kPollPeriod == 0 && ptc()) return;
    dynamics::KinoState x;
    ++stats_.samples;
    if (sampler.sample(rng_, x))
      samples_.push_back(x);
    else
      ++stats_.sample_failures;
  }
  samples_count_ = stats_.samples;
}

ob::PlannerStatus KinoFMTstar::finish() {
  stats_.solve_time_s = elapsed();
  if (!batch_) return ob::PlannerStatus::TIMEOUT;
  const Batch& b = *batch_;
  if (b.goal) {
    const core::PiecewiseTrajectory t = b.tree.trajectoryTo(b.goal);
    const TreeNode* root = b.goal;
    while (root->parent) root = root->parent;
    const auto t0 = Clock::now();
    const evaluation::TrajectoryValidator validator(world_, problem_limits_);
    const evaluation::ValidationReport report = validator.validate(t, root->x, b.goal->x);
    stats_.validation_time_s = std::chrono::duration<double>(Clock::now() - t0).count();
    if (report.valid) {
      publishTrajectory(pdef_, si_, getName(), {rho_, objective_}, t, b.goal->cost, false, 0.0);
      solution_ = t;
      stats_.solution_cost = b.goal->cost;
      stats_.validated = true;
      best_cost_ = b.goal->cost;
      stats_.solve_time_s = elapsed();
      return ob::PlannerStatus::EXACT_SOLUTION;
    }
    stats_.validation_message = report.message;
    OMPL_ERROR("%s: the solution failed the independent check (%s); not reported as exact", getName().c_str(),
               report.message.c_str());
  }
  if (b.closest && b.closest->parent) {
    solution_ = b.tree.trajectoryTo(b.closest);
    stats_.solution_cost = b.closest->cost;
    publishTrajectory(pdef_, si_, getName(), {rho_, objective_}, solution_, b.closest->cost, true, b.closest_distance);
    stats_.solve_time_s = elapsed();
    return ob::PlannerStatus::APPROXIMATE_SOLUTION;
  }
  return ob::PlannerStatus::TIMEOUT;
}

}  // namespace ompl_kino_ro::planners
