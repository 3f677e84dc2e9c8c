// KinoFMTstar: parameters, setup, clear and planner data. The batches and the dynamic programming
// are in kino_fmt_star_search.cpp.
#include "ompl_kino_ro/planners/kino_fmt_star.h"

#include <ompl/base/PlannerData.h>
#include <ompl/util/Exception.h>
#include <ompl/util/String.h>

#include "ompl_kino_ro/adapters/time_jerk_objective.h"
#include "planners/edge_connector.h"
#include "planners/kino_fmt_star_batch.h"
#include "planners/planner_support.h"

namespace ompl_kino_ro::planners {

namespace ob = ::ompl::base;
namespace oc = ::ompl::control;

KinoFMTstar::KinoFMTstar(const oc::SpaceInformationPtr& si) : ob::Planner(si, "kFMTstar") {
  if (!si) throw ::ompl::Exception("KinoFMTstar: null SpaceInformation");
  specs_.approximateSolutions = true;
  specs_.optimizingPaths = true;
  specs_.directed = true;
  specs_.recognizedGoal = ob::GOAL_SAMPLEABLE_REGION;
  declareParameters();
  addPlannerProgressProperty("best cost REAL", [this] { return ::ompl::toString(best_cost_.load()); });
  addPlannerProgressProperty("samples INTEGER", [this] { return std::to_string(samples_count_.load()); });
  addPlannerProgressProperty("batches INTEGER", [this] { return std::to_string(batches_count_.load()); });
  addPlannerProgressProperty("ro calls INTEGER", [this] { return std::to_string(ro_calls_.load()); });
  addPlannerProgressProperty("ro successes INTEGER", [this] { return std::to_string(ro_successes_.load()); });
}

KinoFMTstar::~KinoFMTstar() { freeBatch(); }

void KinoFMTstar::declareParameters() {
  declareTableParameters(params_, kinoFMTstarParameters(), options_,
                         [this](const std::string& name, auto v) { set(name, v); });
}

void KinoFMTstar::afterChange(const std::string& name) {
  if (kinoFMTstarParameters().at(name).needs_setup) setup_ = false;
  if (name == "seed") rng_seeded_ = false;
}

void KinoFMTstar::setOptions(const KinoFMTstarOptions& options) {
  options.validate();
  options_ = options;
  setup_ = false;
  rng_seeded_ = false;
}

void KinoFMTstar::setParameter(const std::string& name, const std::string& value) {
  kinoFMTstarParameters().setFromString(options_, name, value);
  afterChange(name);
}

void KinoFMTstar::setup() {
  ob::Planner::setup();
  // Exact means exact for the problem: the check uses the validity checker's limits; the planner's
  // own limits may only tighten them.
  const ProblemWorld pw = problemWorld(*si_, dynamics::DynamicLimits{0.0, 0.0, 0.0}, "KinoFMTstar");  // no overrides
  world_ = pw.world;
  problem_limits_ = pw.limits;
  limits_ = tightenedLimits(problem_limits_, {options_.v_max, options_.a_max, options_.j_max}, getName());
  edge_limits_ = edgeLimits(limits_);
  const ResolvedObjective r = resolveObjective(si_, pdef_, options_.rho);
  rho_ = r.rho;
  objective_ = r.objective;
  optimization::RegionalOptimizerOptions regional = options_.regional.optimizer;
  if (options_.deterministic) regional.astar.max_time_s = 0.0;  // its expansion cap alone
  connector_ = std::make_unique<EdgeConnector>(
      world_, EdgeOptions{edge_limits_, rho_, options_.time_enlargement, regional}, options_.regional.enabled);
}

void KinoFMTstar::freeBatch() {
  if (!batch_) return;
  for (TreeNode& n : batch_->tree.nodes())
    if (n.state) si_->freeState(n.state);
  batch_.reset();
}

void KinoFMTstar::clear() {
  ob::Planner::clear();
  freeBatch();
  starts_.clear();
  goals_.clear();
  samples_.clear();
  guide_path_.clear();
  solution_ = {};
  stats_ = Statistics{};
  rng_.seed(plannerSeed(options_.seed));
  rng_seeded_ = true;
  if (connector_) connector_->resetCounters();
  best_cost_ = std::numeric_limits<double>::infinity();
  samples_count_ = 0;
  batches_count_ = 0;
  ro_calls_ = 0;
  ro_successes_ = 0;
}

void KinoFMTstar::getPlannerData(ob::PlannerData& data) const {
  ob::Planner::getPlannerData(data);
  data.properties["batches INTEGER"] = std::to_string(stats_.batches);
  data.properties["samples INTEGER"] = std::to_string(stats_.samples);
  data.properties["expansions INTEGER"] = std::to_string(stats_.expansions);
  data.properties["edge checks INTEGER"] = std::to_string(stats_.edge_checks);
  data.properties["edge checks skipped INTEGER"] = std::to_string(stats_.edge_checks_skipped);
  data.properties["goal shots INTEGER"] = std::to_string(stats_.goal_shots);
  data.properties["ro calls INTEGER"] = std::to_string(stats_.ro_calls);
  data.properties["ro successes INTEGER"] = std::to_string(stats_.ro_successes);
  data.properties["ro skipped by budget INTEGER"] = std::to_string(stats_.ro_skipped_budget);
  data.properties["guide time REAL"] = ::ompl::toString(stats_.guide_time_s);
  data.properties["first solution time REAL"] = ::ompl::toString(stats_.first_solution_time_s);
  data.properties["validated BOOLEAN"] = stats_.validated ? "1" : "0";
  data.properties["validation time REAL"] = ::ompl::toString(stats_.validation_time_s);
  if (!batch_) return;
  for (const TreeNode& n : batch_->tree.nodes()) {
    if (!n.state) continue;
    if (!n.parent)
      data.addStartVertex(ob::PlannerDataVertex(n.state));
    else if (n.goal)
      data.addGoalVertex(ob::PlannerDataVertex(n.state));
    else
      data.addVertex(ob::PlannerDataVertex(n.state));
  }
  for (const TreeNode& n : batch_->tree.nodes())
    if (n.parent && n.state && n.parent->state)
      data.addEdge(ob::PlannerDataVertex(n.parent->state), ob::PlannerDataVertex(n.state), ob::PlannerDataEdge(),
                   ob::Cost(n.edge.cost));
}

}  // namespace ompl_kino_ro::planners
