// KinoRRTstar: parameters, setup, clear and planner data. The search loop is in
// kino_rrt_star_search.cpp, shortcutting of the best solution in kino_rrt_star_shortcut.cpp,
// checking, publishing and the refine step in kino_rrt_star_solutions.cpp.
#include "ompl_kino_ro/planners/kino_rrt_star.h"
#include "ompl_kino_ro/dynamics/trajectory_cost.h"

#include <ompl/base/PlannerData.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/util/Exception.h>
#include <ompl/util/RandomNumbers.h>
#include <ompl/util/String.h>
#include <algorithm>
#include <cmath>

#include "ompl_kino_ro/adapters/time_jerk_objective.h"
#include "ompl_kino_ro/adapters/trajectory_path.h"
#include "ompl_kino_ro/adapters/triple_integrator_state_space.h"
#include "ompl_kino_ro/adapters/world_validity_checker.h"
#include "ompl_kino_ro/evaluation/trajectory_validator.h"
#include "planners/edge_connector.h"
#include "planners/guide_path.h"
#include "planners/guide_sampler.h"
#include "planners/kino_tree.h"
#include "planners/planner_support.h"
#include "planners/position_index.h"
#include "planners/solution_sampler.h"
#include "planners/solution_shortcut.h"

namespace ompl_kino_ro::planners {

namespace ob = ::ompl::base;
namespace oc = ::ompl::control;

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
  addPlannerProgressProperty("ro nodes INTEGER", [this] { return std::to_string(ro_nodes_.load()); });
  addPlannerProgressProperty("ro path edges INTEGER", [this] { return std::to_string(ro_path_edges_.load()); });
  clear();
}

KinoRRTstar::~KinoRRTstar() { freeMemory(); }

// --- parameters -------------------------------------------------------------------------------

void KinoRRTstar::declareParameters() {
  declareTableParameters(params_, kinoRRTstarParameters(), options_,
                         [this](const std::string& name, auto v) { set(name, v); });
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
  // Exact means exact for the problem: the check uses the validity checker's limits (KinoSetup's
  // SetupOptions); the planner's own limits may only tighten them.
  problem_limits_ = checker->limits();
  limits_ = tightenedLimits(problem_limits_, {options_.v_max, options_.a_max, options_.j_max}, getName());
  edge_limits_ = {limits_.v_max * (1 - kLimitMargin), limits_.a_max * (1 - kLimitMargin),
                  limits_.j_max * (1 - kLimitMargin)};
  validator_ = std::make_unique<evaluation::TrajectoryValidator>(world_, problem_limits_);
  resolveProblemSettings();
  optimization::RegionalOptimizerOptions ro = options_.regional.optimizer;
  ro.method = optimization::regionalMethodFromString(options_.regional.method);
  // On the work clock nothing in RO may depend on wall time: its local A* keeps its expansion cap only.
  if (roBudgetOnWorkClock()) ro.astar.max_time_s = 0.0;
  const EdgeOptions eo{edge_limits_, rho_, options_.time_enlargement, ro};
  connector_ = std::make_unique<EdgeConnector>(world_, eo, options_.regional.enabled);
  if (options_.regional.enabled && !connector_->regionalAvailable())
    OMPL_WARN("%s: regional optimization requested but the optimization layer has no RegionalOptimizer",
              getName().c_str());
}

void KinoRRTstar::resolveProblemSettings() {
  const ResolvedObjective r = resolveObjective(si_, pdef_, options_.rho);
  rho_ = r.rho;
  objective_ = r.objective;
}

void KinoRRTstar::seedRng() {
  rng_.seed(plannerSeed(options_.seed));
  rng_seeded_ = true;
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
  checked_cost_ = std::numeric_limits<double>::infinity();
  checked_ = {};
  front_end_ = {};
  solution_ = {};
  stats_ = Statistics{};
  initialized_ = false;
  if (connector_) connector_->resetCounters();
  seedRng();
  best_cost_ = std::numeric_limits<double>::infinity();
  iterations_ = 0;
  tree_size_ = 0;
  ro_calls_ = 0;
  ro_successes_ = 0;
  ro_nodes_ = 0;
  ro_path_edges_ = 0;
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
  data.properties["first exact solution time REAL"] = ::ompl::toString(stats_.first_exact_solution_time_s);
  data.properties["first solution cost REAL"] = ::ompl::toString(stats_.first_solution_cost);
  data.properties["front end cost REAL"] = ::ompl::toString(stats_.front_end_cost);
  data.properties["guide time REAL"] = ::ompl::toString(stats_.guide_time_s);
  data.properties["refiner time REAL"] = ::ompl::toString(stats_.refine_time_s);
  data.properties["refined BOOLEAN"] = stats_.refined ? "1" : "0";
  data.properties["validated BOOLEAN"] = stats_.validated ? "1" : "0";
  data.properties["validation time REAL"] = ::ompl::toString(stats_.validation_time_s);
  data.properties["independent checks INTEGER"] = std::to_string(stats_.checks);
  data.properties["independent checks failed INTEGER"] = std::to_string(stats_.checks_failed);
  data.properties["finish time REAL"] = ::ompl::toString(stats_.finish_time_s);
  data.properties["ro qp solves INTEGER"] = std::to_string(stats_.ro_qp_solves);
  data.properties["steer calls per sample REAL"] = ::ompl::toString(stats_.steerCallsPerSample());
  data.properties["ro time REAL"] = ::ompl::toString(stats_.ro_time_s);
  data.properties["ro skipped by budget INTEGER"] = std::to_string(stats_.ro_skipped_budget);
  data.properties["ro eligible INTEGER"] = std::to_string(stats_.ro_eligible);
  data.properties["ro calls INTEGER"] = std::to_string(stats_.ro_calls);
  data.properties["ro successes INTEGER"] = std::to_string(stats_.ro_successes);
  data.properties["ro goal calls INTEGER"] = std::to_string(stats_.ro_goal_calls);
  data.properties["ro goal successes INTEGER"] = std::to_string(stats_.ro_goal_successes);
  data.properties["ro nodes INTEGER"] = std::to_string(stats_.ro_nodes);
  data.properties["ro edges INTEGER"] = std::to_string(stats_.ro_edges);
  data.properties["ro path edges INTEGER"] = std::to_string(stats_.ro_path_edges);
  data.properties["improvements INTEGER"] = std::to_string(stats_.improvements);
  data.properties["shortcut attempts INTEGER"] = std::to_string(stats_.shortcut_attempts);
  data.properties["shortcut successes INTEGER"] = std::to_string(stats_.shortcut_successes);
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

unsigned long KinoRRTstar::regionalEdgesOnPath(const TreeNode* goal) const {
  unsigned long n = 0;
  for (const TreeNode* v = goal; v->parent; v = v->parent) n += v->edge.regional ? 1 : 0;
  return n;
}

unsigned long KinoRRTstar::regionalEdgesInTree() const {
  unsigned long n = 0;
  for (const TreeNode& node : tree_->nodes()) n += node.parent && node.edge.regional ? 1 : 0;
  return n;
}

}  // namespace ompl_kino_ro::planners
