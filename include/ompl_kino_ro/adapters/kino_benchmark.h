#pragma once
// ompl::tools::Benchmark for our control setups, with two additions every benchmark program uses:
//  - the log's first line carries the real OMPL version ("OMPL version 1.5.2"): Debian's 1.5.2
//    defines OMPL_VERSION as "" and the database would record the version "OMPL version";
//  - a post-run event that scores every planner's solution with the same numbers (our own
//    TrajectoryPath or a native planner's PathControl alike): duration, J, J/ρ, ∫|j|², exact
//    max |v|/|a|/|j|, min clearance, arc length, and the independent validation, all from the
//    planner-study harness's scoreSolution() (planner_study.h).

#include <ompl/tools/benchmark/Benchmark.h>
#include <ostream>

#include "ompl_kino_ro/adapters/kino_setup.h"

namespace ompl_kino_ro::adapters {

class KinoBenchmark : public ::ompl::tools::Benchmark {
 public:
  KinoBenchmark(KinoSetup& setup, const std::string& name = "");

  /// Benchmark's log with the first line replaced by "OMPL version <major>.<minor>.<patch>".
  bool saveResultsToStream(std::ostream& out = std::cout) const override;

  /// Installs scoreRun() as the post-run event (replacing any other).
  void useScoringEvent();

 private:
  KinoSetup& kino_setup_;
};

/// Adds the run properties "trajectory duration REAL", "cost J REAL", "cost over rho REAL",
/// "jerk integral REAL", "max speed REAL", "max acc REAL", "max jerk REAL", "min clearance REAL"
/// (true robot radius: the safety margin added), "trajectory length REAL" (arc length, m) and
/// "validated BOOLEAN" (scoreSolution() with GoalCheck::goal_region: an exact solution that passes
/// the independent check, starts at the start state and ends in the goal region) for the setup's
/// current solution, if any.
void scoreRun(const KinoSetup& setup, ::ompl::tools::Benchmark::RunProperties& run);

/// "OMPL version 1.5.2" from OMPL_{MAJOR,MINOR,PATCH}_VERSION.
std::string omplVersionLine();

}  // namespace ompl_kino_ro::adapters
