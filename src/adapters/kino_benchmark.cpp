#include "ompl_kino_ro/adapters/kino_benchmark.h"

#include <ompl/base/ScopedState.h>
#include <ompl/config.h>
#include <ompl/util/String.h>
#include <sstream>

#include "ompl_kino_ro/adapters/trajectory_path.h"
#include "ompl_kino_ro/adapters/triple_integrator_state_space.h"
#include "ompl_kino_ro/evaluation/trajectory_metrics.h"
#include "ompl_kino_ro/evaluation/trajectory_validator.h"

namespace ompl_kino_ro::adapters {

namespace ob = ::ompl::base;
namespace oc = ::ompl::control;
namespace ot = ::ompl::tools;

std::string omplVersionLine() {
  return "OMPL version " + std::to_string(OMPL_MAJOR_VERSION) + "." + std::to_string(OMPL_MINOR_VERSION) + "." +
         std::to_string(OMPL_PATCH_VERSION);
}

KinoBenchmark::KinoBenchmark(KinoSetup& setup, const std::string& name)
    : ot::Benchmark(setup, name), kino_setup_(setup) {}

bool KinoBenchmark::saveResultsToStream(std::ostream& out) const {
  std::ostringstream buffer;
  const bool ok = ot::Benchmark::saveResultsToStream(buffer);
  const std::string log = buffer.str();
  const std::size_t eol = log.find('\n');
  if (eol != std::string::npos && log.compare(0, 12, "OMPL version") == 0)
    out << omplVersionLine() << log.substr(eol);
  else
    out << log;
  return ok && static_cast<bool>(out);
}

void KinoBenchmark::useScoringEvent() {
  setPostRunEvent([this](const ob::PlannerPtr&, RunProperties& run) { scoreRun(kino_setup_, run); });
}

void scoreRun(const KinoSetup& setup, ot::Benchmark::RunProperties& run) {
  const ob::ProblemDefinitionPtr& pdef = setup.getProblemDefinition();
  if (!pdef->hasSolution()) return;
  const ob::PathPtr path = pdef->getSolutionPath();
  core::PiecewiseTrajectory traj;
  if (auto* tp = dynamic_cast<const TrajectoryPath*>(path.get()))
    traj = tp->trajectory();
  else if (auto* pc = dynamic_cast<const oc::PathControl*>(path.get()))
    traj = toTrajectory(*pc);
  if (traj.empty()) return;
  const evaluation::TrajectoryMetrics m = evaluation::computeMetrics(traj, setup.rho(), setup.world());
  run["trajectory duration REAL"] = ::ompl::toString(m.duration_s);
  run["cost J REAL"] = ::ompl::toString(m.cost);
  run["cost over rho REAL"] = ::ompl::toString(m.cost_over_rho);
  run["jerk integral REAL"] = ::ompl::toString(m.jerk_integral);
  run["max speed REAL"] = ::ompl::toString(m.max_speed);
  run["max acc REAL"] = ::ompl::toString(m.max_acc);
  run["max jerk REAL"] = ::ompl::toString(m.max_jerk);
  // For the true robot radius: the planning world's radius includes the safety margin.
  run["min clearance REAL"] = ::ompl::toString(m.min_clearance_m + setup.safetyMargin());
  bool validated = false;
  if (pdef->hasExactSolution()) {
    // Independent check, then the ends: starts at the start state, ends inside the goal.
    const evaluation::TrajectoryValidator validator(setup.world(), setup.limits());
    ob::ScopedState<> end(setup.getStateSpace());
    const auto& last = traj.segments().back();
    fromKinoState(dynamics::stateAt(last, last.duration), end.get());
    const dynamics::KinoState s0 = dynamics::stateAt(traj.segments().front(), 0.0);
    const dynamics::KinoState& start = setup.startState();
    validated = validator.validate(traj).valid && (s0.p - start.p).norm() < 1e-6 && (s0.v - start.v).norm() < 1e-6 &&
                pdef->getGoal()->isSatisfied(end.get());
  }
  run["validated BOOLEAN"] = validated ? "1" : "0";
}

}  // namespace ompl_kino_ro::adapters
