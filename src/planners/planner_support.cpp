#include "planners/planner_support.h"

#include <ompl/util/Console.h>
#include <ompl/util/Exception.h>
#include <ompl/util/RandomNumbers.h>
#include <limits>

#include "ompl_kino_ro/adapters/time_jerk_objective.h"
#include "ompl_kino_ro/adapters/trajectory_path.h"
#include "ompl_kino_ro/adapters/triple_integrator_state_space.h"
#include "ompl_kino_ro/adapters/world_validity_checker.h"
#include "ompl_kino_ro/dynamics/trajectory_cost.h"

namespace ompl_kino_ro::planners {

namespace ob = ::ompl::base;
namespace oc = ::ompl::control;

ProblemWorld problemWorld(const ob::SpaceInformation& si, const dynamics::DynamicLimits& overrides,
                          const std::string& who) {
  const auto* checker = dynamic_cast<const adapters::WorldValidityChecker*>(si.getStateValidityChecker().get());
  if (!checker)
    throw ::ompl::Exception(who +
                            ": the state validity checker must be an adapters::WorldValidityChecker "
                            "(build the problem with adapters::KinoSetup)");
  if (si.getStateDimension() != 9) throw ::ompl::Exception(who + ": needs the 9-D triple-integrator space");
  ProblemWorld w{checker->world(), checker->limits()};
  if (overrides.v_max > 0) w.limits.v_max = overrides.v_max;
  if (overrides.a_max > 0) w.limits.a_max = overrides.a_max;
  if (overrides.j_max > 0) w.limits.j_max = overrides.j_max;
  return w;
}

dynamics::DynamicLimits tightenedLimits(const dynamics::DynamicLimits& problem,
                                        const dynamics::DynamicLimits& requested, const std::string& who) {
  dynamics::DynamicLimits out = problem;
  const auto tighten = [&who](const char* name, double wanted, double& limit) {
    if (!(wanted > 0.0)) return;  // 0: the problem's
    if (wanted > limit) {
      OMPL_WARN(
          "%s: %s = %g is above the problem's limit %g; planning with the problem's (a planner limit may "
          "only tighten the problem's)",
          who.c_str(), name, wanted, limit);
      return;
    }
    limit = wanted;
  };
  tighten("v_max", requested.v_max, out.v_max);
  tighten("a_max", requested.a_max, out.a_max);
  tighten("j_max", requested.j_max, out.j_max);
  return out;
}

std::vector<dynamics::KinoState> goalStates(ob::PlannerInputStates& pis, const ob::PlannerTerminationCondition& ptc,
                                            bool count_based) {
  unsigned long polls = 0;
  const ob::PlannerTerminationCondition wait([&] { return ptc() || (count_based && ++polls > kMaxGoalPolls); });
  std::vector<dynamics::KinoState> goals;
  while (goals.size() < kMaxGoalStates && pis.haveMoreGoalStates()) {
    const ob::State* g = goals.empty() ? pis.nextGoal(wait) : pis.nextGoal();
    if (!g) break;
    goals.push_back(adapters::toKinoState(g));
  }
  return goals;
}

std::uint64_t plannerSeed(unsigned long seed) {
  if (seed != 0) return seed;
  ::ompl::RNG r;  // seeded from OMPL's global seed sequence
  return static_cast<std::uint64_t>(r.uniformInt(1, std::numeric_limits<int>::max()));
}

dynamics::DynamicLimits edgeLimits(const dynamics::DynamicLimits& l) {
  return {l.v_max * (1 - kLimitMargin), l.a_max * (1 - kLimitMargin), l.j_max * (1 - kLimitMargin)};
}

ResolvedObjective resolveObjective(const ob::SpaceInformationPtr& si, const ob::ProblemDefinitionPtr& pdef,
                                   double rho_param) {
  std::shared_ptr<adapters::TimeJerkObjective> ours;
  if (pdef) ours = std::dynamic_pointer_cast<adapters::TimeJerkObjective>(pdef->getOptimizationObjective());
  ResolvedObjective r;
  r.rho = rho_param > 0 ? rho_param : (ours ? ours->rho() : dynamics::kDefaultRho);
  r.objective = ours && ours->rho() == r.rho ? ours : std::make_shared<adapters::TimeJerkObjective>(si, r.rho);
  return r;
}

void publishTrajectory(const ob::ProblemDefinitionPtr& pdef, const ob::SpaceInformationPtr& si,
                       const std::string& planner_name, const ResolvedObjective& objective,
                       const core::PiecewiseTrajectory& t, double cost, bool approximate, double difference) {
  auto path =
      std::make_shared<adapters::TrajectoryPath>(std::static_pointer_cast<oc::SpaceInformation>(si), t, objective.rho);
  ob::PlannerSolution sol(path);
  sol.setPlannerName(planner_name);
  if (approximate) sol.setApproximate(difference);
  sol.setOptimized(objective.objective, ob::Cost(cost), objective.objective->isSatisfied(ob::Cost(cost)));
  pdef->addSolutionPath(sol);
}

}  // namespace ompl_kino_ro::planners
