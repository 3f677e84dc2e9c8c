// KinodynamicAstar: parameters, setup, clear, planner data, the final trajectory, its
// validation and publishing. The search itself is in kinodynamic_astar_search.cpp.
#include "ompl_kino_ro/planners/kinodynamic_astar.h"

#include <ompl/base/PlannerData.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/util/Console.h>
#include <ompl/util/String.h>
#include <algorithm>
#include <cmath>

#include "core/thread_cpu_time.h"
#include "ompl_kino_ro/adapters/time_jerk_objective.h"
#include "ompl_kino_ro/adapters/triple_integrator_state_space.h"
#include "ompl_kino_ro/dynamics/cost_lower_bound.h"
#include "ompl_kino_ro/evaluation/trajectory_validator.h"
#include "planners/kinodynamic_astar_search.h"
#include "planners/planner_support.h"

namespace ompl_kino_ro::planners {

namespace ob = ::ompl::base;
namespace oc = ::ompl::control;

namespace {
constexpr const char* kWho = "KinodynamicAstar";
}  // namespace

KinodynamicAstar::KinodynamicAstar(const oc::SpaceInformationPtr& si) : ob::Planner(si, "kAstar") {
  if (!si) throw ::ompl::Exception("KinodynamicAstar: null SpaceInformation");
  specs_.approximateSolutions = true;
  specs_.optimizingPaths = true;
  specs_.directed = true;
  specs_.recognizedGoal = ob::GOAL_SAMPLEABLE_REGION;

  declareParameters();

  addPlannerProgressProperty("best cost REAL", [this] { return ::ompl::toString(best_cost_.load()); });
  addPlannerProgressProperty("expansions INTEGER", [this] { return std::to_string(expansions_.load()); });
  addPlannerProgressProperty("open size INTEGER", [this] { return std::to_string(open_size_.load()); });
}

KinodynamicAstar::~KinodynamicAstar() { freeMemory(); }

// --- parameters -------------------------------------------------------------------------------

void KinodynamicAstar::declareParameters() {
  declareTableParameters(params_, kinodynamicAstarParameters(), options_,
                         [this](const std::string& name, auto v) { set(name, v); });
}

// A change of the search space or of the costs invalidates a search in progress (setup() drops it).
void KinodynamicAstar::afterChange(const std::string& name) {
  if (kinodynamicAstarParameters().at(name).needs_setup) setup_ = false;
}

void KinodynamicAstar::setOptions(const KinodynamicAstarOptions& options) {
  options.validate();
  options_ = options;
  setup_ = false;
}

void KinodynamicAstar::setParameter(const std::string& name, const std::string& value) {
  kinodynamicAstarParameters().setFromString(options_, name, value);
  afterChange(name);
}

// --- lifecycle --------------------------------------------------------------------------------

void KinodynamicAstar::setup() {
  ob::Planner::setup();
  // The planner's limits may only tighten the problem's: exact solutions are checked against limits_.
  const ProblemWorld pw = problemWorld(*si_, dynamics::DynamicLimits{0.0, 0.0, 0.0}, kWho);
  world_ = pw.world;
  limits_ = tightenedLimits(pw.limits, {options_.v_max, options_.a_max, options_.j_max}, getName());
  edge_limits_ = edgeLimits(limits_);
  const ResolvedObjective r = resolveObjective(si_, pdef_, options_.rho);
  rho_ = r.rho;
  objective_ = r.objective;
  search_.reset();  // a new setup (parameters, problem) starts a new search
}

void KinodynamicAstar::freeMemory() {
  if (search_ && search_->scratch) si_->freeState(search_->scratch);
  for (ob::State* s : data_states_) si_->freeState(s);
  data_states_.clear();
  search_.reset();
}

void KinodynamicAstar::clear() {
  ob::Planner::clear();
  freeMemory();
  solution_ = {};
  stats_ = Statistics{};
  best_cost_ = std::numeric_limits<double>::infinity();
  expansions_ = 0;
  open_size_ = 0;
}

double KinodynamicAstar::elapsed() const { return std::chrono::duration<double>(Clock::now() - solve_start_).count(); }

double KinodynamicAstar::heuristic(const dynamics::KinoState& x) const {
  if (!search_) throw ::ompl::Exception("KinodynamicAstar::heuristic: no search has started");
  double h = std::numeric_limits<double>::infinity();
  for (std::size_t g = 0; g < search_->goals.size(); ++g) h = std::min(h, goalBound(x, g));
  return h;
}

void KinodynamicAstar::getPlannerData(ob::PlannerData& data) const {
  ob::Planner::getPlannerData(data);
  data.properties["expansions INTEGER"] = std::to_string(stats_.expansions);
  data.properties["generated INTEGER"] = std::to_string(stats_.generated);
  data.properties["goal shots INTEGER"] = std::to_string(stats_.goal_shots);
  data.properties["first solution time REAL"] = ::ompl::toString(stats_.first_solution_time_s);
  data.properties["solve cpu time REAL"] = ::ompl::toString(stats_.solve_cpu_time_s);
  data.properties["search time REAL"] = ::ompl::toString(stats_.search_time_s);
  data.properties["guidance time REAL"] = ::ompl::toString(stats_.guidance_time_s);
  data.properties["validation time REAL"] = ::ompl::toString(stats_.validation_time_s);
  data.properties["validated BOOLEAN"] = stats_.validated ? "1" : "0";
  data.properties["converged BOOLEAN"] = stats_.converged ? "1" : "0";
  data.properties["exhausted BOOLEAN"] = stats_.exhausted ? "1" : "0";
  data.properties["interrupted BOOLEAN"] = stats_.interrupted ? "1" : "0";
  data.properties["fell back BOOLEAN"] = stats_.fell_back ? "1" : "0";
  if (!search_) return;
  // The expanded nodes and their (checked) primitives. The OMPL states are made here, owned by
  // the planner until clear().
  const auto& nodes = search_->nodes;
  std::vector<ob::State*> state(nodes.size(), nullptr);
  for (ob::State* s : data_states_) si_->freeState(s);
  data_states_.clear();
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    state[i] = si_->allocState();
    adapters::fromKinoState(nodes[i].x, state[i]);
    data_states_.push_back(state[i]);
    if (nodes[i].parent == Search::kNone)
      data.addStartVertex(ob::PlannerDataVertex(state[i]));
    else
      data.addVertex(ob::PlannerDataVertex(state[i]));
  }
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    const std::uint32_t p = nodes[i].parent;
    if (state[i] && p != Search::kNone && state[p])
      data.addEdge(ob::PlannerDataVertex(state[p]), ob::PlannerDataVertex(state[i]), ob::PlannerDataEdge(),
                   ob::Cost(nodes[i].g - nodes[p].g));
  }
}

