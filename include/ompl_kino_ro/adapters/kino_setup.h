#pragma once
// The setup factory: from a scene (or a user's own world), dynamic limits and ρ, one call builds a
// ready ompl::control::SimpleSetup with the triple-integrator state space, 3-D jerk controls, the
// exact propagator, the world validity checker, the TimeJerkObjective, and start and goal states.
// Every tool (CLI, demos, benchmarks, tests) builds its problems here.
//
//   auto ss = adapters::makeSetup(scenes::makeScene("forest", 1));  // start/goal at rest from the scene
//   ss->setPlanner(std::make_shared<planners::KinoRRTstar>(ss->getSpaceInformation()));
//   if (ss->solve(1.0)) {
//     const auto path = ss->trajectoryPath();  // the exact trajectory behind the PathControl
//     ...
//   }
//
// (compiled and run as demos/01_plan_builtin_scene.cpp). The planner is left unset (the planners layer
// sits above this one).

#include <ompl/control/SimpleSetup.h>
#include <memory>
#include <string>

#include "ompl_kino_ro/adapters/triple_integrator_state_space.h"
#include "ompl_kino_ro/collision/world.h"
#include "ompl_kino_ro/dynamics/trajectory_cost.h"
#include "ompl_kino_ro/dynamics/triple_integrator.h"
#include "ompl_kino_ro/scenes/scene.h"

namespace ompl_kino_ro::adapters {

class TimeJerkObjective;
class TrajectoryPath;
class WorldValidityChecker;

struct SetupOptions {
  dynamics::DynamicLimits limits;      ///< v/a/j limits on the Euclidean norms (paper: 7 / 5 / 15)
  double rho = dynamics::kDefaultRho;  ///< time weight of J = ∫(ρ + ½|j|²)dt; ρ = 50 <=> paper cost/100 = J/ρ
  double propagation_step_s = 0.02;    ///< OMPL propagation step (s); also the TrajectoryPath step
  unsigned min_control_steps = 1;      ///< native control planners: control duration range in steps
  unsigned max_control_steps = 25;
  /// Goal tolerance in the state space's weighted metric. Our planners reach the goal state
  /// exactly; the tolerance absorbs the PathControl re-propagation error (>= 1e-3 advised) and is
  /// the goal region native control planners must hit.
  double goal_threshold = 0.05;
  TripleIntegratorStateSpace::Weights weights;
  /// Safety margin (m) kept between the robot sphere and every obstacle. makeSetup(scene, ...)
  /// plans in a world whose robot radius is the scene's radius + this margin. Since clearance =
  /// distance to the nearest obstacle - radius, a clearance c in that planning world is a clearance
  /// c + safety_margin_m for the true radius: an exact solution keeps >= safety_margin_m from every
  /// obstacle. Must be finite and in [0, kMaxSafetyMarginM]. A World cannot be inflated after it
  /// is built: makeSetup(world, ...) rejects a non-zero margin, and the KinoSetup constructor
  /// takes its world as the planning world (already inflated) and only records the margin.
  double safety_margin_m = 0.0;
  static constexpr double kMaxSafetyMarginM = 10.0;

  /// Throws std::invalid_argument naming the first option out of range: limits finite and > 0,
  /// ρ finite and > 0, propagation step finite and > 0, 1 <= min_control_steps <= max_control_steps,
  /// goal threshold finite and > 0, the safety margin as validateSafetyMargin().
  void validate() const;
};

/// Throws std::invalid_argument unless safety_margin_m is finite and in [0, kMaxSafetyMarginM].
void validateSafetyMargin(double safety_margin_m);

class KinoSetup : public ::ompl::control::SimpleSetup {
 public:
  /// Builds spaces, propagator, validity checker and objective. Throws std::invalid_argument for a
  /// null world, invalid limits, ρ <= 0, a non-positive step or an invalid safety margin. `world`
  /// is the planning world, used as given: with options.safety_margin_m > 0 it is expected to be
  /// already inflated by the margin (as makeSetup(scene, ...) builds it); the margin is recorded
  /// (safetyMargin(), problemError() messages), not applied.
  KinoSetup(std::shared_ptr<const collision::World> world, const SetupOptions& options = {});

  /// Sets start and goal states (full states: p, v, a) with the options' goal threshold.
  void setStartAndGoal(const dynamics::KinoState& start, const dynamics::KinoState& goal);
  /// Why the current problem cannot be solved ("" if start and goal are valid states): names the
  /// start or goal and the cause (outside the bounds, in collision, over a limit, non-finite).
  std::string problemError() const;
  bool startValid() const;
  bool goalValid() const;

  const std::shared_ptr<const collision::World>& world() const { return world_; }
  const dynamics::DynamicLimits& limits() const { return options_.limits; }
  double rho() const { return options_.rho; }
  /// The safety margin the planning world's robot radius includes (m): add it to a clearance in
  /// world() to get the clearance for the true robot radius.
  double safetyMargin() const { return options_.safety_margin_m; }
  const SetupOptions& options() const { return options_; }
  const dynamics::KinoState& startState() const { return start_; }
  const dynamics::KinoState& goalState() const { return goal_; }
  std::shared_ptr<TripleIntegratorStateSpace> tripleIntegratorSpace() const;
  std::shared_ptr<TimeJerkObjective> timeJerkObjective() const { return objective_; }

  /// The solution as a TrajectoryPath, or nullptr if there is none or it is of another type
  /// (a native control planner's PathControl).
  std::shared_ptr<TrajectoryPath> trajectoryPath() const;

 private:
  std::string stateError(const dynamics::KinoState& x) const;

  std::shared_ptr<const collision::World> world_;
  SetupOptions options_;
  std::shared_ptr<TimeJerkObjective> objective_;
  dynamics::KinoState start_, goal_;
};

/// A setup for a user's world with the given start and goal states. The world's robot radius is
/// used as is: this overload cannot inflate it, and throws std::invalid_argument if
/// options.safety_margin_m != 0 (use a scene overload, or build the world with the larger radius).
std::shared_ptr<KinoSetup> makeSetup(std::shared_ptr<const collision::World> world, const dynamics::KinoState& start,
                                     const dynamics::KinoState& goal, const SetupOptions& options = {});
/// A setup for a scene with the given start and goal states, planning in buildPlanningWorld(scene,
/// options.safety_margin_m).
std::shared_ptr<KinoSetup> makeSetup(const scenes::Scene& scene, const dynamics::KinoState& start,
                                     const dynamics::KinoState& goal, const SetupOptions& options = {});
/// A setup for a scene: its (planning) world, its start and goal at rest.
std::shared_ptr<KinoSetup> makeSetup(const scenes::Scene& scene, const SetupOptions& options = {});

/// The scene's world (scenes::buildWorld) with the robot radius inflated by safety_margin_m
/// (validated as SetupOptions::safety_margin_m). A margin of 0 gives buildWorld(scene).
std::shared_ptr<collision::World> buildPlanningWorld(const scenes::Scene& scene, double safety_margin_m);

}  // namespace ompl_kino_ro::adapters
