#pragma once
// What every trajectory planner of this library does the same way around its search: read the
// world and the limits from the problem's validity checker, resolve ρ and the objective, declare the
// OMPL parameters of its parameter table, and publish an exact trajectory as a TrajectoryPath solution.

#include <ompl/base/GenericParam.h>
#include <ompl/base/Planner.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/control/SpaceInformation.h>
#include <cstdint>
#include <memory>
#include <string>
#include <type_traits>
#include <variant>
#include <vector>

#include "ompl_kino_ro/collision/world.h"
#include "ompl_kino_ro/core/piecewise_trajectory.h"
#include "ompl_kino_ro/dynamics/trajectory_cost.h"
#include "ompl_kino_ro/dynamics/triple_integrator.h"
#include "ompl_kino_ro/planners/parameter_table.h"

namespace ompl_kino_ro::adapters {
class TimeJerkObjective;
}

namespace ompl_kino_ro::planners {

/// Planned edges keep this relative distance from the limits, so that the PathControl states
/// (re-propagated, a few 1e-5 off the exact trajectory) still pass the validity checker.
inline constexpr double kLimitMargin = 1e-3;

/// Declares one OMPL parameter per row of `table` in `params`, with the row's type and range
/// suggestion: its setter calls `set(name, value)` (the planner's range-checked setter), its getter
/// reads `options`, which must outlive `params`.
template <class Options, class Setter>
void declareTableParameters(::ompl::base::ParamSet& params, const ParameterTable<Options>& table,
                            const Options& options, Setter set) {
  for (const auto& row : table.parameters()) {
    std::visit(
        [&](const auto& field) {
          using T = std::remove_reference_t<decltype(field(const_cast<Options&>(options)))>;
          const std::string name = row.name;
          params.declareParam<T>(
              name, [set, name](T v) { set(name, v); },
              [&options, field] { return field(const_cast<Options&>(options)); });
          if (!row.range.empty()) params[name].setRangeSuggestion(row.range);
        },
        row.field);
  }
}

/// The world and the limits of a problem built by adapters::KinoSetup, each limit replaced by its
/// override when that is > 0. Throws ompl::Exception (naming `who`) unless the validity checker is
/// an adapters::WorldValidityChecker and the space is the 9-D triple integrator.
struct ProblemWorld {
  std::shared_ptr<const collision::World> world;
  dynamics::DynamicLimits limits;
};
ProblemWorld problemWorld(const ::ompl::base::SpaceInformation& si, const dynamics::DynamicLimits& overrides,
                          const std::string& who);

/// The limits a planner plans with: `problem`'s, each replaced by `requested`'s where that is > 0
/// and smaller. A larger request is ignored with a warning naming `who`: exact solutions are checked
/// against the problem's limits, so a planner limit may only tighten them.
dynamics::DynamicLimits tightenedLimits(const dynamics::DynamicLimits& problem,
                                        const dynamics::DynamicLimits& requested, const std::string& who);

/// The seed of a planner's generator: `seed`, or for 0 one drawn from OMPL's RNG (seeded from
/// OMPL's global seed sequence, so reproducible with ompl::RNG::setSeed).
std::uint64_t plannerSeed(unsigned long seed);

/// The goal states of a planner's input states: up to kMaxGoalStates from a sampleable goal region
/// (a GoalState gives one). OMPL's nextGoal(ptc) waits for a valid goal sample (10 ms sleeps) until
/// ptc fires, and an invalid GoalState never gives one: with a count-based budget (`count_based`, a
/// condition that may never fire) the wait ends after kMaxGoalPolls polls (~0.3 s).
inline constexpr unsigned kMaxGoalStates = 8;
inline constexpr unsigned long kMaxGoalPolls = 64;
std::vector<dynamics::KinoState> goalStates(::ompl::base::PlannerInputStates& pis,
                                            const ::ompl::base::PlannerTerminationCondition& ptc, bool count_based);

/// `limits` shrunk by kLimitMargin (what planned edges must satisfy).
dynamics::DynamicLimits edgeLimits(const dynamics::DynamicLimits& limits);

/// ρ: `rho_param` if > 0, else the problem's TimeJerkObjective's ρ, else dynamics::kDefaultRho. The
/// objective is the problem's when its ρ matches (control::SST may have installed PathLength into a
/// shared problem: then a TimeJerkObjective of ρ is made).
struct ResolvedObjective {
  double rho = dynamics::kDefaultRho;
  std::shared_ptr<adapters::TimeJerkObjective> objective;
};
ResolvedObjective resolveObjective(const ::ompl::base::SpaceInformationPtr& si,
                                   const ::ompl::base::ProblemDefinitionPtr& pdef, double rho_param);

/// Adds `t` to the problem's solutions as an adapters::TrajectoryPath with cost `cost` (set
/// explicitly: without it OMPL ranks exact solutions by PathControl::length()).
void publishTrajectory(const ::ompl::base::ProblemDefinitionPtr& pdef, const ::ompl::base::SpaceInformationPtr& si,
                       const std::string& planner_name, const ResolvedObjective& objective,
                       const core::PiecewiseTrajectory& t, double cost, bool approximate, double difference);

}  // namespace ompl_kino_ro::planners
