#include "ompl_kino_ro/adapters/kino_setup.h"

#include <ompl/base/ScopedState.h>
#include <ompl/control/spaces/RealVectorControlSpace.h>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "ompl_kino_ro/adapters/jerk_ball_control_sampler.h"
#include "ompl_kino_ro/adapters/time_jerk_objective.h"
#include "ompl_kino_ro/adapters/trajectory_path.h"
#include "ompl_kino_ro/adapters/triple_integrator_propagator.h"
#include "ompl_kino_ro/adapters/world_validity_checker.h"

namespace ompl_kino_ro::adapters {

namespace ob = ::ompl::base;
namespace oc = ::ompl::control;

namespace {

std::shared_ptr<TripleIntegratorStateSpace> makeSpace(const std::shared_ptr<const collision::World>& world,
                                                      const SetupOptions& o) {
  if (!world) throw std::invalid_argument("KinoSetup: null world");
  auto space = std::make_shared<TripleIntegratorStateSpace>(o.weights);
  space->setBounds(world->bounds(), o.limits);
  return space;
}

oc::ControlSpacePtr makeControlSpace(const std::shared_ptr<TripleIntegratorStateSpace>& space, const SetupOptions& o) {
  auto cs = std::make_shared<oc::RealVectorControlSpace>(space, 3);
  // The bounding box of the ball |j| <= j_max; the sampler draws from the ball itself, so every
  // control a native planner samples is within the limit.
  const double j_max = o.limits.j_max;
  ob::RealVectorBounds b(3);
  b.setLow(-j_max);
  b.setHigh(j_max);
  cs->setBounds(b);
  cs->setControlSamplerAllocator([j_max](const oc::ControlSpace* space) -> oc::ControlSamplerPtr {
    return std::make_shared<JerkBallControlSampler>(space, j_max);
  });
  return cs;
}

std::string describe(const Eigen::Vector3d& p) {
  std::ostringstream s;
  s << "(" << p.x() << ", " << p.y() << ", " << p.z() << ")";
  return s.str();
}

}  // namespace

void validateSafetyMargin(double m) {
  if (!(std::isfinite(m) && m >= 0.0 && m <= SetupOptions::kMaxSafetyMarginM)) {
    std::ostringstream s;
    s << "the safety margin must be a finite number in [0, " << SetupOptions::kMaxSafetyMarginM << "] m (got " << m
      << ")";
    throw std::invalid_argument(s.str());
  }
}

void SetupOptions::validate() const {
  const auto positive = [](double x) { return std::isfinite(x) && x > 0; };
  if (!limits.isValid())
    throw std::invalid_argument("invalid dynamic limits (v_max, a_max, j_max must be finite and > 0)");
  if (!positive(rho)) throw std::invalid_argument("rho must be finite and > 0");
  if (!positive(propagation_step_s)) throw std::invalid_argument("the propagation step must be finite and > 0");
  if (min_control_steps < 1 || max_control_steps < min_control_steps)
    throw std::invalid_argument("need 1 <= min_control_steps <= max_control_steps");
  if (!positive(goal_threshold)) throw std::invalid_argument("the goal threshold must be finite and > 0");
  validateSafetyMargin(safety_margin_m);
}

namespace {
// The options, checked before any member is built from them.
const SetupOptions& checked(const SetupOptions& o) {
  try {
    o.validate();
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(std::string("KinoSetup: ") + e.what());
  }
  return o;
}
}  // namespace

KinoSetup::KinoSetup(std::shared_ptr<const collision::World> world, const SetupOptions& options)
    : oc::SimpleSetup(makeControlSpace(makeSpace(world, checked(options)), options)),
      world_(std::move(world)),
      options_(options) {
  const oc::SpaceInformationPtr& si = getSpaceInformation();
  si->setPropagationStepSize(options.propagation_step_s);
  si->setMinMaxControlDuration(options.min_control_steps, options.max_control_steps);
  si->setStatePropagator(std::make_shared<TripleIntegratorPropagator>(si.get(), options.rho));
  si->setStateValidityChecker(std::make_shared<WorldValidityChecker>(si, world_, options.limits));
  objective_ = std::make_shared<TimeJerkObjective>(si, options.rho);
  setOptimizationObjective(objective_);
}

void KinoSetup::setStartAndGoal(const dynamics::KinoState& start, const dynamics::KinoState& goal) {
  start_ = start;
  goal_ = goal;
  ob::ScopedState<> s(getStateSpace()), g(getStateSpace());
  fromKinoState(start, s.get());
  fromKinoState(goal, g.get());
  setStartAndGoalStates(s, g, options_.goal_threshold);
}

std::shared_ptr<TripleIntegratorStateSpace> KinoSetup::tripleIntegratorSpace() const {
  return std::static_pointer_cast<TripleIntegratorStateSpace>(getStateSpace());
}

std::string KinoSetup::stateError(const dynamics::KinoState& x) const {
  if (!x.isFinite()) return "has a non-finite value";
  if (!world_->bounds().contains(x.p))
    return "position " + describe(x.p) + " is outside the scene bounds " + describe(world_->bounds().min) + " - " +
           describe(world_->bounds().max) + " m";
  if (x.v.norm() > options_.limits.v_max) return "speed exceeds v_max";
  if (x.a.norm() > options_.limits.a_max) return "acceleration exceeds a_max";
  if (!world_->isFreeExact(x.p)) {
    const double margin = options_.safety_margin_m;
    if (margin > 0.0) {
      // clearance = distance - radius: the clearance for the true radius is this one + the margin.
      const double true_clearance = world_->clearanceExact(x.p) + margin;
      std::ostringstream s;
      s << "position " << describe(x.p);
      if (true_clearance > 0.0)
        s << " is within the safety margin " << margin << " m of an obstacle (clearance " << true_clearance
          << " m for the true robot radius; free without the margin)";
      else
        s << " is in collision (even without the safety margin " << margin << " m)";
      return s.str();
    }
    return "position " + describe(x.p) + " is in collision";
  }
  return "";
}

std::string KinoSetup::problemError() const {
  const std::string s = stateError(start_);
  if (!s.empty()) return "start " + s;
  const std::string g = stateError(goal_);
  if (!g.empty()) return "goal " + g;
  return "";
}

bool KinoSetup::startValid() const { return stateError(start_).empty(); }
bool KinoSetup::goalValid() const { return stateError(goal_).empty(); }

std::shared_ptr<TrajectoryPath> KinoSetup::trajectoryPath() const {
  if (!getProblemDefinition()->hasSolution()) return nullptr;
  return std::dynamic_pointer_cast<TrajectoryPath>(getProblemDefinition()->getSolutionPath());
}

std::shared_ptr<KinoSetup> makeSetup(std::shared_ptr<const collision::World> world, const dynamics::KinoState& start,
                                     const dynamics::KinoState& goal, const SetupOptions& options) {
  if (options.safety_margin_m != 0.0)
    throw std::invalid_argument(
        "makeSetup(world, ...): a safety margin needs a scene (a World's robot radius is fixed); use "
        "makeSetup(scene, ...) or build the world with the inflated radius");
  auto ss = std::make_shared<KinoSetup>(std::move(world), options);
  ss->setStartAndGoal(start, goal);
  return ss;
}

std::shared_ptr<collision::World> buildPlanningWorld(const scenes::Scene& scene, double safety_margin_m) {
  validateSafetyMargin(safety_margin_m);
  if (safety_margin_m == 0.0) return scenes::buildWorld(scene);
  scenes::Scene inflated = scene;
  inflated.robot_radius += safety_margin_m;
  return scenes::buildWorld(inflated);
}

std::shared_ptr<KinoSetup> makeSetup(const scenes::Scene& scene, const dynamics::KinoState& start,
                                     const dynamics::KinoState& goal, const SetupOptions& options) {
  auto ss = std::make_shared<KinoSetup>(buildPlanningWorld(scene, options.safety_margin_m), options);
  ss->setStartAndGoal(start, goal);
  return ss;
}

std::shared_ptr<KinoSetup> makeSetup(const scenes::Scene& scene, const SetupOptions& options) {
  return makeSetup(scene, dynamics::KinoState::atRest(scene.start), dynamics::KinoState::atRest(scene.goal), options);
}

}  // namespace ompl_kino_ro::adapters
