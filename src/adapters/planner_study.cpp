#include "ompl_kino_ro/adapters/planner_study.h"

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/ScopedState.h>
#include <chrono>
#include <ctime>
#include <stdexcept>
#include <string>

#include "ompl_kino_ro/adapters/trajectory_path.h"
#include "ompl_kino_ro/adapters/triple_integrator_state_space.h"
#include "ompl_kino_ro/evaluation/trajectory_validator.h"
#include "ompl_kino_ro/scenes/scene_generators.h"

namespace ompl_kino_ro::adapters {

namespace ob = ::ompl::base;
namespace oc = ::ompl::control;

namespace {

// The calling thread's CPU time (s): the planners plan in the thread that calls solve().
double threadCpuSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

// The solution as the path OMPL holds and as a trajectory (empty if it is neither of our kinds).
std::pair<const oc::PathControl*, core::PiecewiseTrajectory> solutionTrajectory(const ob::PathPtr& path) {
  if (auto* tp = dynamic_cast<const TrajectoryPath*>(path.get())) return {tp, tp->trajectory()};
  if (auto* pc = dynamic_cast<const oc::PathControl*>(path.get())) return {pc, toTrajectory(*pc)};
  return {nullptr, {}};
}

}  // namespace

std::vector<unsigned long> StudyGrid::seeds() const {
  if (shard_count < 1 || shard_index < 1 || shard_index > shard_count)
    throw std::invalid_argument("StudyGrid: the shard must be i/n with 1 <= i <= n, got " +
                                std::to_string(shard_index) + "/" + std::to_string(shard_count));
  std::vector<unsigned long> out;
  for (long k = 0; k < runs; ++k)
    if (k % shard_count == shard_index - 1) out.push_back(first_seed + static_cast<unsigned long>(k));
  return out;
}

std::shared_ptr<KinoSetup> StudyProblem::makeSetup(const SetupOptions& options) const {
  return adapters::makeSetup(world, dynamics::KinoState::atRest(scene.start), dynamics::KinoState::atRest(scene.goal),
                             options);
}

StudyProblem makeStudyProblem(const std::string& scene_name, unsigned long seed,
                              const std::map<std::string, double>& scene_overrides) {
  StudyProblem p = makeStudyProblem(scenes::makeScene(scene_name, seed, scene_overrides), seed);
  p.scene_name = scene_name;
  return p;
}

StudyProblem makeStudyProblem(scenes::Scene scene, unsigned long seed) {
  StudyProblem p;
  p.scene_name = scene.name;
  p.seed = seed;
  p.world = scenes::buildWorld(scene);
  p.scene = std::move(scene);
  return p;
}

void forEachProblem(const StudyGrid& grid, const std::function<void(const StudyProblem&)>& visit) {
  const std::vector<unsigned long> seeds = grid.seeds();
  for (const std::string& scene : grid.scenes)
    for (const unsigned long seed : seeds) visit(makeStudyProblem(scene, seed, grid.scene_overrides));
}

SolutionScore scoreSolution(const KinoSetup& setup, GoalCheck goal_check) {
  SolutionScore score;
  const ob::ProblemDefinitionPtr& pdef = setup.getProblemDefinition();
  if (!pdef->hasSolution()) return score;
  const auto [path, traj] = solutionTrajectory(pdef->getSolutionPath());
  if (traj.empty()) return score;
  score.has_solution = true;
  score.exact = pdef->hasExactSolution();
  score.trajectory = traj;
  score.metrics = evaluation::computeMetrics(traj, setup.rho(), setup.world());
  if (!score.exact) return score;
  const evaluation::TrajectoryValidator validator(setup.world(), setup.limits());
  if (goal_check == GoalCheck::exact_ends) {
    // Limits, FCL at <= 1 ms / 1 mm, both end states; then OMPL's re-propagation of the path.
    const evaluation::ValidationReport report = validator.validate(traj, setup.startState(), setup.goalState());
    const bool path_ok = path->check();
    score.validated = report.valid && path_ok;
    score.message = report.valid && !path_ok ? "PathControl::check() failed (re-propagated states)" : report.message;
    return score;
  }
  // The trajectory, its start at the start state, its end inside the goal region.
  const evaluation::ValidationReport report = validator.validate(traj);
  ob::ScopedState<> end(setup.getStateSpace());
  const auto& last = traj.segments().back();
  fromKinoState(dynamics::stateAt(last, last.duration), end.get());
  const dynamics::KinoState s0 = dynamics::stateAt(traj.segments().front(), 0.0);
  const dynamics::KinoState& start = setup.startState();
  const bool starts = (s0.p - start.p).norm() < 1e-6 && (s0.v - start.v).norm() < 1e-6;
  const bool ends = pdef->getGoal()->isSatisfied(end.get());
  score.validated = report.valid && starts && ends;
  score.message = !report.valid ? report.message
                  : !starts     ? "does not start at the start state"
                  : !ends       ? "does not end in the goal region"
                                : "";
  return score;
}

TrialRun runTrial(const StudyProblem& problem, const PlannerConfig& config, const RunBudget& budget,
                  GoalCheck goal_check) {
  if (!config.make)
    throw std::invalid_argument("runTrial: planner configuration '" + config.label + "' has no factory");
  if (!(budget.time_s > 0.0)) throw std::invalid_argument("runTrial: the time budget must be > 0 s");
  if (!problem.world) throw std::invalid_argument("runTrial: the problem has no world");
  TrialRun out;
  TrialRecord& t = out.record;
  t.scene = problem.scene_name;
  t.seed = problem.seed;
  t.label = config.label;
  out.setup = problem.makeSetup();
  KinoSetup& ss = *out.setup;
  t.rho = ss.rho();
  out.planner = config.make(ss.getSpaceInformation(), problem.seed);
  if (!out.planner)
    throw std::invalid_argument("runTrial: planner configuration '" + config.label + "' built no planner");
  ss.setPlanner(out.planner);
  t.problem_error = ss.problemError();
  if (!t.problem_error.empty()) return out;

  const auto t0 = std::chrono::steady_clock::now();
  const auto wall_since_start = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  };
  ss.setup();  // outside the CPU-time budget, as solve(seconds) does outside the wall-time one
  const double c0 = threadCpuSeconds();
  const auto since_start = [&] { return budget.cpu_time ? threadCpuSeconds() - c0 : wall_since_start(); };
  const double rho = t.rho;
  ss.getProblemDefinition()->setIntermediateSolutionCallback(
      [&](const ob::Planner*, const std::vector<const ob::State*>&, const ob::Cost cost) {
        t.improvements.emplace_back(since_start(), cost.value() / rho);
      });
  t.status = budget.cpu_time ? ss.solve(ob::PlannerTerminationCondition([&] { return since_start() >= budget.time_s; }))
                             : ss.solve(budget.time_s);
  t.solve_wall_s = wall_since_start();
  ss.getProblemDefinition()->setIntermediateSolutionCallback({});  // it refers to this frame
  t.exact = t.status == ob::PlannerStatus::EXACT_SOLUTION;

  out.score = scoreSolution(ss, goal_check);
  if (t.exact) {
    t.validated = out.score.validated;
    t.message = out.score.message;
    t.cost_over_rho = out.score.metrics.cost_over_rho;
  }
  return out;
}

}  // namespace ompl_kino_ro::adapters
