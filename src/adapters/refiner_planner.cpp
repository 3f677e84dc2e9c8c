#include "ompl_kino_ro/adapters/refiner_planner.h"

#include <ompl/base/PlannerData.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl/util/String.h>
#include <stdexcept>

#include "ompl_kino_ro/adapters/trajectory_path.h"
#include "ompl_kino_ro/adapters/triple_integrator_state_space.h"
#include "ompl_kino_ro/evaluation/trajectory_validator.h"

namespace ompl_kino_ro::adapters {

namespace ob = ::ompl::base;
namespace oc = ::ompl::control;

namespace {
const optimization::TrajectoryRefiner& checkedRefiner(const std::shared_ptr<const optimization::TrajectoryRefiner>& r) {
  if (!r) throw std::invalid_argument("RefinerPlanner: null refiner");
  return *r;
}
}  // namespace

RefinerPlanner::RefinerPlanner(const oc::SpaceInformationPtr& si,
                               std::shared_ptr<const optimization::TrajectoryRefiner> refiner,
                               std::shared_ptr<const collision::World> world, const dynamics::DynamicLimits& limits,
                               double rho)
    : ob::Planner(si, checkedRefiner(refiner).name()),
      refiner_(std::move(refiner)),
      world_(std::move(world)),
      limits_(limits),
      rho_(rho) {
  if (!world_) throw std::invalid_argument("RefinerPlanner: null world");
  specs_.approximateSolutions = true;
  specs_.optimizingPaths = false;
}

void RefinerPlanner::clear() {
  ob::Planner::clear();
  last_ = optimization::RefineResult{};
  solved_ = false;
  last_valid_ = false;
}

ob::PlannerStatus RefinerPlanner::solve(const ob::PlannerTerminationCondition& /*ptc*/) {
  checkValidity();
  last_ = optimization::RefineResult{};
  solved_ = false;
  last_valid_ = false;
  if (input_.empty()) {
    OMPL_ERROR("%s: no input trajectory", getName().c_str());
    return ob::PlannerStatus::ABORT;
  }
  const ob::State* start = pis_.nextStart();
  if (start == nullptr) return ob::PlannerStatus::INVALID_START;
  const auto* goal = dynamic_cast<const ob::GoalState*>(pdef_->getGoal().get());
  const dynamics::KinoState s0 = toKinoState(start);

  last_ = refiner_->refine(input_);
  solved_ = true;
  if (!last_.success) return ob::PlannerStatus::ABORT;

  const evaluation::TrajectoryValidator validator(world_, limits_);
  const evaluation::ValidationReport report =
      goal != nullptr ? validator.validate(last_.trajectory, s0, toKinoState(goal->getState()))
                      : validator.validate(last_.trajectory);
  last_valid_ = report.valid;
  auto path =
      std::make_shared<TrajectoryPath>(std::static_pointer_cast<oc::SpaceInformation>(si_), last_.trajectory, rho_);
  if (last_valid_) {
    pdef_->addSolutionPath(path, false, 0.0, getName());
    return ob::PlannerStatus::EXACT_SOLUTION;
  }
  OMPL_WARN("%s: refined trajectory failed the independent check: %s", getName().c_str(), report.message.c_str());
  pdef_->addSolutionPath(path, true, 1.0, getName());
  return ob::PlannerStatus::APPROXIMATE_SOLUTION;
}

void RefinerPlanner::getPlannerData(ob::PlannerData& data) const {
  ob::Planner::getPlannerData(data);
  if (!solved_) return;
  data.properties["refine time REAL"] = ::ompl::toString(last_.time_s);
  data.properties["refine cpu time REAL"] = ::ompl::toString(last_.cpu_time_s);
  data.properties["iterations INTEGER"] = std::to_string(last_.iterations);
  data.properties["distance field time REAL"] = ::ompl::toString(last_.distance_field_time_s);
  data.properties["refine success BOOLEAN"] = last_.success ? "1" : "0";
  data.properties["independent check BOOLEAN"] = last_valid_ ? "1" : "0";
  data.properties["refine status TEXT"] = optimization::toString(last_.status);
  data.properties["input length REAL"] = ::ompl::toString(input_.length());
  data.properties["input jerk integral REAL"] = ::ompl::toString(input_.jerkIntegral());
  data.properties["input segments INTEGER"] = std::to_string(input_.size());
}

}  // namespace ompl_kino_ro::adapters
