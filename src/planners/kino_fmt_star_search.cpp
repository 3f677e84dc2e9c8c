// KinoFMTstar: the batches (samples from KinoRRTstar's guide-biased sampler) and the lazy dynamic
// programming over the cost-bounded neighbourhoods, with regional optimization of the lazily
// checked colliding edge; then the independent check and what reaches the ProblemDefinition.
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
#include "planners/near_sets.h"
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
    // The first batch has batchSize() samples; each failed batch doubles the sample set, so the
    // re-runs over all samples cost at most about twice the last one.
    std::size_t n = samples_.empty() ? batchSize() : std::max(batchSize(), samples_.size());
    if (options_.max_samples > 0) {
      if (stats_.samples >= options_.max_samples) {
        stats_.stopped_by_samples = true;
        break;
      }
      n = std::min<std::size_t>(n, options_.max_samples - stats_.samples);
    }
    drawSamples(n, ptc);
    if (ptc()) break;
    ++stats_.batches;
    batches_count_ = stats_.batches;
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

bool KinoFMTstar::runBatch(const ob::PlannerTerminationCondition& ptc) {
  freeBatch();
  const double R = rho_ * options_.near_cost_bound_s;
  const double radius_m = edge_limits_.v_max * options_.near_cost_bound_s;
  batch_ = std::make_unique<Batch>(world_->bounds(), std::max(0.5, radius_m / 4));
  Batch& b = *batch_;
  using Mark = Batch::Mark;
  b.ro_calls_at_start = connector_->counters().ro_calls;
  const auto addVertex = [&b](const dynamics::KinoState& x, bool start, bool goal) {
    Batch::Vertex v;
    v.x = x;
    v.start = start;
    v.goal = goal;
    b.index.insert(x.p, static_cast<std::uint32_t>(b.vertices.size()));
    b.vertices.push_back(std::move(v));
  };
  for (const dynamics::KinoState& s : starts_) addVertex(s, true, false);
  for (const dynamics::KinoState& s : samples_) addVertex(s, false, false);
  for (const dynamics::KinoState& g : goals_) addVertex(g, false, true);

  const auto withState = [this, &b](TreeNode* n) {
    n->state = si_->allocState();
    adapters::fromKinoState(n->x, n->state);
    double d = std::numeric_limits<double>::infinity();
    pdef_->getGoal()->isSatisfied(n->state, &d);
    if (d < b.closest_distance) {
      b.closest_distance = d;
      b.closest = n;
    }
  };
  for (std::uint32_t id = 0; id < starts_.size(); ++id) {
    Batch::Vertex& v = b.vertices[id];
    v.node = b.tree.addRoot(v.x);
    withState(v.node);
    v.mark = Mark::kOpen;
    b.open.push({0.0, id});
  }

  struct Candidate {
    std::uint32_t id;
    double bound;
  };
  const auto by_bound = [](const Candidate& a, const Candidate& c) { return a.bound < c.bound; };
  const auto K = static_cast<std::size_t>(options_.max_near_candidates);
  std::vector<Candidate> candidates;
  // The states near `center` (forward: reached from it; backward: reaching it) that pass `keep`,
  // the K with the smallest lower bound, with J* <= ρR.
  const auto near = [&](std::uint32_t center, bool forward, const auto& keep) {
    const dynamics::KinoState& c = b.vertices[center].x;
    candidates.clear();
    b.index.forEachNear(c.p, radius_m, [&](std::uint32_t id) {
      if (id == center || !keep(b.vertices[id])) return;
      const dynamics::KinoState& o = b.vertices[id].x;
      const double lb =
          forward ? edgeCostLowerBound(c, o, edge_limits_, rho_) : edgeCostLowerBound(o, c, edge_limits_, rho_);
      if (lb <= R) candidates.push_back({id, lb});
    });
    keepSmallest(candidates, K, by_bound);
    std::sort(candidates.begin(), candidates.end(), [](const Candidate& a, const Candidate& c) { return a.id < c.id; });
    std::vector<Batch::Neighbour> out;
    for (const Candidate& cand : candidates) {
      const dynamics::KinoState& o = b.vertices[cand.id].x;
      const double J = forward ? connector_->steerCost(c, o) : connector_->steerCost(o, c);
      if (J <= R) out.push_back({cand.id, J});
    }
    return out;
  };

  const bool ro = options_.regional.enabled && connector_->regionalAvailable();
  std::vector<std::uint32_t> opened;
  while (!b.open.empty()) {
    if (ptc()) return false;
    const auto [cost_z, z] = b.open.top();
    b.open.pop();
    Batch::Vertex& vz = b.vertices[z];
    if (vz.goal) {
      b.goal = vz.node;
      stats_.first_solution_time_s = elapsed();
      return true;
    }
    ++stats_.expansions;
    const std::vector<Batch::Neighbour> forward =
        near(z, true, [](const Batch::Vertex& v) { return v.mark == Mark::kUnvisited && !v.start; });
    opened.clear();
    for (const Batch::Neighbour& fx : forward) {
      Batch::Vertex& vx = b.vertices[fx.id];
      if (!vx.backward_ready) {
        vx.backward = near(fx.id, false, [](const Batch::Vertex& v) { return !v.goal; });
        vx.backward_ready = true;
      }
      // The open parent of least cost-to-come + J*; z itself is one (it may be beyond x's K candidates).
      std::uint32_t best = z;
      double best_total = cost_z + fx.cost;
      for (const Batch::Neighbour& y : vx.backward) {
        const Batch::Vertex& vy = b.vertices[y.id];
        if (vy.mark != Mark::kOpen) continue;
        const double total = vy.node->cost + y.cost;
        if (total < best_total) {
          best_total = total;
          best = y.id;
        }
      }
      // The lazy check of that one edge; on a collision, with RO on, its regional optimization.
      ++stats_.edge_checks;
      TreeNode* parent = b.vertices[best].node;
      Edge e;
      core::PolySegment colliding;
      const ConnectOutcome o = connector_->connect(parent->x, vx.x, e, ro ? &colliding : nullptr);
      bool connected = o == ConnectOutcome::kFeasible;
      // The paper's NeedOptimize gates (as kRRT*'s ChooseParent): one re-emerging interval, 2-5 m, <= 0.5 s.
      static const optimization::NeedOptimizeOptions gates;
      if (!connected && o == ConnectOutcome::kCollision && ro && connector_->eligible(colliding, gates, intervals_)) {
        const unsigned long calls = connector_->counters().ro_calls - b.ro_calls_at_start;
        if (calls < static_cast<unsigned long>(options_.regional.max_calls_per_batch))
          connected = connector_->regionalConnect(colliding, intervals_, e);
        else
          ++stats_.ro_skipped_budget;
        ro_calls_ = connector_->counters().ro_calls;
        ro_successes_ = connector_->counters().ro_successes;
      }
      if (!connected) continue;
      vx.node = b.tree.add(vx.x, parent, std::move(e), vx.goal);
      withState(vx.node);
      vx.mark = Mark::kOpenNew;
      opened.push_back(fx.id);
    }
    vz.mark = Mark::kClosed;
    // FMT*: the states opened by this expansion join the open set after it.
    for (std::uint32_t id : opened) {
      b.vertices[id].mark = Mark::kOpen;
      b.open.push({b.vertices[id].node->cost, id});
    }
  }
  return false;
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
