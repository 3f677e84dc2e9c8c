#pragma once
// The planner-study harness: for every scene × seed × planner configuration, build the problem, run
// the planner within a budget, validate its solution independently, score it and record the trial.
// `ompl_kino_ro bench` (its problems, planner rows and scoring), the evaluation programs
// (eval_planners_ro_study, eval_planners_base3_study, ...) and the backend suite's front-end all run
// their trials here, so that one seed means one problem and one verdict everywhere.
//
//   adapters::StudyGrid grid;
//   grid.scenes = {"forest", "walls"};
//   grid.runs = 20;
//   const adapters::PlannerConfig krrt{"kRRTstar", [](const auto& si, unsigned long seed) {
//     auto p = std::make_shared<planners::KinoRRTstar>(si);
//     p->setSeed(seed);
//     return p;
//   }};
//   adapters::forEachProblem(grid, [&](const adapters::StudyProblem& problem) {
//     const adapters::TrialRun run = adapters::runTrial(problem, krrt, {1.0});
//     ... run.record.validated, run.record.cost_over_rho, run.record.improvements ...
//   });
//
// (the planners layer sits above this one: a configuration builds its planner, the harness does not
// know the planners).

#include <ompl/base/Planner.h>
#include <ompl/base/PlannerStatus.h>
#include <ompl/control/SpaceInformation.h>

#include <functional>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "ompl_kino_ro/adapters/kino_setup.h"
#include "ompl_kino_ro/core/piecewise_trajectory.h"
#include "ompl_kino_ro/evaluation/trajectory_metrics.h"
#include "ompl_kino_ro/scenes/scene.h"

namespace ompl_kino_ro::adapters {

/// Which problems a study runs: every scene of `scenes` with every trial seed first_seed + k,
/// k in [0, runs), that falls in this shard ((k mod shard_count) == shard_index - 1).
struct StudyGrid {
  std::vector<std::string> scenes;
  unsigned long first_seed = 1;
  long runs = 1;
  long shard_index = 1, shard_count = 1;          ///< 1 <= shard_index <= shard_count
  std::map<std::string, double> scene_overrides;  ///< generator parameters (scenes::makeScene)

  /// The trial seeds of this shard, ascending. Throws std::invalid_argument unless
  /// 1 <= shard_index <= shard_count.
  std::vector<unsigned long> seeds() const;
};

/// One problem of a study: the scene generated with the trial seed and its world.
struct StudyProblem {
  std::string scene_name;
  unsigned long seed = 0;
  scenes::Scene scene;
  std::shared_ptr<collision::World> world;  ///< scenes::buildWorld(scene), shared by every trial on it

  /// A fresh setup on this problem: the world as is, start and goal at rest.
  std::shared_ptr<KinoSetup> makeSetup(const SetupOptions& options = {}) const;
};

/// The problem `scene_name` generated with `seed` (and the generator overrides).
StudyProblem makeStudyProblem(const std::string& scene_name, unsigned long seed,
                              const std::map<std::string, double>& scene_overrides = {});

/// A problem on a scene that already exists (a loaded map or file); `seed` is the trial seed.
StudyProblem makeStudyProblem(scenes::Scene scene, unsigned long seed);

/// Every problem of the grid, scene by scene, each scene's seeds ascending. Built lazily: the
/// visitor sees one problem at a time.
void forEachProblem(const StudyGrid& grid, const std::function<void(const StudyProblem&)>& visit);

/// A planner configuration: its label and how it is built for a problem with a trial seed.
struct PlannerConfig {
  std::string label;
  std::function<::ompl::base::PlannerPtr(const ::ompl::control::SpaceInformationPtr&, unsigned long seed)> make;
};

/// The budget of one trial, measured from just before the setup: wall time, or the planning thread's
/// CPU time (a loaded machine then changes the results less). The planner's own budget (e.g.
/// deterministic mode's iteration limit) may end it sooner.
struct RunBudget {
  double time_s = 1.0;
  bool cpu_time = false;
};

/// How strictly a solution is judged. Every solution must be finite, within the dynamic limits,
/// collision-free (FCL, evaluation::TrajectoryValidator) and start at the start state; then
/// - goal region (the default; every planner): it ends inside the problem's goal region;
/// - exact ends (planners that promise the goal state): it ends at the goal state itself and the
///   solution path re-propagates (PathControl::check()).
enum class GoalCheck { goal_region, exact_ends };

/// The independent verdict on a setup's current solution, and its metrics.
struct SolutionScore {
  bool has_solution = false;  ///< a solution path the score could read as a trajectory
  bool exact = false;         ///< OMPL calls it exact
  bool validated = false;     ///< exact and passing the check above
  std::string message;        ///< why it failed the check ("" if it passed)
  core::PiecewiseTrajectory trajectory;
  evaluation::TrajectoryMetrics metrics;  ///< of `trajectory` (clearance in the planning world)
};

/// Scores the setup's current solution (our TrajectoryPath or a native planner's PathControl).
SolutionScore scoreSolution(const KinoSetup& setup, GoalCheck goal_check = GoalCheck::goal_region);

/// What a trial leaves: the problem, the configuration, the planner's status and the verdict.
struct TrialRecord {
  std::string scene;
  unsigned long seed = 0;
  std::string label;
  std::string problem_error;  ///< not "" : the start or goal is invalid and nothing ran
  ::ompl::base::PlannerStatus status = ::ompl::base::PlannerStatus::UNKNOWN;
  bool exact = false;
  bool validated = false;      ///< exact and passing the independent check (SolutionScore)
  std::string message;         ///< the independent check's message for an exact solution
  double cost_over_rho = 0.0;  ///< J/ρ of the validated solution (0 without one)
  double rho = 0.0;
  double solve_wall_s = 0.0;  ///< wall time from just before the setup to the end of solve()
  /// Every improvement the planner reported: (s since the setup began on the budget's clock, cost/ρ).
  std::vector<std::pair<double, double>> improvements;
};

/// A finished trial: its record, and the setup and planner for what is specific to the planner
/// (its statistics, its front-end trajectory). Drop them once read: they hold the search.
struct TrialRun {
  TrialRecord record;
  SolutionScore score;
  std::shared_ptr<KinoSetup> setup;
  ::ompl::base::PlannerPtr planner;
};

/// Runs `config` on `problem` within `budget`: a fresh setup, the planner built with the problem's
/// seed, setup() on the budget's clock, solve(), then the independent check (`goal_check`) and the
/// score. Throws std::invalid_argument for a configuration without a factory or whose factory builds
/// no planner, a budget <= 0 s, or a problem without a world.
TrialRun runTrial(const StudyProblem& problem, const PlannerConfig& config, const RunBudget& budget,
                  GoalCheck goal_check = GoalCheck::goal_region);

}  // namespace ompl_kino_ro::adapters
