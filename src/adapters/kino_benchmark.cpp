#include "ompl_kino_ro/adapters/kino_benchmark.h"

#include <ompl/config.h>
#include <ompl/util/String.h>
#include <sstream>

#include "ompl_kino_ro/adapters/planner_study.h"

namespace ompl_kino_ro::adapters {

namespace ob = ::ompl::base;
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
  const SolutionScore score = scoreSolution(setup, GoalCheck::goal_region);
  if (!score.has_solution) return;
  const evaluation::TrajectoryMetrics& m = score.metrics;
  run["trajectory duration REAL"] = ::ompl::toString(m.duration_s);
  run["cost J REAL"] = ::ompl::toString(m.cost);
  run["cost over rho REAL"] = ::ompl::toString(m.cost_over_rho);
  run["jerk integral REAL"] = ::ompl::toString(m.jerk_integral);
  run["max speed REAL"] = ::ompl::toString(m.max_speed);
  run["max acc REAL"] = ::ompl::toString(m.max_acc);
  run["max jerk REAL"] = ::ompl::toString(m.max_jerk);
  // For the true robot radius: the planning world's radius includes the safety margin.
  run["min clearance REAL"] = ::ompl::toString(m.min_clearance_m + setup.safetyMargin());
  // The control setup's "solution length" is a duration; this is the arc length (m).
  run["trajectory length REAL"] = ::ompl::toString(m.length_m);
  run["validated BOOLEAN"] = score.validated ? "1" : "0";
}

}  // namespace ompl_kino_ro::adapters
