// KinoRRTstar: parameters, setup, clear, planner data, publishing and the final validation.
// The search loop itself is in kino_rrt_star_search.cpp.
#include "ompl_kino_ro/planners/kino_rrt_star.h"
#include "ompl_kino_ro/dynamics/trajectory_cost.h"

#include <ompl/base/PlannerData.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/util/Exception.h>
#include <ompl/util/RandomNumbers.h>
#include <ompl/util/String.h>
#include <algorithm>
#include <cmath>
#include <type_traits>
#include <variant>

#include "ompl_kino_ro/adapters/time_jerk_objective.h"
#include "ompl_kino_ro/adapters/trajectory_path.h"
#include "ompl_kino_ro/adapters/triple_integrator_state_space.h"
#include "ompl_kino_ro/adapters/world_validity_checker.h"
#include "ompl_kino_ro/evaluation/trajectory_validator.h"
#include "planners/edge_connector.h"
#include "planners/guide_path.h"
#include "planners/guide_sampler.h"
#include "planners/kino_tree.h"
#include "planners/position_index.h"
#include "planners/solution_sampler.h"

#include "ompl_kino_ro/optimization/proposed_refiner.h"

namespace ompl_kino_ro::planners {

namespace ob = ::ompl::base;
namespace oc = ::ompl::control;

namespace {

// Planned edges keep this relative distance from the limits, so that the PathControl states
// (re-propagated, a few 1e-5 off the exact trajectory) still pass the validity checker.
constexpr double kLimitMargin = 1e-3;

}  // namespace

KinoRRTstar::KinoRRTstar(const oc::SpaceInformationPtr& si)
    : ob::Planner(si, "kRRTstar"), siC_(si.get()), tree_(std::make_unique<KinoTree>()) {
  if (!si) throw ::ompl::Exception("KinoRRTstar: null SpaceInformation");
  specs_.approximateSolutions = true;
  specs_.optimizingPaths = true;
  specs_.directed = true;
  specs_.canReportIntermediateSolutions = true;
  specs_.recognizedGoal = ob::GOAL_SAMPLEABLE_REGION;

  declareParameters();

  addPlannerProgressProperty("best cost REAL", [this] { return ::ompl::toString(best_cost_.load()); });
  addPlannerProgressProperty("iterations INTEGER", [this] { return std::to_string(iterations_.load()); });
  addPlannerProgressProperty("tree size INTEGER", [this] { return std::to_string(tree_size_.load()); });
  addPlannerProgressProperty("ro calls INTEGER", [this] { return std::to_string(ro_calls_.load()); });
  addPlannerProgressProperty("ro successes INTEGER", [this] { return std::to_string(ro_successes_.load()); });
  clear();
}

KinoRRTstar::~KinoRRTstar() { freeMemory(); }

// --- parameters -------------------------------------------------------------------------------

void KinoRRTstar::declareParameters() {
  // One OMPL parameter per row of the table, with the row's type, range suggestion and setter.
  for (const auto& row : kinoRRTstarParameters().parameters()) {
    std::visit(
        [&](const auto& field) {
          using T = std::remove_reference_t<decltype(field(options_))>;
          const std::string name = row.name;
          params_.declareParam<T>(
              name, [this, name](T v) { set(name, v); }, [this, field] { return field(options_); });
          if (!row.range.empty()) params_[name].setRangeSuggestion(row.range);
        },
        row.field);
  }
}

void KinoRRTstar::afterChange(const std::string& name) {
  if (kinoRRTstarParameters().at(name).needs_setup) setup_ = false;
  if (name == "seed") rng_seeded_ = false;
}

void KinoRRTstar::setOptions(const KinoRRTstarOptions& options) {
  options.validate();
  options_ = options;
  setup_ = false;
  rng_seeded_ = false;
}

void KinoRRTstar::setParameter(const std::string& name, const std::string& value) {
  kinoRRTstarParameters().setFromString(options_, name, value);
  afterChange(name);
}

// --- lifecycle --------------------------------------------------------------------------------

void KinoRRTstar::setup() {
  ob::Planner::setup();
  const auto* checker = dynamic_cast<const adapters::WorldValidityChecker*>(si_->getStateValidityChecker().get());
  if (!checker)
    throw ::ompl::Exception(
        "KinoRRTstar: the state validity checker must be an adapters::WorldValidityChecker "
        "(build the problem with adapters::KinoSetup)");
  if (si_->getStateDimension() != 9) throw ::ompl::Exception("KinoRRTstar: needs the 9-D triple-integrator space");
  world_ = checker->world();
  limits_ = checker->limits();
  if (options_.v_max > 0) limits_.v_max = options_.v_max;
  if (options_.a_max > 0) limits_.a_max = options_.a_max;
  if (options_.j_max > 0) limits_.j_max = options_.j_max;
  edge_limits_ = {limits_.v_max * (1 - kLimitMargin), limits_.a_max * (1 - kLimitMargin),
                  limits_.j_max * (1 - kLimitMargin)};
  resolveProblemSettings();
  const EdgeOptions eo{edge_limits_, rho_, options_.time_enlargement, options_.regional.optimizer};
  connector_ = std::make_unique<EdgeConnector>(world_, eo, options_.regional.enabled);
  if (options_.regional.enabled && !connector_->regionalAvailable())
    OMPL_WARN("%s: regional optimization requested but the optimization layer has no RegionalOptimizer",
              getName().c_str());
}

void KinoRRTstar::resolveProblemSettings() {
  std::shared_ptr<adapters::TimeJerkObjective> ours;
  if (pdef_) ours = std::dynamic_pointer_cast<adapters::TimeJerkObjective>(pdef_->getOptimizationObjective());
  // control::SST's setup() may have installed PathLength into a shared pdef: fall back to ours.
  rho_ = options_.rho > 0 ? options_.rho : (ours ? ours->rho() : dynamics::kDefaultRho);
  objective_ = ours && ours->rho() == rho_ ? ours : std::make_shared<adapters::TimeJerkObjective>(si_, rho_);
}

void KinoRRTstar::freeMemory() {
  for (TreeNode& n : tree_->nodes())
    if (n.state) si_->freeState(n.state);
  tree_->clear();
}

void KinoRRTstar::clear() {
  ob::Planner::clear();
  freeMemory();
  roots_.clear();
  goals_.clear();
  guide_path_.clear();
  sampler_.reset();
  index_.reset();
  closest_ = nullptr;
  closest_distance_ = std::numeric_limits<double>::infinity();
  published_cost_ = std::numeric_limits<double>::infinity();
  front_end_ = {};
  solution_ = {};
  stats_ = Statistics{};
  initialized_ = false;
  if (connector_) connector_->resetCounters();
  if (options_.seed != 0) {
    rng_.seed(options_.seed);
  } else {
    ::ompl::RNG r;  // seeded from OMPL's global seed sequence
    rng_.seed(static_cast<std::uint64_t>(r.uniformInt(1, std::numeric_limits<int>::max())));
  }
  rng_seeded_ = true;
  best_cost_ = std::numeric_limits<double>::infinity();
  iterations_ = 0;
  tree_size_ = 0;
  ro_calls_ = 0;
  ro_successes_ = 0;
}

void KinoRRTstar::getPlannerData(ob::PlannerData& data) const {
  ob::Planner::getPlannerData(data);
  for (const TreeNode& n : tree_->nodes()) {
    if (!n.state) continue;
    if (!n.parent)
      data.addStartVertex(ob::PlannerDataVertex(n.state));
    else if (n.goal)
      data.addGoalVertex(ob::PlannerDataVertex(n.state));
    else
      data.addVertex(ob::PlannerDataVertex(n.state));
  }
  for (const TreeNode& n : tree_->nodes())
    if (n.parent && n.state && n.parent->state)
      data.addEdge(ob::PlannerDataVertex(n.parent->state), ob::PlannerDataVertex(n.state), ob::PlannerDataEdge(),
                   ob::Cost(n.edge.cost));
  data.properties["first solution time REAL"] = ::ompl::toString(stats_.first_solution_time_s);
  data.properties["first solution cost REAL"] = ::ompl::toString(stats_.first_solution_cost);
  data.properties["front end cost REAL"] = ::ompl::toString(stats_.front_end_cost);
  data.properties["guide time REAL"] = ::ompl::toString(stats_.guide_time_s);
  data.properties["refiner time REAL"] = ::ompl::toString(stats_.refine_time_s);
  data.properties["refined BOOLEAN"] = stats_.refined ? "1" : "0";
  data.properties["validated BOOLEAN"] = stats_.validated ? "1" : "0";
  data.properties["validation time REAL"] = ::ompl::toString(stats_.validation_time_s);
  data.properties["steer calls per sample REAL"] = ::ompl::toString(stats_.steerCallsPerSample());
  data.properties["ro time REAL"] = ::ompl::toString(stats_.ro_time_s);
  data.properties["ro skipped by budget INTEGER"] = std::to_string(stats_.ro_skipped_budget);
  data.properties["improvements INTEGER"] = std::to_string(stats_.improvements);
}

bool KinoRRTstar::treeIsConsistent() const {
  const auto same = [](const dynamics::KinoState& x, const dynamics::KinoState& y) {
    return dynamics::statesClose(x, y, 1e-6);
  };
  for (const TreeNode& n : tree_->nodes()) {
    if (!n.parent) {
      if (n.cost != 0.0) return false;
      continue;
    }
    if (std::abs(n.cost - (n.parent->cost + n.edge.cost)) > 1e-9 * std::max(1.0, n.cost)) return false;
    // The stored edge cost is the edge's own J = ρT + ½∫|j|².
    const double J = dynamics::trajectoryCost(n.edge.trajectory, rho_);
    if (std::abs(n.edge.cost - J) > 1e-6 * std::max(1.0, J)) return false;
    const auto& segs = n.edge.trajectory.segments();
    if (segs.empty() || !same(dynamics::stateAt(segs.front(), 0.0), n.parent->x) ||
        !same(dynamics::stateAt(segs.back(), segs.back().duration), n.x))
      return false;
    const auto& c = n.parent->children;
    if (std::find(c.begin(), c.end(), &n) == c.end()) return false;
  }
  return true;
}

// --- solutions --------------------------------------------------------------------------------

double KinoRRTstar::elapsed() const { return std::chrono::duration<double>(Clock::now() - solve_start_).count(); }

TreeNode* KinoRRTstar::bestGoal() const {
  TreeNode* best = nullptr;
  for (const GoalTarget& g : goals_)
    if (g.node && (!best || g.node->cost < best->cost)) best = g.node;
  return best;
}

void KinoRRTstar::publish(const core::PiecewiseTrajectory& t, double cost, bool approximate, double difference) {
  auto path = std::make_shared<adapters::TrajectoryPath>(std::static_pointer_cast<oc::SpaceInformation>(si_), t, rho_);
  ob::PlannerSolution sol(path);
  sol.setPlannerName(getName());
  if (approximate) sol.setApproximate(difference);
  // Always: without it, OMPL ranks exact solutions by PathControl::length().
  sol.setOptimized(objective_, ob::Cost(cost), objective_->isSatisfied(ob::Cost(cost)));
  pdef_->addSolutionPath(sol);
}

void KinoRRTstar::publishIfImproved() {
  const TreeNode* g = bestGoal();
  if (!g || !(g->cost < published_cost_ - 1e-9 * std::max(1.0, g->cost))) return;
  published_cost_ = g->cost;
  best_cost_ = g->cost;
  ++stats_.improvements;
  if (stats_.first_solution_time_s < 0) {
    stats_.first_solution_time_s = elapsed();
    stats_.first_solution_cost = g->cost;
  }
  publish(tree_->trajectoryTo(g), g->cost, false, 0.0);
  // OMPL's intermediate-solution report (specs_.canReportIntermediateSolutions): the tree states
  // from the root to the goal, in that order, and the tree cost.
  if (const auto& report = pdef_->getIntermediateSolutionCallback()) {
    std::vector<const ob::State*> states;
    for (const TreeNode* n = g; n; n = n->parent) states.push_back(n->state);
    std::reverse(states.begin(), states.end());
    report(this, states, ob::Cost(g->cost));
  }
}

bool KinoRRTstar::validateAndPublish(const core::PiecewiseTrajectory& t, const TreeNode* goal) {
  const auto t0 = Clock::now();
  const TreeNode* root = goal;
  while (root->parent) root = root->parent;
  const evaluation::TrajectoryValidator validator(world_, limits_);
  const evaluation::ValidationReport report = validator.validate(t, root->x, goal->x);
  stats_.validation_time_s += std::chrono::duration<double>(Clock::now() - t0).count();
  stats_.validation_message = report.message;
  if (!report.valid) return false;
  pdef_->clearSolutionPaths();
  const double J = dynamics::trajectoryCost(t, rho_);
  publish(t, J, false, 0.0);
  solution_ = t;
  stats_.validated = true;
  return true;
}

ob::PlannerStatus KinoRRTstar::finish() {
  TreeNode* g = bestGoal();
  if (g) {
    front_end_ = tree_->trajectoryTo(g);
    stats_.front_end_cost = g->cost;
    if (options_.refine) {
      const auto t0 = Clock::now();
      const optimization::ProposedRefiner refiner(world_, limits_, rho_);
      const optimization::RefineResult rr = refiner.refine(front_end_);
      stats_.refine_time_s = std::chrono::duration<double>(Clock::now() - t0).count();
      if (rr.success && validateAndPublish(rr.trajectory, g)) {
        stats_.refined = true;
        stats_.solve_time_s = elapsed();
        return ob::PlannerStatus::EXACT_SOLUTION;
      }
      if (rr.success)
        OMPL_INFORM("%s: refined trajectory rejected by the independent check (%s); returning the front-end one",
                    getName().c_str(), stats_.validation_message.c_str());
    }
    if (validateAndPublish(front_end_, g)) {
      stats_.solve_time_s = elapsed();
      return ob::PlannerStatus::EXACT_SOLUTION;
    }
    OMPL_ERROR("%s: the tree solution failed the independent check (%s); not reported as exact", getName().c_str(),
               stats_.validation_message.c_str());
    pdef_->clearSolutionPaths();
  }
  stats_.solve_time_s = elapsed();
  if (closest_ && closest_->parent) {
    const core::PiecewiseTrajectory t = tree_->trajectoryTo(closest_);
    publish(t, closest_->cost, true, closest_distance_);
    solution_ = t;
    return ob::PlannerStatus::APPROXIMATE_SOLUTION;
  }
  return ob::PlannerStatus::TIMEOUT;
}

}  // namespace ompl_kino_ro::planners
