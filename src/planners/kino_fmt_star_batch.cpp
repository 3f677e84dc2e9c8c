// KinoFMTstar: the lazy dynamic programming over the cost-bounded neighbourhoods of the batch, with
// regional optimization of the lazily checked colliding edge, and the growth of a failed batch.
#include <ompl/base/ProblemDefinition.h>
#include <algorithm>
#include <chrono>
#include <cmath>

#include "ompl_kino_ro/adapters/triple_integrator_state_space.h"
#include "ompl_kino_ro/optimization/need_optimize.h"
#include "ompl_kino_ro/planners/kino_fmt_star.h"
#include "planners/edge_connector.h"
#include "planners/kino_fmt_star_batch.h"
#include "planners/near_sets.h"
#include "planners/planner_support.h"

namespace ompl_kino_ro::planners {

namespace ob = ::ompl::base;

namespace {
// Position-index cells per neighbourhood radius v_max·R: the queries search growing boxes, which a
// fine grid keeps tight.
constexpr double kCellsPerRadius = 12.0;
constexpr double kMinCellSize_m = 0.5;
// The first box of a neighbourhood query, as a fraction of v_max·R; it doubles until the K
// smallest lower bounds are known (docs/planner.md § kFMT*).
constexpr double kFirstQueryFraction = 0.125;

/// Adds the time of its scope to `total_s` (the time shares in the statistics). The steady clock,
/// not the thread's CPU clock: that one is a system call, which in the hot loops cost a tenth of the
/// planning time on the paravirtualized test machine.
class ScopeTimer {
 public:
  explicit ScopeTimer(double& total_s) : total_s_(total_s), start_(std::chrono::steady_clock::now()) {}
  ~ScopeTimer() { total_s_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count(); }
  ScopeTimer(const ScopeTimer&) = delete;
  ScopeTimer& operator=(const ScopeTimer&) = delete;

