// KinoRRTstar: parameters, setup, clear, planner data, publishing and the final validation.
// The search loop itself is in kino_rrt_star_search.cpp.
#include "ompl_kino_ro/planners/kino_rrt_star.h"

#include <ompl/base/PlannerData.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/util/Exception.h>
#include <ompl/util/RandomNumbers.h>
#include <ompl/util/String.h>
#include <algorithm>
#include <cmath>

#include "ompl_kino_ro/ompl/time_jerk_objective.h"
#include "ompl_kino_ro/ompl/trajectory_path.h"
#include "ompl_kino_ro/ompl/trajectory_validator.h"
#include "ompl_kino_ro/ompl/triple_integrator_state_space.h"
#include "ompl_kino_ro/ompl/world_validity_checker.h"
#include "ompl_kino_ro/planners/planner_support.h"

#include "ompl_kino_ro/optimization/refiner.h"

namespace ompl_kino_ro::planners {

namespace ob = ::ompl::base;
namespace oc = ::ompl::control;

namespace {

void requireRange(double v, double lo, double hi, const char* what) {
  planners::requireRange(v, lo, hi, "KinoRRTstar", what);
}

}  // namespace

KinoRRTstar::KinoRRTstar(const oc::SpaceInformationPtr& si) : ob::Planner(si, "kRRTstar"), siC_(si.get()) {
  if (!si) throw ::ompl::Exception("KinoRRTstar: null SpaceInformation");
  specs_.approximateSolutions = true;
  specs_.optimizingPaths = true;
  specs_.directed = true;
  specs_.canReportIntermediateSolutions = true;
  specs_.recognizedGoal = ob::GOAL_SAMPLEABLE_REGION;

  declareParam<double>("rho", this, &KinoRRTstar::setRho, &KinoRRTstar::getRho, "0.:1.:1000.");
  declareParam<double>("v_max", this, &KinoRRTstar::setVMax, &KinoRRTstar::getVMax, "0.:0.5:50.");
  declareParam<double>("a_max", this, &KinoRRTstar::setAMax, &KinoRRTstar::getAMax, "0.:0.5:50.");
  declareParam<double>("j_max", this, &KinoRRTstar::setJMax, &KinoRRTstar::getJMax, "0.:1.:200.");
  declareParam<bool>("regional_optimization", this, &KinoRRTstar::setRegionalOptimization,
                     &KinoRRTstar::getRegionalOptimization, "0,1");
  declareParam<int>("ro_pieces", this, &KinoRRTstar::setRoPieces, &KinoRRTstar::getRoPieces, "2:1:4");
  declareParam<int>("ro_max_attempts", this, &KinoRRTstar::setRoMaxAttempts, &KinoRRTstar::getRoMaxAttempts, "1:1:10");
  declareParam<bool>("ro_junction_nodes", this, &KinoRRTstar::setRoJunctionNodes, &KinoRRTstar::getRoJunctionNodes,
                     "0,1");
  declareParam<double>("ro_time_fraction", this, &KinoRRTstar::setRoTimeFraction, &KinoRRTstar::getRoTimeFraction,
                       "0.:0.05:1.");
  declareParam<double>("near_cost_bound", this, &KinoRRTstar::setNearCostBound, &KinoRRTstar::getNearCostBound,
                       "0.5:0.25:5.");
  declareParam<int>("max_near_candidates", this, &KinoRRTstar::setMaxNearCandidates, &KinoRRTstar::getMaxNearCandidates,
                    "5:5:200");
  declareParam<bool>("rewire", this, &KinoRRTstar::setRewire, &KinoRRTstar::getRewire, "0,1");
  declareParam<bool>("time_enlargement", this, &KinoRRTstar::setTimeEnlargement, &KinoRRTstar::getTimeEnlargement,
                     "0,1");
  declareParam<bool>("refine", this, &KinoRRTstar::setRefine, &KinoRRTstar::getRefine, "0,1");
  declareParam<unsigned long>("seed", this, &KinoRRTstar::setSeed, &KinoRRTstar::getSeed);
  declareParam<bool>("guide", this, &KinoRRTstar::setGuide, &KinoRRTstar::getGuide, "0,1");
  declareParam<double>("guide_cell_size", this, &KinoRRTstar::setGuideCellSize, &KinoRRTstar::getGuideCellSize,
                       "0.1:0.05:1.");
  declareParam<double>("uniform_fraction", this, &KinoRRTstar::setUniformFraction, &KinoRRTstar::getUniformFraction,
                       "0.:0.05:1.");
  declareParam<double>("sample_speed_mean", this, &KinoRRTstar::setSampleSpeedMean, &KinoRRTstar::getSampleSpeedMean,
                       "0.5:0.5:10.");
  declareParam<double>("sample_speed_sigma", this, &KinoRRTstar::setSampleSpeedSigma, &KinoRRTstar::getSampleSpeedSigma,
                       "0.:0.25:5.");
  declareParam<double>("sample_lateral_sigma", this, &KinoRRTstar::setSampleLateralSigma,
                       &KinoRRTstar::getSampleLateralSigma, "0.:0.25:10.");
  declareParam<double>("sample_vertical_sigma", this, &KinoRRTstar::setSampleVerticalSigma,
                       &KinoRRTstar::getSampleVerticalSigma, "0.:0.1:5.");
  declareParam<double>("sample_heading_sigma", this, &KinoRRTstar::setSampleHeadingSigma,
                       &KinoRRTstar::getSampleHeadingSigma, "0.:0.05:3.");
  declareParam<double>("sample_frontier_fraction", this, &KinoRRTstar::setSampleFrontierFraction,
                       &KinoRRTstar::getSampleFrontierFraction, "0.:0.1:1.");
  declareParam<double>("sample_frontier_window", this, &KinoRRTstar::setSampleFrontierWindow,
                       &KinoRRTstar::getSampleFrontierWindow, "1.:1.:50.");
  declareParam<int>("sample_frontier_stall", this, &KinoRRTstar::setSampleFrontierStall,
                    &KinoRRTstar::getSampleFrontierStall, "0:100:10000");
  declareParam<int>("max_tree_size", this, &KinoRRTstar::setMaxTreeSize, &KinoRRTstar::getMaxTreeSize,
                    "1000:1000:1000000");

  addPlannerProgressProperty("best cost REAL", [this] { return ::ompl::toString(best_cost_.load()); });
  addPlannerProgressProperty("iterations INTEGER", [this] { return std::to_string(iterations_.load()); });
  addPlannerProgressProperty("tree size INTEGER", [this] { return std::to_string(tree_size_.load()); });
  addPlannerProgressProperty("ro calls INTEGER", [this] { return std::to_string(ro_calls_.load()); });
  addPlannerProgressProperty("ro successes INTEGER", [this] { return std::to_string(ro_successes_.load()); });
  clear();
}

KinoRRTstar::~KinoRRTstar() { freeMemory(); }

// --- parameters -------------------------------------------------------------------------------

void KinoRRTstar::setRho(double rho) {
  requireRange(rho, 0.0, 1e6, "rho");
  rho_param_ = rho;
  setup_ = false;
}
void KinoRRTstar::setVMax(double v) {
  requireRange(v, 0.0, 1e3, "v_max");
  v_max_param_ = v;
  setup_ = false;
}
void KinoRRTstar::setAMax(double a) {
  requireRange(a, 0.0, 1e3, "a_max");
  a_max_param_ = a;
  setup_ = false;
}
void KinoRRTstar::setJMax(double j) {
  requireRange(j, 0.0, 1e4, "j_max");
  j_max_param_ = j;
  setup_ = false;
}
void KinoRRTstar::setRegionalOptimization(bool on) {
  ro_ = on;
  setup_ = false;
}
void KinoRRTstar::setRoPieces(int j) {
  requireRange(j, 2, 8, "ro_pieces");
  ro_pieces_ = j;
  setup_ = false;
}
void KinoRRTstar::setRoMaxAttempts(int n) {
  requireRange(n, 0, 1000, "ro_max_attempts");
  ro_max_attempts_ = n;
}
void KinoRRTstar::setRoTimeFraction(double f) {
  requireRange(f, 0.0, 1.0, "ro_time_fraction");
  ro_time_fraction_ = f;
}
void KinoRRTstar::setNearCostBound(double s) {
  requireRange(s, 0.05, 100.0, "near_cost_bound");
  near_cost_bound_s_ = s;
}
void KinoRRTstar::setMaxNearCandidates(int n) {
  requireRange(n, 1, 100000, "max_near_candidates");
  max_near_candidates_ = n;
}
void KinoRRTstar::setTimeEnlargement(bool on) {
  time_enlargement_ = on;
  setup_ = false;
}
void KinoRRTstar::setSeed(unsigned long seed) {
  seed_ = seed;
  rng_seeded_ = false;
}
void KinoRRTstar::setGuideCellSize(double m) {
  requireRange(m, 0.02, 10.0, "guide_cell_size");
  guide_options_.cell_size_m = m;
}
void KinoRRTstar::setUniformFraction(double f) {
  requireRange(f, 0.0, 1.0, "uniform_fraction");
  sampler_options_.uniform_fraction = f;
}
void KinoRRTstar::setSampleSpeedMean(double v) {
  requireRange(v, 0.01, 1e3, "sample_speed_mean");
  sampler_options_.speed_mean = v;
}
void KinoRRTstar::setSampleSpeedSigma(double s) {
  requireRange(s, 0.0, 1e3, "sample_speed_sigma");
  sampler_options_.speed_sigma = s;
}
void KinoRRTstar::setSampleLateralSigma(double s) {
  requireRange(s, 0.0, 1e3, "sample_lateral_sigma");
  sampler_options_.lateral_sigma = s;
}
void KinoRRTstar::setSampleVerticalSigma(double s) {
  requireRange(s, 0.0, 1e3, "sample_vertical_sigma");
  sampler_options_.vertical_sigma = s;
}
void KinoRRTstar::setSampleHeadingSigma(double s) {
  requireRange(s, 0.0, 10.0, "sample_heading_sigma");
  sampler_options_.heading_sigma = s;
}
void KinoRRTstar::setSampleFrontierFraction(double f) {
  requireRange(f, 0.0, 1.0, "sample_frontier_fraction");
  sampler_options_.frontier_fraction = f;
}
void KinoRRTstar::setSampleFrontierWindow(double m) {
  requireRange(m, 0.1, 1e3, "sample_frontier_window");
  sampler_options_.frontier_window_m = m;
}
void KinoRRTstar::setSampleFrontierStall(int n) {
  requireRange(n, 0, 1'000'000, "sample_frontier_stall");
  sampler_options_.frontier_stall_samples = n;
}
void KinoRRTstar::setMaxTreeSize(int n) {
  requireRange(n, 2, 50'000'000, "max_tree_size");
  max_tree_size_ = n;
}

// --- lifecycle --------------------------------------------------------------------------------

void KinoRRTstar::setup() {
  ob::Planner::setup();
  const ProblemWorld pw = problemWorld(*si_, {v_max_param_, a_max_param_, j_max_param_}, "KinoRRTstar");
  world_ = pw.world;
  limits_ = pw.limits;
  edge_limits_ = edgeLimits(limits_);
  resolveProblemSettings();
  EdgeOptions eo;
  eo.limits = edge_limits_;
  eo.rho = rho_;
  eo.time_enlargement = time_enlargement_;
  eo.ro_pieces = ro_pieces_;
  connector_ = std::make_unique<EdgeConnector>(world_, eo, ro_);
  if (ro_ && !connector_->regionalAvailable())
    OMPL_WARN("%s: regional optimization requested but the optimization layer has no RegionalOptimizer",
              getName().c_str());
}

void KinoRRTstar::resolveProblemSettings() {
  const ResolvedObjective r = resolveObjective(si_, pdef_, rho_param_);
  rho_ = r.rho;
  objective_ = r.objective;
}

void KinoRRTstar::freeMemory() {
  for (TreeNode& n : tree_.nodes())
    if (n.state) si_->freeState(n.state);
  tree_.clear();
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
  if (seed_ != 0) {
    rng_.seed(seed_);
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
  for (const TreeNode& n : tree_.nodes()) {
    if (!n.state) continue;
    if (!n.parent)
      data.addStartVertex(ob::PlannerDataVertex(n.state));
    else if (n.goal)
      data.addGoalVertex(ob::PlannerDataVertex(n.state));
    else
      data.addVertex(ob::PlannerDataVertex(n.state));
  }
  for (const TreeNode& n : tree_.nodes())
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
    return (x.p - y.p).norm() < 1e-6 && (x.v - y.v).norm() < 1e-6 && (x.a - y.a).norm() < 1e-6;
  };
  for (const TreeNode& n : tree_.nodes()) {
    if (!n.parent) {
      if (n.cost != 0.0) return false;
      continue;
    }
    if (std::abs(n.cost - (n.parent->cost + n.edge.cost)) > 1e-9 * std::max(1.0, n.cost)) return false;
    // The stored edge cost is the edge's own J = ρT + ½∫|j|².
    const double J = adapters::trajectoryCost(n.edge.trajectory, rho_);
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
  publishTrajectory(pdef_, si_, getName(), {rho_, objective_}, t, cost, approximate, difference);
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
  publish(tree_.trajectoryTo(g), g->cost, false, 0.0);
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
  const adapters::TrajectoryValidator validator(world_, limits_);
  const adapters::ValidationReport report = validator.validate(t, root->x, goal->x);
  stats_.validation_time_s += std::chrono::duration<double>(Clock::now() - t0).count();
  stats_.validation_message = report.message;
  if (!report.valid) return false;
  pdef_->clearSolutionPaths();
  const double J = adapters::trajectoryCost(t, rho_);
  publish(t, J, false, 0.0);
  solution_ = t;
  stats_.validated = true;
  return true;
}

ob::PlannerStatus KinoRRTstar::finish() {
  TreeNode* g = bestGoal();
  if (g) {
    front_end_ = tree_.trajectoryTo(g);
    stats_.front_end_cost = g->cost;
    if (refine_) {
      const auto t0 = Clock::now();
      const optimization::Refiner refiner(world_, limits_, rho_);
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
    const core::PiecewiseTrajectory t = tree_.trajectoryTo(closest_);
    publish(t, closest_->cost, true, closest_distance_);
    solution_ = t;
    return ob::PlannerStatus::APPROXIMATE_SOLUTION;
  }
  return ob::PlannerStatus::TIMEOUT;
}

}  // namespace ompl_kino_ro::planners
