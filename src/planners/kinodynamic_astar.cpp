// KinodynamicAstar: parameters, setup, clear, planner data, the final trajectory, its
// validation and publishing. The search itself is in kinodynamic_astar_search.cpp.
#include "ompl_kino_ro/planners/kinodynamic_astar.h"

#include <ompl/base/PlannerData.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/util/Console.h>
#include <ompl/util/String.h>
#include <algorithm>
#include <cmath>

#include "kinodynamic_astar_search.h"
#include "ompl_kino_ro/dynamics/cost_lower_bound.h"
#include "ompl_kino_ro/ompl/time_jerk_objective.h"
#include "ompl_kino_ro/ompl/trajectory_validator.h"
#include "ompl_kino_ro/ompl/triple_integrator_state_space.h"
#include "ompl_kino_ro/planners/planner_support.h"

namespace ompl_kino_ro::planners {

namespace ob = ::ompl::base;
namespace oc = ::ompl::control;

namespace {

constexpr const char* kWho = "KinodynamicAstar";

/// One parameter's range, written once: checked by the setter, offered to OMPL as the suggestion.
struct ParamRange {
  double lo, step, hi;
  void check(double v, const char* name) const { requireRange(v, lo, hi, kWho, name); }
  std::string suggestion(bool integer) const {
    if (integer)
      return std::to_string(static_cast<long>(lo)) + ":" + std::to_string(static_cast<long>(step)) + ":" +
             std::to_string(static_cast<long>(hi));
    return ::ompl::toString(lo) + ":" + ::ompl::toString(step) + ":" + ::ompl::toString(hi);
  }
};

constexpr ParamRange kRhoRange{0, 1, 1000};
constexpr ParamRange kVelocityRange{0, 0.5, 50};
constexpr ParamRange kAccelerationRange{0, 0.5, 50};
constexpr ParamRange kJerkRange{0, 1, 200};
constexpr ParamRange kJerkLevelsRange{2, 1, 9};
constexpr ParamRange kPrimitiveJerkRange{0, 0.5, 200};
constexpr ParamRange kPrimitiveDurationRange{0.05, 0.05, 2};
constexpr ParamRange kDurationLevelsRange{1, 1, 4};
constexpr ParamRange kPositionCellRange{0.05, 0.05, 5};
constexpr ParamRange kVelocityCellRange{0.05, 0.05, 5};
constexpr ParamRange kCellRefinementRange{0, 1, 6};
constexpr ParamRange kHeuristicWeightRange{1, 0.1, 10};
constexpr ParamRange kGoalShotDistanceRange{0, 1, 1000};
constexpr ParamRange kGeodesicCellRange{0.1, 0.05, 2};
constexpr ParamRange kMaxNodesRange{1000, 1000, 50'000'000};

}  // namespace

KinodynamicAstar::KinodynamicAstar(const oc::SpaceInformationPtr& si) : ob::Planner(si, "kAstar") {
  if (!si) throw ::ompl::Exception("KinodynamicAstar: null SpaceInformation");
  specs_.approximateSolutions = true;
  specs_.optimizingPaths = true;
  specs_.directed = true;
  specs_.recognizedGoal = ob::GOAL_SAMPLEABLE_REGION;

  using P = KinodynamicAstar;
  declareParam<double>("rho", this, &P::setRho, &P::getRho, kRhoRange.suggestion(false));
  declareParam<double>("v_max", this, &P::setVMax, &P::getVMax, kVelocityRange.suggestion(false));
  declareParam<double>("a_max", this, &P::setAMax, &P::getAMax, kAccelerationRange.suggestion(false));
  declareParam<double>("j_max", this, &P::setJMax, &P::getJMax, kJerkRange.suggestion(false));
  declareParam<int>("jerk_levels", this, &P::setJerkLevels, &P::getJerkLevels, kJerkLevelsRange.suggestion(true));
  declareParam<double>("primitive_jerk", this, &P::setPrimitiveJerk, &P::getPrimitiveJerk,
                       kPrimitiveJerkRange.suggestion(false));
  declareParam<double>("primitive_jerk_min", this, &P::setPrimitiveJerkMin, &P::getPrimitiveJerkMin,
                       kPrimitiveJerkRange.suggestion(false));
  declareParam<double>("primitive_duration", this, &P::setPrimitiveDuration, &P::getPrimitiveDuration,
                       kPrimitiveDurationRange.suggestion(false));
  declareParam<int>("duration_levels", this, &P::setDurationLevels, &P::getDurationLevels,
                    kDurationLevelsRange.suggestion(true));
  declareParam<double>("position_cell", this, &P::setPositionCell, &P::getPositionCell,
                       kPositionCellRange.suggestion(false));
  declareParam<double>("velocity_cell", this, &P::setVelocityCell, &P::getVelocityCell,
                       kVelocityCellRange.suggestion(false));
  declareParam<int>("cell_refinement_levels", this, &P::setCellRefinementLevels, &P::getCellRefinementLevels,
                    kCellRefinementRange.suggestion(true));
  declareParam<double>("heuristic_weight", this, &P::setHeuristicWeight, &P::getHeuristicWeight,
                       kHeuristicWeightRange.suggestion(false));
  declareParam<double>("initial_weight", this, &P::setInitialWeight, &P::getInitialWeight,
                       kHeuristicWeightRange.suggestion(false));
  declareParam<bool>("limit_aware_heuristic", this, &P::setLimitAwareHeuristic, &P::getLimitAwareHeuristic, "0,1");
  declareParam<bool>("geodesic_guidance", this, &P::setGeodesicGuidance, &P::getGeodesicGuidance, "0,1");
  declareParam<double>("geodesic_cell", this, &P::setGeodesicCell, &P::getGeodesicCell,
                       kGeodesicCellRange.suggestion(false));
  declareParam<double>("goal_shot_distance", this, &P::setGoalShotDistance, &P::getGoalShotDistance,
                       kGoalShotDistanceRange.suggestion(false));
  declareParam<bool>("time_enlargement", this, &P::setTimeEnlargement, &P::getTimeEnlargement, "0,1");
  declareParam<int>("max_nodes", this, &P::setMaxNodes, &P::getMaxNodes, kMaxNodesRange.suggestion(true));

  addPlannerProgressProperty("best cost REAL", [this] { return ::ompl::toString(best_cost_.load()); });
  addPlannerProgressProperty("expansions INTEGER", [this] { return std::to_string(expansions_.load()); });
  addPlannerProgressProperty("open size INTEGER", [this] { return std::to_string(open_size_.load()); });
}

KinodynamicAstar::~KinodynamicAstar() { freeMemory(); }

// --- parameters -------------------------------------------------------------------------------
// Every change that alters the search space or the costs invalidates a search in progress.

void KinodynamicAstar::setRho(double rho) {
  kRhoRange.check(rho, "rho");
  options_.rho = rho;
  setup_ = false;
}
void KinodynamicAstar::setVMax(double v) {
  kVelocityRange.check(v, "v_max");
  options_.v_max = v;
  setup_ = false;
}
void KinodynamicAstar::setAMax(double a) {
  kAccelerationRange.check(a, "a_max");
  options_.a_max = a;
  setup_ = false;
}
void KinodynamicAstar::setJMax(double j) {
  kJerkRange.check(j, "j_max");
  options_.j_max = j;
  setup_ = false;
}
void KinodynamicAstar::setJerkLevels(int n) {
  kJerkLevelsRange.check(n, "jerk_levels");
  options_.jerk_levels = n;
  setup_ = false;
}
void KinodynamicAstar::setPrimitiveJerk(double j) {
  kPrimitiveJerkRange.check(j, "primitive_jerk");
  options_.primitive_jerk = j;
  setup_ = false;
}
void KinodynamicAstar::setPrimitiveJerkMin(double j) {
  kPrimitiveJerkRange.check(j, "primitive_jerk_min");
  options_.primitive_jerk_min = j;
  setup_ = false;
}
void KinodynamicAstar::setPrimitiveDuration(double s) {
  kPrimitiveDurationRange.check(s, "primitive_duration");
  options_.primitive_duration = s;
  setup_ = false;
}
void KinodynamicAstar::setDurationLevels(int n) {
  kDurationLevelsRange.check(n, "duration_levels");
  options_.duration_levels = n;
  setup_ = false;
}
void KinodynamicAstar::setPositionCell(double m) {
  kPositionCellRange.check(m, "position_cell");
  options_.position_cell = m;
  setup_ = false;
}
void KinodynamicAstar::setVelocityCell(double mps) {
  kVelocityCellRange.check(mps, "velocity_cell");
  options_.velocity_cell = mps;
  setup_ = false;
}
void KinodynamicAstar::setCellRefinementLevels(int n) {
  kCellRefinementRange.check(n, "cell_refinement_levels");
  options_.cell_refinement_levels = n;
  setup_ = false;
}
void KinodynamicAstar::setHeuristicWeight(double w) {
  kHeuristicWeightRange.check(w, "heuristic_weight");
  options_.heuristic_weight = w;
  setup_ = false;
}
void KinodynamicAstar::setInitialWeight(double w) {
  kHeuristicWeightRange.check(w, "initial_weight");
  options_.initial_weight = w;
  setup_ = false;
}
void KinodynamicAstar::setGeodesicGuidance(bool on) {
  options_.geodesic_guidance = on;
  setup_ = false;
}
void KinodynamicAstar::setGeodesicCell(double m) {
  kGeodesicCellRange.check(m, "geodesic_cell");
  options_.geodesic_cell = m;
  setup_ = false;
}
void KinodynamicAstar::setGoalShotDistance(double m) {
  kGoalShotDistanceRange.check(m, "goal_shot_distance");
  options_.goal_shot_distance = m;
  setup_ = false;
}
void KinodynamicAstar::setMaxNodes(int n) {
  kMaxNodesRange.check(n, "max_nodes");
  options_.max_nodes = n;
}

// --- lifecycle --------------------------------------------------------------------------------

void KinodynamicAstar::setup() {
  ob::Planner::setup();
  const ProblemWorld pw = problemWorld(*si_, {options_.v_max, options_.a_max, options_.j_max}, kWho);
  world_ = pw.world;
  limits_ = pw.limits;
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
  data.properties["search time REAL"] = ::ompl::toString(stats_.search_time_s);
  data.properties["guidance time REAL"] = ::ompl::toString(stats_.guidance_time_s);
  data.properties["validation time REAL"] = ::ompl::toString(stats_.validation_time_s);
  data.properties["validated BOOLEAN"] = stats_.validated ? "1" : "0";
  data.properties["converged BOOLEAN"] = stats_.converged ? "1" : "0";
  data.properties["exhausted BOOLEAN"] = stats_.exhausted ? "1" : "0";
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
    const adapters::TrajectoryValidator validator(world_, limits_);
    const adapters::ValidationReport report = validator.validate(t, s.incumbent.start, s.goals[s.incumbent.goal]);
    stats_.validation_time_s = std::chrono::duration<double>(Clock::now() - t0).count();
    stats_.validation_message = report.message;
    if (report.valid) {
      const double J = adapters::trajectoryCost(t, rho_);
      publishTrajectory(pdef_, si_, getName(), {rho_, objective_}, t, J, false, 0.0);
      solution_ = t;
      stats_.validated = true;
      best_cost_ = J;
      stats_.solve_time_s = elapsed();
      return ob::PlannerStatus::EXACT_SOLUTION;
    }
    OMPL_ERROR("%s: the solution failed the independent check (%s); not reported as exact", getName().c_str(),
               report.message.c_str());
  }
  stats_.solve_time_s = elapsed();
  if (s.closest != Search::kNone && s.nodes[s.closest].parent != Search::kNone) {
    const core::PiecewiseTrajectory t = chainTo(s.closest);
    publishTrajectory(pdef_, si_, getName(), {rho_, objective_}, t, s.nodes[s.closest].g, true, s.closest_distance);
    solution_ = t;
    return ob::PlannerStatus::APPROXIMATE_SOLUTION;
  }
  return stats_.exhausted ? ob::PlannerStatus::ABORT : ob::PlannerStatus::TIMEOUT;
}

}  // namespace ompl_kino_ro::planners