 private:
  double& total_s_;
  std::chrono::steady_clock::time_point start_;
};
}  // namespace

void KinoFMTstar::growBatch() {
  using Mark = Batch::Mark;
  const double radius_m = edge_limits_.v_max * options_.near_cost_bound_s;
  const bool first = !batch_;
  if (first) batch_ = std::make_unique<Batch>(world_->bounds(), std::max(kMinCellSize_m, radius_m / kCellsPerRadius));
  Batch& b = *batch_;
  b.ro_calls_at_start = connector_->counters().ro_calls;
  const auto addVertex = [&b](const dynamics::KinoState& x, bool start, bool goal) {
    const auto id = static_cast<std::uint32_t>(b.vertices.size());
    Batch::Vertex v;
    v.x = x;
    v.start = start;
    v.goal = goal;
    if (goal) {
      b.goal_ids.push_back(id);
    } else {
      b.index.insert(x.p, id);
      if (!start) b.unvisited.insert(x.p, id);
    }
    b.vertices.push_back(std::move(v));
    return id;
  };
  if (first) {
    for (const dynamics::KinoState& s : starts_) {
      const std::uint32_t id = addVertex(s, true, false);
      Batch::Vertex& v = b.vertices[id];
      v.node = b.tree.addRoot(v.x);
      noteConnected(v.node);
      v.mark = Mark::kOpen;
      b.open.push({0.0, id});
    }
    for (const dynamics::KinoState& g : goals_) addVertex(g, false, true);
  } else {
    // The new samples may be cheaper parents of the states still unvisited: their backward
    // neighbourhoods are computed again when next needed. Every connected state is opened again
    // (with its cost) so that the new samples near it are reached; the edges that failed are not
    // checked again.
    for (Batch::Vertex& v : b.vertices) {
      if (v.mark == Mark::kUnvisited) {
        v.backward_ready = false;
        v.backward.clear();
      } else if (v.mark == Mark::kClosed) {
        v.mark = Mark::kOpen;
        b.open.push({v.node->cost, static_cast<std::uint32_t>(&v - b.vertices.data())});
      }
    }
  }
  for (; b.samples_added < samples_.size(); ++b.samples_added) addVertex(samples_[b.samples_added], false, false);
}

void KinoFMTstar::noteConnected(TreeNode* n) {
  Batch& b = *batch_;
  n->state = si_->allocState();
  adapters::fromKinoState(n->x, n->state);
  double d = std::numeric_limits<double>::infinity();
  pdef_->getGoal()->isSatisfied(n->state, &d);
  if (d < b.closest_distance) {
    b.closest_distance = d;
    b.closest = n;
  }
}

template <class Out>
void KinoFMTstar::nearStates(std::uint32_t center, bool forward, Out& out) {
  const ScopeTimer timer(stats_.near_time_s);
  using Mark = Batch::Mark;
  Batch& b = *batch_;
  const double R = rho_ * options_.near_cost_bound_s;
  const double radius_m = edge_limits_.v_max * options_.near_cost_bound_s;
  const auto K = static_cast<std::size_t>(options_.max_near_candidates);
  const dynamics::KinoState& c = b.vertices[center].x;
  const auto bound = [&](const dynamics::KinoState& o) {
    return forward ? edgeCostLowerBound(c, o, edge_limits_, rho_) : edgeCostLowerBound(o, c, edge_limits_, rho_);
  };
  const auto by_bound = [](const Batch::Candidate& a, const Batch::Candidate& o) { return a.bound < o.bound; };
  std::vector<Batch::Candidate>& cand = b.candidates;
  // Growing boxes: a state outside the box of half-width r is farther than r, so its lower bound is
  // above ρ r / v_max; once K states inside have a bound at most that, the K smallest of all are
  // among them (the same K as one query over the whole radius, at a fraction of the states).
  for (double r = std::min(radius_m, kFirstQueryFraction * radius_m);; r = std::min(radius_m, 2 * r)) {
    const double cutoff = std::min(R, rho_ * r / edge_limits_.v_max);
    cand.clear();
    (forward ? b.unvisited : b.index).forEachNear(c.p, r, [&](std::uint32_t id) {
      if (id == center) return;
      const double lb = bound(b.vertices[id].x);
      if (lb <= cutoff) cand.push_back({id, lb});
    });
    if (cand.size() >= K || r >= radius_m) break;
  }
  keepSmallest(cand, K, by_bound);
  // A goal is always a candidate: it is usually at rest among samples at cruise speed, whose bounds
  // to each other are smaller, so in a dense batch the K cap would drop it from every neighbourhood.
  if (forward)
    for (std::uint32_t id : b.goal_ids) {
      const Batch::Vertex& g = b.vertices[id];
      if (g.mark == Mark::kUnvisited && bound(g.x) <= R) cand.push_back({id, bound(g.x)});
    }
  std::sort(cand.begin(), cand.end(), [](const Batch::Candidate& a, const Batch::Candidate& o) { return a.id < o.id; });
  out.clear();
  for (const Batch::Candidate& k : cand) {
    const dynamics::KinoState& o = b.vertices[k.id].x;
    const double J = forward ? connector_->steerCost(c, o) : connector_->steerCost(o, c);
    if (J <= R) out.push_back({k.id, J});
  }
}

bool KinoFMTstar::tryEdge(std::uint32_t parent, std::uint32_t child, Edge& e) {
  Batch& b = *batch_;
  const std::uint64_t key = Batch::edgeKey(parent, child);
  if (b.failed_edges.count(key)) {
    ++stats_.edge_checks_skipped;
    return false;
  }
  ++stats_.edge_checks;
  const bool ro = options_.regional.enabled && connector_->regionalAvailable();
  core::PolySegment colliding;
  ConnectOutcome o;
  {
    const ScopeTimer timer(stats_.check_time_s);
    o = connector_->connect(b.vertices[parent].x, b.vertices[child].x, e, ro ? &colliding : nullptr);
  }
  bool connected = o == ConnectOutcome::kFeasible;
  // The paper's NeedOptimize gates (as kRRT*'s ChooseParent): one re-emerging interval, 2-5 m, <= 0.5 s.
  static const optimization::NeedOptimizeOptions gates;
  if (!connected && o == ConnectOutcome::kCollision && ro && connector_->eligible(colliding, gates, intervals_)) {
    const unsigned long calls = connector_->counters().ro_calls - b.ro_calls_at_start;
    if (calls < static_cast<unsigned long>(options_.regional.max_calls_per_batch)) {
      const ScopeTimer timer(stats_.ro_time_s);
      connected = connector_->regionalConnect(colliding, intervals_, e);
    } else {
      ++stats_.ro_skipped_budget;
      return false;  // not remembered: a later batch's budget may optimize it
    }
    ro_calls_ = connector_->counters().ro_calls;
    ro_successes_ = connector_->counters().ro_successes;
  }
  if (!connected) b.failed_edges.insert(key);
  return connected;
}

void KinoFMTstar::attach(std::uint32_t child, std::uint32_t parent, Edge e) {
  Batch& b = *batch_;
  Batch::Vertex& v = b.vertices[child];
  TreeNode* p = b.vertices[parent].node;
  if (v.node) {
    b.tree.reparent(v.node, p, std::move(e));  // a goal reached again, more cheaply
  } else {
    v.node = b.tree.add(v.x, p, std::move(e), v.goal);
    noteConnected(v.node);
    if (!v.goal) b.unvisited.erase(v.x.p, child);
  }
}

void KinoFMTstar::tryGoalShots(std::uint32_t from) {
  Batch& b = *batch_;
  const Batch::Vertex& vf = b.vertices[from];
  const double reach2 = options_.goal_shot_distance_m * options_.goal_shot_distance_m;
  for (std::uint32_t id : b.goal_ids) {
    Batch::Vertex& g = b.vertices[id];
    if ((g.x.p - vf.x.p).squaredNorm() > reach2) continue;
    const double current = g.node ? g.node->cost : std::numeric_limits<double>::infinity();
    if (!(vf.node->cost + connector_->steerCost(vf.x, g.x) < current)) continue;
    ++stats_.goal_shots;
    Edge e;
    if (!tryEdge(from, id, e) || !(vf.node->cost + e.cost < current)) continue;
    attach(id, from, std::move(e));
    g.mark = Batch::Mark::kOpen;
    b.open.push({g.node->cost, id});  // an older, costlier entry of the goal is taken later or never
  }
}

bool KinoFMTstar::runBatch(const ob::PlannerTerminationCondition& ptc) {
  using Mark = Batch::Mark;
  Batch& b = *batch_;
  std::vector<Batch::Neighbour> forward;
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
    if (vz.mark != Mark::kOpen || cost_z != vz.node->cost) continue;  // a stale entry
    ++stats_.expansions;
    nearStates(z, true, forward);
    opened.clear();
    for (const Batch::Neighbour& fx : forward) {
      Batch::Vertex& vx = b.vertices[fx.id];
      if (vx.mark != Mark::kUnvisited) continue;  // a goal reached by a shot of this expansion
      if (!vx.backward_ready) {
        nearStates(fx.id, false, vx.backward);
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
      // The lazy check of that one edge only (FMT*): x stays unvisited if it fails.
      Edge e;
      if (!tryEdge(best, fx.id, e)) continue;
      attach(fx.id, best, std::move(e));
      vx.mark = Mark::kClosed;  // not open before z is closed (FMT*), not a target any more
      opened.push_back(fx.id);
    }
    vz.mark = Mark::kClosed;
    // FMT*: the states opened by this expansion join the open set after it; a goal joins at once.
    for (std::uint32_t id : opened) {
      Batch::Vertex& v = b.vertices[id];
      v.mark = Mark::kOpen;
      b.open.push({v.node->cost, id});
      if (!v.goal && options_.goal_shot_distance_m > 0) tryGoalShots(id);
    }
  }
  return false;
}

}  // namespace ompl_kino_ro::planners