// --- the result -------------------------------------------------------------------------------

core::PiecewiseTrajectory KinodynamicAstar::chainTo(std::uint32_t id) const {
  std::vector<std::uint32_t> chain;
  for (std::uint32_t n = id; search_->nodes[n].parent != Search::kNone; n = search_->nodes[n].parent)
    chain.push_back(n);
  std::reverse(chain.begin(), chain.end());
  // One cubic per run of equal jerks (the motion under constant jerk is one cubic), started at
  // the exact state of the run's first node.
  core::PiecewiseTrajectory t;
  for (std::size_t i = 0; i < chain.size();) {
    const Search::Node& first = search_->nodes[chain[i]];
    const JerkPrimitive& prim = search_->primitives[first.primitive];
    const dynamics::KinoState& from = search_->nodes[first.parent].x;
    double duration = prim.duration_s * first.repeat;
    std::size_t k = i + 1;
    while (k < chain.size() && search_->primitives[search_->nodes[chain[k]].primitive].jerk == prim.jerk) {
      const Search::Node& next = search_->nodes[chain[k]];
      duration += search_->primitives[next.primitive].duration_s * next.repeat;
      ++k;
    }
    t.append(dynamics::constantJerkSegment(from, prim.jerk, duration));
    i = k;
  }
  return t;
}

ob::PlannerStatus KinodynamicAstar::finish() {
  Search& s = *search_;
  stats_.nodes = s.nodes.size();
  stats_.search_time_s = elapsed();
  pdef_->clearSolutionPaths();
  solution_ = {};
  if (std::isfinite(s.incumbent.cost)) {
    const core::PiecewiseTrajectory& t = s.incumbent.trajectory;
    const auto t0 = Clock::now();
    const evaluation::TrajectoryValidator validator(world_, limits_);
    const evaluation::ValidationReport report = validator.validate(t, s.incumbent.start, s.goals[s.incumbent.goal]);
    stats_.validation_time_s = std::chrono::duration<double>(Clock::now() - t0).count();
    stats_.validation_message = report.message;
    if (report.valid) {
      const double J = dynamics::trajectoryCost(t, rho_);
      publishTrajectory(pdef_, si_, getName(), {rho_, objective_}, t, J, false, 0.0);
      solution_ = t;
      stats_.validated = true;
      best_cost_ = J;
      stats_.solve_time_s = elapsed();
      stats_.solve_cpu_time_s = core::threadCpuSeconds() - solve_start_cpu_s_;
      return ob::PlannerStatus::EXACT_SOLUTION;
    }
    OMPL_ERROR("%s: the solution failed the independent check (%s); not reported as exact", getName().c_str(),
               report.message.c_str());
  }
  stats_.solve_time_s = elapsed();
  stats_.solve_cpu_time_s = core::threadCpuSeconds() - solve_start_cpu_s_;
  if (s.closest != Search::kNone && s.nodes[s.closest].parent != Search::kNone) {
    const core::PiecewiseTrajectory t = chainTo(s.closest);
    publishTrajectory(pdef_, si_, getName(), {rho_, objective_}, t, s.nodes[s.closest].g, true, s.closest_distance);
    solution_ = t;
    return ob::PlannerStatus::APPROXIMATE_SOLUTION;
  }
  return stats_.exhausted ? ob::PlannerStatus::ABORT : ob::PlannerStatus::TIMEOUT;
}

}  // namespace ompl_kino_ro::planners
