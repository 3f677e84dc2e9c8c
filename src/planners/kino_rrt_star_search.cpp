// KinoRRTstar: the search (paper Alg. 1-2): sample, backward near set, choose parent (with RO),
// try connect goal (with RO), forward near set, rewire with cost propagation.
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/goals/GoalSampleableRegion.h>
#include <ompl/util/Console.h>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include "ompl_kino_ro/adapters/time_jerk_objective.h"
#include "ompl_kino_ro/adapters/triple_integrator_state_space.h"
#include "ompl_kino_ro/dynamics/trajectory_cost.h"
#include "ompl_kino_ro/planners/kino_rrt_star.h"
#include "planners/edge_connector.h"
#include "planners/guide_path.h"
#include "planners/guide_sampler.h"
#include "planners/kino_tree.h"
#include "planners/near_sets.h"
#include "planners/planner_support.h"
#include "planners/position_index.h"
#include "planners/regional_attempts.h"
#include "planners/ro_budget.h"
#include "planners/solution_sampler.h"
#include "planners/solution_shortcut.h"

namespace ompl_kino_ro::planners {

namespace ob = ::ompl::base;

namespace {
// The authors' ball centres: the state extrapolated by this share of R backwards (candidate
// parents) or forwards (rewire targets), docs/reference.md §2.
constexpr double kBallBackwardShare = 0.25, kBallForwardShare = 0.75;
}  // namespace

ob::PlannerStatus KinoRRTstar::solve(const ob::PlannerTerminationCondition& ptc) {
  checkValidity();
  solve_start_ = Clock::now();
  ob::PlannerStatus status;
  if (!initialize(ptc, status)) return status;
  // From here on long steps within a sample poll the condition (the initialization's direct goal
  // shot is one bounded attempt and always runs).
  ptc_ = &ptc;
  const struct ForgetCondition {
    const ob::PlannerTerminationCondition*& ptc;
    ~ForgetCondition() { ptc = nullptr; }
  } forget{ptc_};

  while (searchBudgetLeft(ptc)) {
    ++stats_.iterations;
    iterations_ = stats_.iterations;
    if (shortcutDue()) {
      shortcutBestSolution();
      continue;
    }
    dynamics::KinoState x;
    if (!sampleState(x)) continue;
    // Informed rejection: a sample that cannot lie on a better solution.
    double upper = std::numeric_limits<double>::infinity();
    if (const TreeNode* g = bestGoal()) {
      const double h = costToGoBound(x);
      if (costFromStartBound(x) + h >= g->cost) {
        ++stats_.samples_rejected_informed;
        continue;
      }
      upper = g->cost - h;
    }
    TreeNode* node = chooseParent(x, upper);
    if (!node) {
      if (!stopRequested()) ++stats_.samples_without_parent;
      continue;
    }
    tryConnectGoal(node);
    if (options_.rewire) rewire(node);
    publishIfImproved();
    followBestSolution();
    const EdgeCounters& c = connector_->counters();
    ro_calls_ = c.ro_calls;
    ro_successes_ = c.ro_successes;
  }
  const EdgeCounters& c = connector_->counters();
  stats_.steer_cost_calls = c.steer_cost_calls;
  stats_.steer_calls = c.steer_calls;
  stats_.ro_eligible = c.ro_eligible;
  stats_.ro_calls = c.ro_calls;
  stats_.ro_successes = c.ro_successes;
  stats_.ro_qp_solves = c.ro_qp_solves;
  ro_calls_ = c.ro_calls;
  ro_successes_ = c.ro_successes;
  return finish();
}

bool KinoRRTstar::initialize(const ob::PlannerTerminationCondition& ptc, ob::PlannerStatus& status) {
  if (initialized_) return true;
  if (!rng_seeded_) seedRng();  // a seed set after the last clear()
  resolveProblemSettings();
  connector_->resetCounters();
  stats_ = Statistics{};
  index_ = std::make_unique<PositionIndex>(world_->bounds(),
                                           std::max(0.5, edge_limits_.v_max * options_.near_cost_bound_s / 4));
  while (const ob::State* st = pis_.nextStart()) {
    TreeNode* r = tree_->addRoot(adapters::toKinoState(st));
    r->state = si_->cloneState(st);
    index_->insert(r->x.p, r->id);
    roots_.push_back(r);
  }
  if (roots_.empty()) {
    OMPL_ERROR("%s: no valid start state", getName().c_str());
    status = ob::PlannerStatus::INVALID_START;
    return false;
  }
  if (!dynamic_cast<const ob::GoalSampleableRegion*>(pdef_->getGoal().get())) {
    OMPL_ERROR("%s: the goal must be a GoalState or a GoalSampleableRegion (full goal states)", getName().c_str());
    status = ob::PlannerStatus::UNRECOGNIZED_GOAL_TYPE;
    return false;
  }
  const bool count_based = options_.budget.deterministic || options_.budget.max_iterations > 0;
  for (const dynamics::KinoState& g : goalStates(pis_, ptc, count_based)) goals_.push_back({g, nullptr});
  if (goals_.empty()) {
    OMPL_ERROR("%s: no valid goal state", getName().c_str());
    status = ob::PlannerStatus::INVALID_GOAL;
    return false;
  }
  tree_size_ = tree_->size();
  gates_ = options_.regional.gates;
  gates_.progress_origin = roots_.front()->x.p;  // the progress test measures from the start
  goal_gates_ = optimization::collisionShapeGates();
  for (TreeNode* r : roots_) {
    noteClosest(r);
    tryConnectGoal(r);  // the direct shot
  }
  publishIfImproved();

  // The guide (its time is planning time), then the sampler.
  const Eigen::Vector3d start = roots_.front()->x.p, goal = goals_.front().x.p;
  guide_path_ = {start, goal};
  if (options_.guide && !bestGoal()) {
    GuideOptions guide = options_.guide_path;
    if (options_.budget.deterministic) guide.max_time_s = std::numeric_limits<double>::infinity();  // expansion cap
    const GuideResult gr = findGuidePath(*world_, start, goal, guide, [&ptc] { return ptc(); });
    stats_.guide_time_s = gr.time_s;
    if (gr.found) guide_path_ = gr.waypoints;
    OMPL_INFORM("%s: guide %s, %zu waypoints, %u expansions, %.3f s", getName().c_str(),
                gr.found ? "found" : "NOT found", guide_path_.size(), static_cast<unsigned>(gr.expansions), gr.time_s);
  }
  sampler_ = std::make_unique<GuideSampler>(world_, edge_limits_, guide_path_, options_.sampler);
  for (const TreeNode& n : tree_->nodes()) sampler_->setProgress(sampler_->progressOf(n.x.p));
  solution_sampler_ = std::make_unique<SolutionSampler>(world_, edge_limits_, options_.solution_sampler);
  SolutionShortcutOptions shortcut = options_.shortcut;
  if (options_.refine) shortcut.min_clearance_m = std::max(shortcut.min_clearance_m, kRefinerShortcutClearanceM);
  shortcutter_ = std::make_unique<SolutionShortcutter>(world_, shortcut);
  shortcut_credit_ = 0.0;
  sampled_solution_cost_ = std::numeric_limits<double>::infinity();
  followBestSolution();
  initialized_ = true;
  return true;
}

bool KinoRRTstar::sampleState(dynamics::KinoState& x) {
  if (solution_sampler_->hasSolution()) {
    std::uniform_real_distribution<double> u01(0.0, 1.0);
    if (u01(rng_) < options_.solution_sampler.fraction) return solution_sampler_->sample(rng_, x);
  }
  return sampler_->sample(rng_, x);
}

void KinoRRTstar::followBestSolution() {
  const TreeNode* g = bestGoal();
  if (!g || !(g->cost < sampled_solution_cost_)) return;
  sampled_solution_cost_ = g->cost;
  sampler_->setSolved(true);
  solution_sampler_->setSolution(tree_->trajectoryTo(g));
}

std::size_t KinoRRTstar::nearCandidates() const {
  const double n = static_cast<double>(std::max<std::size_t>(tree_->size(), 2));
  const auto grown = static_cast<std::size_t>(std::ceil(options_.near_log_factor * std::log(n)));
  return std::max(static_cast<std::size_t>(options_.max_near_candidates), grown);
}

double KinoRRTstar::lowerBound(const dynamics::KinoState& a, const dynamics::KinoState& b) const {
  return edgeCostLowerBound(a, b, edge_limits_, rho_);
}

double KinoRRTstar::costToGoBound(const dynamics::KinoState& x) {
  double h = std::numeric_limits<double>::infinity();
  for (const GoalTarget& g : goals_) h = std::min(h, connector_->steerCost(x, g.x));
  return h;
}

double KinoRRTstar::costFromStartBound(const dynamics::KinoState& x) {
  double c = std::numeric_limits<double>::infinity();
  for (const TreeNode* r : roots_) c = std::min(c, connector_->steerCost(r->x, x));
  return c;
}

TreeNode* KinoRRTstar::insert(const dynamics::KinoState& x, TreeNode* parent, Edge edge) {
  TreeNode* n = tree_->add(x, parent, std::move(edge));
  n->state = si_->allocState();
  adapters::fromKinoState(x, n->state);
  index_->insert(x.p, n->id);
  if (sampler_) sampler_->setProgress(sampler_->progressOf(x.p));
  tree_size_ = tree_->size();
  noteClosest(n);
  return n;
}

void KinoRRTstar::noteClosest(TreeNode* node) {
  double d = std::numeric_limits<double>::infinity();
  ob::State* s = node->state;
  if (!s) return;
  pdef_->getGoal()->isSatisfied(s, &d);
  if (d < closest_distance_) {
    closest_distance_ = d;
    closest_ = node;
  }
}

// BackwardNear: the candidate parents of x with cost < upper, into candidates_ (bound = cost +
// J*, steer = J*), in ascending bound. Cost-bounded set: nodes within v_max·R whose lower bound is
// <= ρR, the max_near_candidates with the smallest lower bound get J*. Ball mode: every node in the
// authors' fixed ball (no filter, no cap).
void KinoRRTstar::backwardNear(const dynamics::KinoState& x, double upper) {
  candidates_.clear();
  if (options_.near_ball_radius_m > 0) {
    const double tau = kBallBackwardShare * options_.near_cost_bound_s;
    const Eigen::Vector3d centre = x.p - tau * x.v + 0.5 * tau * tau * x.a;
    const double r2 = options_.near_ball_radius_m * options_.near_ball_radius_m;
    index_->forEachNear(centre, options_.near_ball_radius_m, [&](std::uint32_t id) {
      TreeNode& n = tree_->node(id);
      if ((n.x.p - centre).squaredNorm() <= r2 && n.cost < upper) candidates_.push_back({&n, 0.0, 0.0});
    });
  } else {
    const double R = rho_ * options_.near_cost_bound_s;
    index_->forEachNear(x.p, edge_limits_.v_max * options_.near_cost_bound_s, [&](std::uint32_t id) {
      TreeNode& n = tree_->node(id);
      const double lb = lowerBound(n.x, x);
      if (lb <= R && n.cost + lb < upper) candidates_.push_back({&n, lb, lb});
    });
    // The K nearest in the lower bound (like RRT*'s k-nearest), not the K cheapest in cost + bound:
    // the bound is loose for long edges, so the latter would keep far, cheap nodes near the root
    // whose J* then exceeds the bound, and starve the frontier.
    const std::size_t K = nearCandidates();
    if (candidates_.size() > K) {
      std::nth_element(candidates_.begin(), candidates_.begin() + static_cast<std::ptrdiff_t>(K), candidates_.end(),
                       [](const Candidate& a, const Candidate& b) { return a.bound < b.bound; });
      candidates_.resize(K);
    }
  }
  for (Candidate& c : candidates_) {
    c.steer = connector_->steerCost(c.node->x, x);
    c.bound = c.node->cost + c.steer;
  }
  std::sort(candidates_.begin(), candidates_.end(),
            [](const Candidate& a, const Candidate& b) { return a.bound < b.bound; });
}

// ChooseParent (Alg. 2): full connects in ascending cost + J* until no remaining candidate can be
// cheaper. Without a direct parent, the colliding candidates go to RO in the same order: each is
// tested in full (collision intervals, NeedOptimize), an eligible one is optimized, the first
// success wins (the authors' rule), at most max_attempts optimizer calls (0 = no limit).
TreeNode* KinoRRTstar::chooseParent(const dynamics::KinoState& x, double upper) {
  backwardNear(x, upper);
  if (candidates_.empty()) return nullptr;
  const double R = rho_ * options_.near_cost_bound_s;
  const bool ball = options_.near_ball_radius_m > 0;

  TreeNode* parent = nullptr;
  Edge best;
  double best_total = upper;
  const bool ro = options_.regional.enabled && connector_->regionalAvailable();
  ro_list_.clear();
  for (const Candidate& c : candidates_) {
    if (!(c.bound < best_total)) break;
    if (stopRequested()) return nullptr;  // the sample is dropped, the tree unchanged
    if (!ball && c.steer > R) continue;
    Edge e;
    core::PolySegment seg;
    const ConnectOutcome o = connector_->connect(c.node->x, x, e, ro ? &seg : nullptr);
    if (o == ConnectOutcome::kFeasible) {
      const double total = c.node->cost + e.cost;
      if (total < best_total) {
        best_total = total;
        parent = c.node;
        best = std::move(e);
      }
    } else if (o == ConnectOutcome::kCollision && ro && !parent && connector_->mayOptimize(seg, gates_)) {
      ro_list_.push_back({c.node, c.bound, seg});
    }
  }
  if (!parent) {
    Edge e;
    const int k = firstRegionalSuccess(static_cast<int>(ro_list_.size()), options_.regional.max_attempts, [&](int i) {
      const RoCandidate& rc = ro_list_[static_cast<std::size_t>(i)];
      if (!(rc.bound < best_total)) return RegionalAttempt::kTooCostly;  // an RO edge costs at least J*
      const RegionalAttempt a = tryRegional(rc.segment, gates_, e);
      // A success that is not cheaper counts as a failed attempt.
      return a == RegionalAttempt::kSuccess && !(rc.node->cost + e.cost < best_total) ? RegionalAttempt::kFailed : a;
    });
    if (k >= 0) {
      parent = ro_list_[static_cast<std::size_t>(k)].node;
      best = std::move(e);
    }
  }
  if (!parent) return nullptr;
  const bool regional = best.regional;
  parent = insertJunctionNodes(parent, best);
  TreeNode* n = insert(x, parent, std::move(best));
  if (regional) noteRegionalEdge(true);
  return n;
}

TreeNode* KinoRRTstar::insertJunctionNodes(TreeNode* parent, Edge& edge) {
  if (!edge.regional || !options_.regional.junction_nodes || edge.trajectory.size() < 2) return parent;
  const std::vector<core::PolySegment> pieces = edge.trajectory.segments();
  const auto pieceEdge = [this](const core::PolySegment& s) {
    Edge e;
    e.trajectory = core::PiecewiseTrajectory({s});
    e.cost = dynamics::trajectoryCost(e.trajectory, rho_);
    e.regional = true;
    return e;
  };
  for (std::size_t k = 0; k + 1 < pieces.size(); ++k) {
    parent = insert(dynamics::stateAt(pieces[k], pieces[k].duration), parent, pieceEdge(pieces[k]));
    noteRegionalEdge(true);
  }
  edge = pieceEdge(pieces.back());
  return parent;
}

RegionalAttempt KinoRRTstar::tryRegional(const core::PolySegment& colliding,
                                         const optimization::NeedOptimizeOptions& gates, Edge& out) {
  if (!connector_->eligible(colliding, gates, intervals_)) return RegionalAttempt::kIneligible;
  if (stopRequested()) return RegionalAttempt::kOverBudget;  // the search's own budget is spent
  const EdgeCounters& c = connector_->counters();
  if (!roBudgetAllows(options_.regional, roBudgetOnWorkClock(),
                      {stats_.ro_time_s, elapsed(), c.ro_calls, c.ro_successes, stats_.iterations})) {
    ++stats_.ro_skipped_budget;
    return RegionalAttempt::kOverBudget;
  }
  const auto t0 = Clock::now();
  const bool ok = connector_->regionalConnect(colliding, intervals_, out, [this] { return stopRequested(); });
  stats_.ro_time_s += std::chrono::duration<double>(Clock::now() - t0).count();
  return ok ? RegionalAttempt::kSuccess : RegionalAttempt::kFailed;
}

void KinoRRTstar::noteRegionalEdge(bool new_node) {
  ++stats_.ro_edges;
  if (new_node) ++stats_.ro_nodes;
  ro_nodes_ = stats_.ro_nodes;
}

void KinoRRTstar::attachGoal(GoalTarget& g, TreeNode* parent, Edge edge) {
  if (!g.node) {
    g.node = tree_->add(g.x, parent, std::move(edge), true);
    g.node->state = si_->allocState();
    adapters::fromKinoState(g.x, g.node->state);
    noteClosest(g.node);
  } else {
    tree_->reparent(g.node, parent, std::move(edge));
  }
}

void KinoRRTstar::tryConnectGoal(TreeNode* node) {
  const bool ro = options_.regional.enabled && connector_->regionalAvailable();
  for (GoalTarget& g : goals_) {
    const double current = g.node ? g.node->cost : std::numeric_limits<double>::infinity();
    const double J = connector_->steerCost(node->x, g.x);
    if (!(node->cost + J < current)) continue;
    Edge e;
    core::PolySegment seg;
    const ConnectOutcome o = connector_->connect(node->x, g.x, e, ro ? &seg : nullptr);
    if (o == ConnectOutcome::kFeasible) {
      if (node->cost + e.cost < current) attachGoal(g, node, std::move(e));
    } else if (o == ConnectOutcome::kCollision && ro) {
      const optimization::NeedOptimizeOptions& gates = options_.regional.goal_uses_gates ? gates_ : goal_gates_;
      const RegionalAttempt a = tryRegional(seg, gates, e);
      if (a == RegionalAttempt::kFailed || a == RegionalAttempt::kSuccess) ++stats_.ro_goal_calls;
      if (a == RegionalAttempt::kSuccess && node->cost + e.cost < current) {
        ++stats_.ro_goal_successes;
        const bool new_goal = !g.node;
        TreeNode* parent = insertJunctionNodes(node, e);
        attachGoal(g, parent, std::move(e));
        noteRegionalEdge(new_goal);
      }
    }
  }
}

// ForwardNear + Rewire: nodes x2 that node reaches within the cost bound and more cheaply than
// their current cost get node as their new parent; the cost change reaches their subtrees.
void KinoRRTstar::rewire(TreeNode* node) {
  const double R = rho_ * options_.near_cost_bound_s;
  const bool ball = options_.near_ball_radius_m > 0;
  candidates_.clear();
  if (ball) {
    const double tau = kBallForwardShare * options_.near_cost_bound_s;
    const dynamics::KinoState& x = node->x;
    const Eigen::Vector3d centre = x.p + tau * x.v + 0.5 * tau * tau * x.a;
    const double r2 = options_.near_ball_radius_m * options_.near_ball_radius_m;
    index_->forEachNear(centre, options_.near_ball_radius_m, [&](std::uint32_t id) {
      TreeNode& n = tree_->node(id);
      if (&n != node && n.parent && (n.x.p - centre).squaredNorm() <= r2) candidates_.push_back({&n, 0.0, 0.0});
    });
  } else {
    index_->forEachNear(node->x.p, edge_limits_.v_max * options_.near_cost_bound_s, [&](std::uint32_t id) {
      TreeNode& n = tree_->node(id);
      if (&n == node || !n.parent) return;
      const double lb = lowerBound(node->x, n.x);
      if (lb <= R && node->cost + lb < n.cost) candidates_.push_back({&n, lb, lb});
    });
    const std::size_t K = nearCandidates();
    if (candidates_.size() > K) {
      std::nth_element(candidates_.begin(), candidates_.begin() + static_cast<std::ptrdiff_t>(K), candidates_.end(),
                       [](const Candidate& a, const Candidate& b) { return a.bound < b.bound; });
      candidates_.resize(K);
    }
  }
  for (const Candidate& c : candidates_) {
    if (stopRequested()) break;  // every rewiring done so far is complete
    TreeNode* n = c.node;
    const double J = connector_->steerCost(node->x, n->x);
    if ((!ball && !(J <= R)) || !(node->cost + J < n->cost)) continue;
    Edge e;
    if (connector_->connect(node->x, n->x, e) == ConnectOutcome::kFeasible && node->cost + e.cost < n->cost) {
      tree_->reparent(n, node, std::move(e));
      // The goal edge is not in the near sets: a node made cheaper may now be the goal's best parent.
      if (options_.rewire_goal) tryConnectGoal(n);
    }
  }
}

}  // namespace ompl_kino_ro::planners
