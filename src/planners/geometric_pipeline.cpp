#include "ompl_kino_ro/planners/geometric_pipeline.h"

#include <ompl/base/goals/GoalState.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/PathSimplifier.h>
#include <ompl/geometric/planners/informedtrees/BITstar.h>
#include <ompl/geometric/planners/rrt/InformedRRTstar.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/util/Exception.h>
#include <chrono>
#include <variant>

#include "ompl_kino_ro/adapters/time_jerk_objective.h"
#include "ompl_kino_ro/adapters/trajectory_path.h"
#include "ompl_kino_ro/adapters/triple_integrator_state_space.h"
#include "ompl_kino_ro/adapters/world_validity_checker.h"
#include "ompl_kino_ro/dynamics/trajectory_cost.h"
#include "ompl_kino_ro/evaluation/trajectory_validator.h"
#include "ompl_kino_ro/optimization/trajectory_refiner.h"
#include "planners/waypoint_spline.h"

namespace ompl_kino_ro::planners {
namespace {

namespace ob = ::ompl::base;
namespace og = ::ompl::geometric;
namespace oc = ::ompl::control;
using Clock = std::chrono::steady_clock;

/// The 3-D position problem: the world's bounds, the robot sphere `clearance` clear of obstacles.
ob::SpaceInformationPtr positionSpace(const std::shared_ptr<const collision::World>& world, double clearance) {
  auto space = std::make_shared<ob::RealVectorStateSpace>(3);
  ob::RealVectorBounds bounds(3);
  for (unsigned k = 0; k < 3; ++k) {
    bounds.setLow(k, world->bounds().min[k]);
    bounds.setHigh(k, world->bounds().max[k]);
  }
  space->setBounds(bounds);
  auto si = std::make_shared<ob::SpaceInformation>(space);
  si->setStateValidityChecker([world, clearance](const ob::State* s) {
    const double* x = s->as<ob::RealVectorStateSpace::StateType>()->values;
    const Eigen::Vector3d p(x[0], x[1], x[2]);
    return world->bounds().contains(p) && world->clearance(p) >= clearance;
  });
  // Motions are checked every 2 cm (the resolution is a fraction of the space's extent).
  si->setStateValidityCheckingResolution(0.02 / space->getMaximumExtent());
  si->setup();
  return si;
}

ob::PlannerPtr makeGeometricPlanner(const std::string& name, const ob::SpaceInformationPtr& si) {
  if (name == "rrtstar") return std::make_shared<og::RRTstar>(si);
  if (name == "informed_rrtstar") return std::make_shared<og::InformedRRTstar>(si);
  return std::make_shared<og::BITstar>(si);
}

/// "pipeline_RRTstar", "pipeline_InformedRRTstar", "pipeline_BITstar".
std::string pipelineName(const std::string& geometric_planner) {
  if (geometric_planner == "rrtstar") return "pipeline_RRTstar";
  if (geometric_planner == "informed_rrtstar") return "pipeline_InformedRRTstar";
  return "pipeline_BITstar";
}

Eigen::Vector3d position(const ob::State* s) {
  const double* x = s->as<ob::RealVectorStateSpace::StateType>()->values;
  return {x[0], x[1], x[2]};
}

}  // namespace

std::vector<std::string> GeometricPipeline::geometricPlannerNames() {
  return {"rrtstar", "informed_rrtstar", "bitstar"};
}

GeometricPipeline::GeometricPipeline(const oc::SpaceInformationPtr& si, const std::string& geometric_planner)
    : ob::Planner(si, pipelineName(geometric_planner)) {
  if (!si) throw ::ompl::Exception("GeometricPipeline: null SpaceInformation");
  options_.geometric_planner = geometric_planner;
  options_.validate();
  specs_.approximateSolutions = false;
  specs_.optimizingPaths = false;
  specs_.directed = true;
  declareParameters();
}

void GeometricPipeline::declareParameters() {
  for (const auto& row : geometricPipelineParameters().parameters()) {
    std::visit(
        [&](const auto& field) {
          using T = std::remove_reference_t<decltype(field(options_))>;
          const std::string name = row.name;
          params_.declareParam<T>(
              name, [this, name](T v) { geometricPipelineParameters().set(options_, name, v); },
              [this, field] { return field(options_); });
          if (!row.range.empty()) params_[name].setRangeSuggestion(row.range);
        },
        row.field);
  }
}

void GeometricPipeline::setOptions(const GeometricPipelineOptions& options) {
  options.validate();
  options_ = options;
  setName(pipelineName(options_.geometric_planner));
}

void GeometricPipeline::setParameter(const std::string& name, const std::string& value) {
  geometricPipelineParameters().setFromString(options_, name, value);
}

void GeometricPipeline::clear() {
  ob::Planner::clear();
  geometric_time_s_ = geometric_length_m_ = 0.0;
  waypoints_ = subdivisions_ = 0;
  refined_ = checked_ = false;
  stage_.clear();
}

ob::PlannerStatus GeometricPipeline::solve(const ob::PlannerTerminationCondition& ptc) {
  checkValidity();
  clear();
  const auto* checker = dynamic_cast<const adapters::WorldValidityChecker*>(si_->getStateValidityChecker().get());
  const auto* goal = dynamic_cast<const ob::GoalState*>(pdef_->getGoal().get());
  if (checker == nullptr || goal == nullptr)
    throw ::ompl::Exception("GeometricPipeline: needs an adapters::KinoSetup problem (world checker, goal state)");
  const ob::State* start_state = pis_.nextStart();
  if (start_state == nullptr) return ob::PlannerStatus::INVALID_START;
  const dynamics::KinoState start = adapters::toKinoState(start_state);
  const dynamics::KinoState goal_state = adapters::toKinoState(goal->getState());
  const std::shared_ptr<const collision::World>& world = checker->world();
  const dynamics::DynamicLimits limits = checker->limits();
  const auto objective = std::dynamic_pointer_cast<adapters::TimeJerkObjective>(pdef_->getOptimizationObjective());
  const double rho = objective ? objective->rho() : dynamics::kDefaultRho;

  // 1. The geometric planner on positions.
  stage_ = "geometric";
  const auto t0 = Clock::now();
  const ob::SpaceInformationPtr gsi = positionSpace(world, options_.path_clearance_m);
  auto gpdef = std::make_shared<ob::ProblemDefinition>(gsi);
  ob::ScopedState<> gs(gsi->getStateSpace()), gg(gsi->getStateSpace());
  for (int k = 0; k < 3; ++k) {
    gs[k] = start.p[k];
    gg[k] = goal_state.p[k];
  }
  gpdef->setStartAndGoalStates(gs, gg, 1e-6);
  gpdef->setOptimizationObjective(std::make_shared<ob::PathLengthOptimizationObjective>(gsi));
  const ob::PlannerPtr geometric = makeGeometricPlanner(options_.geometric_planner, gsi);
  geometric->setProblemDefinition(gpdef);
  geometric->setup();
  const ob::PlannerStatus gstatus = geometric->solve(
      ob::plannerOrTerminationCondition(ptc, ob::timedPlannerTerminationCondition(options_.geometric_time_s)));
  geometric_time_s_ = std::chrono::duration<double>(Clock::now() - t0).count();
  if (gstatus != ob::PlannerStatus::EXACT_SOLUTION) return ob::PlannerStatus::TIMEOUT;
  auto& path = *gpdef->getSolutionPath()->as<og::PathGeometric>();
  if (options_.simplify) {
    og::PathSimplifier simplifier(gsi);
    simplifier.shortcutPath(path);
    simplifier.reduceVertices(path);
  }
  geometric_length_m_ = path.length();
  std::vector<Eigen::Vector3d> waypoints;
  for (const ob::State* s : path.getStates()) waypoints.push_back(position(s));
  waypoints.front() = start.p;  // exact, not the goal tolerance's
  waypoints.back() = goal_state.p;
  waypoints_ = static_cast<int>(waypoints.size());

  // 2. The feasible spline through the waypoints.
  stage_ = "spline";
  WaypointSplineOptions so;
  so.limits = limits;
  so.rho = rho;
  so.cruise_speed_fraction = options_.cruise_speed_fraction;
  so.max_subdivisions = options_.max_subdivisions;
  const WaypointSplineResult spline = splineThroughWaypoints(waypoints, start, goal_state, world, so);
  subdivisions_ = spline.subdivisions;
  if (!spline.trajectory) return ob::PlannerStatus::TIMEOUT;
  core::PiecewiseTrajectory trajectory = *spline.trajectory;

  // 3. Our refiner.
  if (options_.refine) {
    stage_ = "refine";
    const optimization::RefineResult r = optimization::makeRefiner("proposed", world, limits, rho)->refine(trajectory);
    refined_ = r.success;
    if (r.success) trajectory = r.trajectory;
  }

  // 4. The independent check against the problem: only then exact.
  stage_ = "check";
  const evaluation::ValidationReport report =
      evaluation::TrajectoryValidator(world, limits).validate(trajectory, start, goal_state);
  checked_ = report.valid;
  if (!report.valid) {
    OMPL_WARN("%s: the trajectory failed the independent check: %s", getName().c_str(), report.message.c_str());
    return ob::PlannerStatus::TIMEOUT;
  }
  stage_ = "done";
  auto solution =
      std::make_shared<adapters::TrajectoryPath>(std::static_pointer_cast<oc::SpaceInformation>(si_), trajectory, rho);
  ob::PlannerSolution sol(solution);
  sol.setPlannerName(getName());
  const double cost = dynamics::trajectoryCost(trajectory, rho);
  if (objective) sol.setOptimized(objective, ob::Cost(cost), objective->isSatisfied(ob::Cost(cost)));
  pdef_->addSolutionPath(sol);
  return ob::PlannerStatus::EXACT_SOLUTION;
}

void GeometricPipeline::getPlannerData(ob::PlannerData& data) const {
  ob::Planner::getPlannerData(data);
  data.properties["geometric time REAL"] = ::ompl::toString(geometric_time_s_);
  data.properties["geometric path length REAL"] = ::ompl::toString(geometric_length_m_);
  data.properties["waypoints INTEGER"] = std::to_string(waypoints_);
  data.properties["spline subdivisions INTEGER"] = std::to_string(subdivisions_);
  data.properties["refine success BOOLEAN"] = refined_ ? "1" : "0";
  data.properties["independent check BOOLEAN"] = checked_ ? "1" : "0";
  data.properties["stage TEXT"] = stage_;
}

}  // namespace ompl_kino_ro::planners
