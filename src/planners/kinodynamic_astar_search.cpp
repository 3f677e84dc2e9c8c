// KinodynamicAstar: the search (best-first over constant-jerk primitives, lazy edge checks,
// hashed closed cells, one-shot goal edges, stop when nothing open can beat the incumbent).
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/goals/GoalSampleableRegion.h>
#include <ompl/util/Console.h>
#include <algorithm>
#include <cmath>

#include "core/thread_cpu_time.h"
#include "ompl_kino_ro/adapters/triple_integrator_state_space.h"
#include "ompl_kino_ro/dynamics/cost_lower_bound.h"
#include "ompl_kino_ro/dynamics/derivative_limits.h"
#include "ompl_kino_ro/planners/kinodynamic_astar.h"
#include "planners/kinodynamic_astar_search.h"
#include "planners/planner_support.h"

namespace ompl_kino_ro::planners {

namespace ob = ::ompl::base;

namespace {
// Goal states drawn from a sampleable goal region at initialization (a GoalState gives one).
constexpr unsigned kMaxGoalSamples = 8;
// The termination condition is polled every this many pops (a pop costs ~10-100 µs).
constexpr unsigned long kPollPeriod = 16;
// Primitives keep |j| <= j_max up to rounding (the levels are exact multiples of J).
constexpr double kJerkRounding = 1e-12;
// A primitive whose end stays in its start's cell is applied up to this many times in a row.
constexpr int kMaxRepeats = 4;
// Phase bounds: w_{k+1} = 1 + (w_k - 1) * this, down to the final w.
constexpr double kWeightDecay = 0.5;
// The geodesic field's grid is bounded (4 bytes + 2 per cell).
constexpr std::size_t kMaxFieldCells = 20'000'000;
// Guidance: a cell that may be narrower than the robot counts this many times its length, so the
// search is led into doubtful passages only where no open one exists (in the forest, doubtful
// pockets between pillars trapped it).
constexpr double kDoubtfulPenalty = 4.0;
// Guidance: a goal shot is tried only where the field's route to the goal is nearly straight
// (grid distance <= Euclidean distance + this many cells); elsewhere it would hit the obstacle
// the route goes around.
constexpr double kShotDetourCells = 3.0;
}  // namespace

ob::PlannerStatus KinodynamicAstar::solve(const ob::PlannerTerminationCondition& ptc) {
  checkValidity();
  solve_start_ = Clock::now();
  solve_start_cpu_s_ = core::threadCpuSeconds();
  ob::PlannerStatus status;
  if (!initialize(ptc, status)) return status;
  if (!search_->done) runSearch(ptc);
  return finish();
}

bool KinodynamicAstar::initialize(const ob::PlannerTerminationCondition& ptc, ob::PlannerStatus& status) {
  if (search_) return true;  // resume the search of an earlier solve()
  const ResolvedObjective r = resolveObjective(si_, pdef_, options_.rho);
  rho_ = r.rho;
  objective_ = r.objective;
  stats_ = Statistics{};
  const EdgeOptions eo{edge_limits_, rho_, options_.goal_shot.time_enlargement, {}};
  auto s = std::make_unique<Search>(world_, eo, options_.closed_set, options_.bound.heuristic_weight);
  // J per axis: the option, capped by the jerk limit (an axis jerk above it could only combine to
  // nothing or to single-axis primitives).
  const double axis_jerk =
      options_.primitives.max_jerk > 0 ? std::min(options_.primitives.max_jerk, limits_.j_max) : limits_.j_max;
  s->primitives = makeJerkPrimitives(options_.primitives.jerk_levels, axis_jerk, options_.primitives.min_jerk,
                                     limits_.j_max * (1 + kJerkRounding), options_.primitives.duration_s,
                                     options_.primitives.duration_levels, rho_);
  if (s->primitives.empty() || s->primitives.size() > std::numeric_limits<std::uint16_t>::max()) {
    OMPL_ERROR("%s: no primitive has |j| <= j_max = %g (primitive_jerk %g, jerk_levels %d)", getName().c_str(),
               limits_.j_max, axis_jerk, options_.primitives.jerk_levels);
    status = ob::PlannerStatus::ABORT;
    return false;
  }
  if (!dynamic_cast<const ob::GoalSampleableRegion*>(pdef_->getGoal().get())) {
    OMPL_ERROR("%s: the goal must be a GoalState or a GoalSampleableRegion (full goal states)", getName().c_str());
    status = ob::PlannerStatus::UNRECOGNIZED_GOAL_TYPE;
    return false;
  }
  while (const ob::State* st = pis_.nextStart()) {
    Search::Node root;
    root.x = adapters::toKinoState(st);
    s->nodes.push_back(root);
  }
  if (s->nodes.empty()) {
    OMPL_ERROR("%s: no valid start state", getName().c_str());
    status = ob::PlannerStatus::INVALID_START;
    return false;
  }
  while (s->goals.size() < kMaxGoalSamples && pis_.haveMoreGoalStates()) {
    const ob::State* g = s->goals.empty() ? pis_.nextGoal(ptc) : pis_.nextGoal();
    if (!g) break;
    s->goals.push_back(adapters::toKinoState(g));
  }
  if (s->goals.empty()) {
    OMPL_ERROR("%s: no valid goal state", getName().c_str());
    status = ob::PlannerStatus::INVALID_GOAL;
    return false;
  }
  if (options_.bound.geodesic_guidance)
    for (const dynamics::KinoState& g : s->goals)
      s->fields.push_back(std::make_unique<GeodesicField>(*world_, g.p, options_.bound.geodesic_cell_m,
                                                          kDoubtfulPenalty, kMaxFieldCells));
  for (const auto& f : s->fields) stats_.guidance_time_s += f->buildTimeSeconds();
  s->scratch = si_->allocState();
  s->roots = s->nodes.size();
  search_ = std::move(s);
  startPhase(std::max(options_.bound.initial_weight, options_.bound.heuristic_weight));
  return true;
}

void KinodynamicAstar::startPhase(double w) {
  Search& s = *search_;
  ++stats_.phases;
  s.phase_expansions = 0;
  s.nodes.resize(s.roots);
  s.cells.clear();
  s.open.reset(w);
  s.closest = Search::kNone;
  s.closest_distance = std::numeric_limits<double>::infinity();
  for (std::uint32_t id = 0; id < s.roots; ++id) {
    const Search::Node& root = s.nodes[id];
    const int level = cellLevel(root.x.p);
    CellEntry& c = s.cells.findOrInsert(s.cells.cellOf(root.x.p, root.x.v, level));
    c.best_g = 0.0;
    FocalEntry e;
    e.f = heuristic(root.x);
    e.guide = w * e.f;
    e.parent = id;
    e.primitive = Search::kRootPrimitive;
    e.level = static_cast<std::uint8_t>(level);
    if (w * e.f < s.incumbent.cost) s.open.push(e);
  }
}

double KinodynamicAstar::goalBound(const dynamics::KinoState& x, std::size_t goal) const {
  const dynamics::KinoState& g = search_->goals[goal];
  return options_.bound.limit_aware_heuristic ? dynamics::costLowerBound(x, g, rho_, limits_)
                                              : search_->connector.steerCost(x, g);
}

double KinodynamicAstar::guidanceEstimate(const dynamics::KinoState& x, std::size_t goal) const {
  const dynamics::KinoState& g = search_->goals[goal];
  const GeodesicField& field = *search_->fields[goal];
  const double d = field.distance(x.p);
  if (!std::isfinite(d)) return std::numeric_limits<double>::infinity();
  Eigen::Vector3d u = field.direction(x.p);
  if (u.isZero()) u = (g.p - x.p).normalized();
  if (!u.allFinite()) u = Eigen::Vector3d::UnitX();
  // The time of the 1-D double integrator along the grid path (the speed along its first step
  // counts), or the limit-aware bound if that is longer.
  const double t = std::max(dynamics::minimumDurationLowerBound(x, g, limits_),
                            dynamics::minimumTime1D(d, x.v.dot(u), g.v.norm(), limits_.v_max, limits_.a_max));
  return dynamics::costLowerBoundForDuration(x, g, rho_, t);
}

dynamics::KinoState KinodynamicAstar::entryState(const FocalEntry& e) const {
  const Search& s = *search_;
  if (e.primitive == Search::kRootPrimitive) return s.nodes[e.parent].x;
  const JerkPrimitive& prim = s.primitives[e.primitive];
  return dynamics::propagate(s.nodes[e.parent].x, prim.jerk, prim.duration_s * e.repeat);
}

void KinodynamicAstar::runSearch(const ob::PlannerTerminationCondition& ptc) {
  Search& s = *search_;
  stats_.interrupted = false;
  // An entry is dead once its cell has been expanded or a cheaper child of the cell is queued.
  const auto dead = [&](const FocalEntry& e) {
    const dynamics::KinoState x = entryState(e);
    const CellEntry* cell = s.cells.find(s.cells.cellOf(x.p, x.v, e.level));
    return !cell || cell->closed || e.g > cell->best_g;
  };
  const auto stop = [&] { return ptc() || cpuBudgetSpent(); };
  using OpenStatus = FocalOpenSet::Status;
  for (;;) {
    if (s.iterations++ % kPollPeriod == 0 && stop()) {
      stats_.interrupted = true;
      break;
    }
    // A phase ends when nothing open can lead to a solution cheaper than incumbent / w (or
    // nothing is open); the next one runs with a smaller bound, down to w. Discarding the dead
    // entries this takes polls the condition too (it can take tens of ms after a phase change).
    const double w = s.open.weight();
    FocalEntry top;
    bool proven = false;
    OpenStatus open = OpenStatus::kReady;
    if (std::isfinite(s.incumbent.cost)) {
      double f_min = 0.0;
      open = s.open.fMin(dead, stop, f_min);
      proven = open != OpenStatus::kStopped && !(w * f_min < s.incumbent.cost);
    }
    if (open != OpenStatus::kStopped && !proven) open = s.open.pop(dead, stop, top);
    if (open == OpenStatus::kStopped) {
      stats_.interrupted = true;
      break;
    }
    if (proven || open == OpenStatus::kEmpty) {
      if (!std::isfinite(s.incumbent.cost)) {  // exhausted without a solution
        stats_.exhausted = true;
        s.done = true;
        break;
      }
      stats_.proven_weight = w;
      if (w > options_.bound.heuristic_weight) {
        startPhase(std::max(options_.bound.heuristic_weight, 1.0 + (w - 1.0) * kWeightDecay));
        continue;
      }
      stats_.converged = true;
      s.done = true;
      break;
    }
    // Fallback: a phase that has expanded fallback_expansions nodes without any solution is stuck
    // (typically flooding a pocket the guidance leads into); the search restarts once with the
    // greedier fallback bound. Counted in expansions, so the same problem falls back the same way.
    if (!std::isfinite(s.incumbent.cost) && !s.fell_back && options_.bound.fallback_weight > w &&
        s.phase_expansions >= static_cast<unsigned long>(options_.bound.fallback_expansions)) {
      s.fell_back = true;
      stats_.fell_back = true;
      startPhase(options_.bound.fallback_weight);
      continue;
    }
    const bool root = top.primitive == Search::kRootPrimitive;
    const dynamics::KinoState x = entryState(top);
    CellEntry* cell = s.cells.find(s.cells.cellOf(x.p, x.v, top.level));
    if (!root && !primitiveValid(top.parent, top.primitive, top.repeat)) {
      // The cell is open again for later arrivals and for costlier entries still queued (children
      // it pruned at creation are lost: the closed set's resolution).
      cell->best_g = std::numeric_limits<double>::infinity();
      continue;
    }
    cell->closed = true;
    std::uint32_t id = top.parent;
    if (!root) {
      id = static_cast<std::uint32_t>(s.nodes.size());
      Search::Node node;
      node.x = x;
      node.g = top.g;
      node.parent = top.parent;
      node.primitive = top.primitive;
      node.repeat = top.repeat;
      s.nodes.push_back(node);
    }
    ++stats_.expansions;
    ++s.phase_expansions;
    expansions_ = stats_.expansions;
    noteClosest(id);
    tryGoalShots(id);
    const bool room = expand(id);
    stats_.open_entries = s.open.size();
    open_size_ = s.open.size();
    if (!room) {
      OMPL_WARN("%s: max_nodes (%d) reached", getName().c_str(), options_.max_nodes);
      stats_.interrupted = true;
      s.done = true;
      break;
    }
  }
  open_size_ = s.open.size();
}

bool KinodynamicAstar::cpuBudgetSpent() const {
  return options_.max_cpu_time_s > 0 && core::threadCpuSeconds() - solve_start_cpu_s_ > options_.max_cpu_time_s;
}

bool KinodynamicAstar::primitiveValid(std::uint32_t parent, std::uint16_t primitive, int repeat) {
  Search& s = *search_;
  const JerkPrimitive& prim = s.primitives[primitive];
  const core::PolySegment seg = dynamics::constantJerkSegment(s.nodes[parent].x, prim.jerk, prim.duration_s * repeat);
  // |a(t)|² is a convex quadratic on a constant-jerk segment, so |a| peaks at an end (both were
  // tested); |j| is within the limit by construction; |v| needs the exact maximum.
  const dynamics::DynamicLimits speed_only{edge_limits_.v_max, std::numeric_limits<double>::infinity(),
                                           std::numeric_limits<double>::infinity()};
  if (!dynamics::withinLimits(seg, speed_only)) {
    ++stats_.rejected_limits;
    return false;
  }
  if (!s.checker.isFree(seg)) {
    ++stats_.rejected_collision;
    return false;
  }
  return true;
}

bool KinodynamicAstar::expand(std::uint32_t id) {
  Search& s = *search_;
  const dynamics::KinoState x = s.nodes[id].x;
  const double g = s.nodes[id].g;
  const double v2 = edge_limits_.v_max * edge_limits_.v_max, a2 = edge_limits_.a_max * edge_limits_.a_max;
  const collision::Bounds& bounds = world_->bounds();
  s.children.clear();
  const StateCell own = s.cells.cellOf(x.p, x.v, cellLevel(x.p));
  for (std::size_t k = 0; k < s.primitives.size(); ++k) {
    const JerkPrimitive& prim = s.primitives[k];
    dynamics::KinoState y = dynamics::propagate(x, prim.jerk, prim.duration_s);
    int level = cellLevel(y.p);
    StateCell cell = s.cells.cellOf(y.p, y.v, level);
    int repeat = 1;
    for (; repeat < kMaxRepeats && cell == own; ++repeat) {
      y = dynamics::propagate(x, prim.jerk, prim.duration_s * (repeat + 1));
      level = cellLevel(y.p);
      cell = s.cells.cellOf(y.p, y.v, level);
    }
    // Necessary conditions at the end state (the whole primitive is checked when popped).
    if (y.a.squaredNorm() > a2 || y.v.squaredNorm() > v2 || !bounds.contains(y.p) || !world_->isFree(y.p)) {
      ++stats_.rejected_cheap;
      continue;
    }
    s.children.push_back({cell, g + prim.cost * repeat, static_cast<std::uint16_t>(k),
                          static_cast<std::uint8_t>(repeat), static_cast<std::uint8_t>(level)});
  }
  // Siblings in one cell: only the cheapest (then the lowest primitive index) can enter.
  std::sort(s.children.begin(), s.children.end(), [](const Search::Child& a, const Search::Child& b) {
    for (int k = 0; k < 7; ++k)
      if (a.cell.index[k] != b.cell.index[k]) return a.cell.index[k] < b.cell.index[k];
    if (a.g != b.g) return a.g < b.g;
    return a.primitive < b.primitive;
  });
  for (std::size_t i = 0; i < s.children.size(); ++i) {
    const Search::Child& c = s.children[i];
    if (i > 0 && s.children[i - 1].cell == c.cell) {
      ++stats_.pruned_cell;
      continue;
    }
    CellEntry& cell = s.cells.findOrInsert(c.cell);
    if (cell.closed) {
      ++stats_.pruned_closed;
      continue;
    }
    if (cell.best_g <= c.g) {
      ++stats_.pruned_cell;
      continue;
    }
    const JerkPrimitive& prim = s.primitives[c.primitive];
    const dynamics::KinoState y = dynamics::propagate(x, prim.jerk, prim.duration_s * c.repeat);
    double h = std::numeric_limits<double>::infinity(), guide = h;
    for (std::size_t gi = 0; gi < s.goals.size(); ++gi) {
      h = std::min(h, goalBound(y, gi));
      if (options_.bound.geodesic_guidance) guide = std::min(guide, guidanceEstimate(y, gi));
    }
    if (!options_.bound.geodesic_guidance) guide = h;
    // A child with w f >= incumbent cannot change the w-bounded result.
    if (!(s.open.weight() * (c.g + h) < s.incumbent.cost) || !std::isfinite(guide)) {
      ++stats_.pruned_bound;
      continue;
    }
    if (s.open.size() + s.nodes.size() >= static_cast<std::size_t>(options_.max_nodes)) return false;
    cell.best_g = c.g;
    FocalEntry e;
    e.f = c.g + h;
    e.guide = c.g + s.open.weight() * guide;
    e.g = c.g;
    e.parent = id;
    e.primitive = c.primitive;
    e.repeat = c.repeat;
    e.level = c.level;
    s.open.push(e);
    ++stats_.generated;
  }
  return true;
}

int KinodynamicAstar::cellLevel(const Eigen::Vector3d& p) const {
  const int max_level = options_.closed_set.refinement_levels;
  if (max_level == 0) return 0;
  const double c = world_->clearanceLowerBound(p);
  if (c >= options_.closed_set.position_cell_m) return 0;
  if (!(c > 0.0)) return max_level;
  return std::min(max_level, static_cast<int>(std::ceil(std::log2(options_.closed_set.position_cell_m / c))));
}

void KinodynamicAstar::tryGoalShots(std::uint32_t id) {
  Search& s = *search_;
  const dynamics::KinoState x = s.nodes[id].x;
  const double g = s.nodes[id].g;
  const double reach2 = options_.goal_shot.distance_m * options_.goal_shot.distance_m;
  for (std::size_t gi = 0; gi < s.goals.size(); ++gi) {
    const dynamics::KinoState& goal = s.goals[gi];
    if ((goal.p - x.p).squaredNorm() > reach2) continue;
    if (options_.bound.geodesic_guidance &&
        s.fields[gi]->distance(x.p) > (goal.p - x.p).norm() + kShotDetourCells * options_.bound.geodesic_cell_m)
      continue;
    if (!(g + goalBound(x, gi) < s.incumbent.cost)) continue;
    ++stats_.goal_shots;
    Edge e;
    if (s.connector.connect(x, goal, e) != ConnectOutcome::kFeasible) continue;
    ++stats_.goal_shot_successes;
    if (!(g + e.cost < s.incumbent.cost)) continue;
    s.incumbent.cost = g + e.cost;
    s.incumbent.goal = gi;
    std::uint32_t root = id;
    while (s.nodes[root].parent != Search::kNone) root = s.nodes[root].parent;
    s.incumbent.start = s.nodes[root].x;
    s.incumbent.trajectory = chainTo(id);
    s.incumbent.trajectory.append(e.trajectory);
    best_cost_ = s.incumbent.cost;
    ++stats_.improvements;
    if (stats_.first_solution_time_s < 0) {
      stats_.first_solution_time_s = elapsed();
      stats_.first_solution_cost = s.incumbent.cost;
    }
  }
}

void KinodynamicAstar::noteClosest(std::uint32_t id) {
  Search& s = *search_;
  adapters::fromKinoState(s.nodes[id].x, s.scratch);
  double d = std::numeric_limits<double>::infinity();
  pdef_->getGoal()->isSatisfied(s.scratch, &d);
  if (d < s.closest_distance) {
    s.closest_distance = d;
    s.closest = id;
  }
}

}  // namespace ompl_kino_ro::planners
