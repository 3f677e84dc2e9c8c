// `ompl_kino_ro plan`: plans in a scene with kRRT* (regional optimization on unless --no-ro,
// optionally refined) or kinodynamic A* (--planner kastar) and writes DIR/result.json
// (docs/result-format.md).
#include <ompl/base/PlannerData.h>
#include <ompl/util/Console.h>
#include <cmath>
#include <cstdio>

#include "command.h"
#include "ompl_kino_ro/adapters/kino_setup.h"
#include "ompl_kino_ro/adapters/trajectory_path.h"
#include "ompl_kino_ro/evaluation/trajectory_metrics.h"
#include "ompl_kino_ro/optimization/clearance_options.h"
#include "ompl_kino_ro/planners/kino_rrt_star.h"
#include "ompl_kino_ro/planners/kinodynamic_astar.h"
#include "ompl_kino_ro/scenes/scene_io.h"
#include "plan_controls.h"
#include "result_json.h"

namespace ompl_kino_ro::cli {
namespace {

namespace ob = ::ompl::base;
using nlohmann::json;

Eigen::Vector3d positionArg(const Args& a, const std::string& key, const Eigen::Vector3d& fallback) {
  if (!a.has(key)) return fallback;
  const auto t = a.getTriple(key);
  return {t[0], t[1], t[2]};
}

/// The common part of every planner's result.json: status, trajectory and its metrics, the
/// planner data size; then writes DIR/result.json and prints the summary.
int writePlanResult(adapters::KinoSetup& ss, const ob::PlannerStatus status,
                    const std::shared_ptr<const collision::World>& world, json& result, json metrics,
                    const std::string& out) {
  switch (ob::PlannerStatus::StatusType(status)) {
    case ob::PlannerStatus::EXACT_SOLUTION:
      result["status"] = "exact";
      break;
    case ob::PlannerStatus::APPROXIMATE_SOLUTION:
      result["status"] = "approximate";
      break;
    case ob::PlannerStatus::INVALID_START:
      result["status"] = "invalid_start";
      break;
    case ob::PlannerStatus::INVALID_GOAL:
      result["status"] = "invalid_goal";
      break;
    default:
      result["status"] = "failed";
      break;
  }
  if (auto path = ss.trajectoryPath()) {
    const evaluation::TrajectoryMetrics m = evaluation::computeMetrics(path->trajectory(), ss.rho(), world);
    metrics.update(metricsToJson(m));
    result["trajectory"] = trajectoryToJson(path->trajectory());
    if (status == ob::PlannerStatus::APPROXIMATE_SOLUTION)
      result["goal_distance"] = ss.getProblemDefinition()->getSolutionDifference();
  }
  ob::PlannerData data(ss.getSpaceInformation());
  ss.getPlanner()->getPlannerData(data);
  metrics["tree_size"] = data.numVertices();
  result["metrics"] = metrics;
  writeResult(out, result);
  printMetrics(result);
  return 0;
}

/// Every parameter of a planner's table with its value, as text ("parameters" of result.json).
template <class Options>
json parametersToJson(const planners::ParameterTable<Options>& table, const Options& options) {
  json out = json::object();
  for (const auto& p : table.parameters()) out[p.name] = table.value(options, p.name);
  return out;
}

int runPlan(const Args& a) {
  const std::string out = a.require("out");
  const long seed = a.getInt("seed", 1);
  if (seed < 0) throw UsageError("--seed must be >= 0");
  const std::string planner_name = a.get("planner", "krrtstar");
  if (planner_name != "krrtstar" && planner_name != "kastar")
    throw UsageError("--planner: krrtstar or kastar (got '" + planner_name + "')");
  const bool kastar = planner_name == "kastar";
  const PlanBudget budget = planBudgetArgs(a);
  const double time_s = budget.time_s;
  if (kastar && budget.iterations > 0) throw UsageError("--iterations is available with --planner krrtstar only");
  const auto params = paramArgs(a);
  const Margin margin_arg = marginArg(a);
  const double margin = margin_arg.hard_m;
  const bool ro = !kastar && !a.has("no-ro"), refine = a.has("refine");
  if (kastar && refine) throw UsageError("--refine is available with --planner krrtstar only");
  if (margin_arg.automatic() && !refine)
    throw UsageError("--margin auto is pursued by the refiner's clearance step: give --refine as well");
  const auto assignments = assignmentsArg(a, "set");
  if (!a.has("verbose")) ::ompl::msg::setLogLevel(::ompl::msg::LOG_WARN);

  scenes::Scene scene;
  try {
    scene = scenes::loadOrGenerateScene(a.require("scene"), static_cast<unsigned long>(seed));
  } catch (const std::exception& e) {
    throw UsageError(e.what());
  }
  const Eigen::Vector3d start = positionArg(a, "start", scene.start), goal = positionArg(a, "goal", scene.goal);
  // Plans in the world whose robot radius is inflated by the margin; the metrics (min clearance)
  // are computed in the scene's own world, for the true robot radius.
  adapters::SetupOptions options;
  options.safety_margin_m = margin;
  auto ss = adapters::makeSetup(scene, dynamics::KinoState::atRest(start), dynamics::KinoState::atRest(goal), options);
  const std::shared_ptr<const collision::World> world = margin > 0.0 ? scenes::buildWorld(scene) : ss->world();

  json result = {{"planner", planner_name},
                 {"seed", seed},
                 {"scene", scene.name},
                 {"regional_optimization", ro},
                 {"refine", refine},
                 {"time_budget_s", budget.iterations > 0 ? json() : json(budget.time_s)},
                 {"iteration_budget", budget.iterations > 0 ? json(budget.iterations) : json()},
                 {"limits", limitsToJson(ss->limits())},
                 {"rho", ss->rho()},
                 {"safety_margin_m", margin},
                 {"clearance_target_m", margin_arg.soft_target_m},
                 {"robot_radius_m", scene.robot_radius},
                 {"start", vec3(start)},
                 {"goal", vec3(goal)}};
  const std::string problem = ss->problemError();
  if (!problem.empty()) {
    result["status"] = ss->startValid() ? "invalid_goal" : "invalid_start";
    result["message"] = problem;
    writeResult(out, result);
    throw UsageError("invalid problem: " + problem);
  }

  if (kastar) {
    auto astar = std::make_shared<planners::KinodynamicAstar>(ss->getSpaceInformation());
    applyAssignments(assignments, "set",
                     [&](const std::string& n, const std::string& v) { astar->setParameter(n, v); });
    result["parameters"] = parametersToJson(planners::kinodynamicAstarParameters(), astar->options());
    ss->setPlanner(astar);
    const ob::PlannerStatus status = ss->solve(time_s);
    const auto& st = astar->statistics();
    json metrics = {{"planning_time_s", st.solve_time_s},
                    {"planning_cpu_time_s", st.solve_cpu_time_s},
                    {"first_solution_time_s", st.first_solution_time_s >= 0 ? json(st.first_solution_time_s) : json()},
                    {"search_time_s", st.search_time_s},
                    {"validation_time_s", st.validation_time_s},
                    {"expansions", st.expansions},
                    {"generated", st.generated},
                    {"goal_shots", st.goal_shots},
                    {"converged", st.converged},
                    {"open_set_exhausted", st.exhausted},
                    {"interrupted", st.interrupted},
                    {"validated", st.validated}};
    if (!st.validation_message.empty()) result["validation_message"] = st.validation_message;
    return writePlanResult(*ss, status, world, result, metrics, out);
  }

  auto planner = std::make_shared<planners::KinoRRTstar>(ss->getSpaceInformation());
  planner->setRegionalOptimization(ro);
  planner->setRefine(refine);
  planner->setRefineClearance(margin_arg.soft_target_m);
  planner->setSeed(static_cast<unsigned long>(seed) + 1);  // 0 would mean "from OMPL's RNG"
  applyAssignments(assignments, "set",
                   [&](const std::string& n, const std::string& v) { planner->setParameter(n, v); });
  configurePlanner(*planner, budget, params);
  result["parameters"] = parametersToJson(planners::kinoRRTstarParameters(), planner->options());
  result["deterministic"] = planner->getDeterministic();
  result["regional_optimization"] = planner->getRegionalOptimization();  // --set / --param may change them
  result["refine"] = planner->getRefine();
  ss->setPlanner(planner);
  const ob::PlannerStatus status = ss->solve(terminationCondition(budget));
  const auto& st = planner->statistics();

  const auto timeOrNull = [](double t_s) { return t_s >= 0 ? json(t_s) : json(); };
  json metrics = {{"planning_time_s", st.solve_time_s},
                  {"first_solution_time_s", timeOrNull(st.first_solution_time_s)},
                  {"first_exact_solution_time_s", timeOrNull(st.first_exact_solution_time_s)},
                  {"finish_time_s", st.finish_time_s},
                  {"independent_checks", st.checks},
                  {"validation_time_s", st.validation_time_s},
                  {"ro_eligible", st.ro_eligible},
                  {"ro_calls", st.ro_calls},
                  {"ro_successes", st.ro_successes},
                  {"ro_goal_calls", st.ro_goal_calls},
                  {"ro_goal_successes", st.ro_goal_successes},
                  {"ro_nodes", st.ro_nodes},
                  {"ro_edges", st.ro_edges},
                  {"ro_path_edges", st.ro_path_edges},
                  {"ro_skipped_budget", st.ro_skipped_budget},
                  {"ro_time_s", st.ro_time_s},
                  {"iterations", st.iterations},
                  {"steer_calls_per_sample", st.steerCallsPerSample()},
                  {"guide_time_s", st.guide_time_s},
                  {"validated", st.validated}};
  if (planner->getRefine()) {
    metrics["refine_time_s"] = st.refine_time_s;
    metrics["refined"] = st.refined;
    metrics["refine_status"] = st.refine_status;
  }
  if (st.clearance.attempted) result["clearance_step"] = clearanceReportToJson(st.clearance, ss->rho());
  if (st.refined && ss->trajectoryPath())
    result["front_end_trajectory"] = trajectoryToJson(planner->frontEndTrajectory());
  if (!st.validation_message.empty()) result["validation_message"] = st.validation_message;
  return writePlanResult(*ss, status, world, result, metrics, out);
}

const Registrar kRegistrar{
    {"plan",
     "plan with kRRT* (+ regional optimization, --refine) or kinodynamic A* (--planner kastar) in a scene; "
     "writes DIR/result.json",
     "--scene NAME|FILE [options] --out DIR",
     {sceneOption(),
      {"seed", "N", "seed of the scene generator and of the planner (default 1)"},
      {"planner", "NAME", "the planner: krrtstar (default) or kastar"},
      {"no-ro", "", "turn regional optimization off"},
      {"refine", "", "post-process the solution with the back-end refiner"},
      {"start", "x,y,z", "start position at rest, m (default: the scene's start)"},
      {"goal", "x,y,z", "goal position at rest, m (default: the scene's goal)"},
      {"time", "SECONDS", "planning time budget, in (0, 3600] s (default 1; not with --iterations)"},
      {"iterations", "N", "deterministic mode: stop after N samples (krrtstar; bit-identical for a seed)"},
      {"param", "NAME=VALUE", "set one planner parameter (repeatable; ompl_kino_ro params --planner NAME)"},
      marginOption("safety margin: plan with the robot radius inflated by M; auto (with --refine): the refiner "
                   "keeps up to 0.15 m wherever the free space allows"),
      {"set", "name=value,...", "planner parameters by their OMPL names (ompl_kino_ro params --planner NAME)"},
      {"out", "DIR", "output folder; writes DIR/result.json (required)"},
      {"verbose", "", "print OMPL's informational messages"}},
     runPlan,
     "Exit status 0 when the planner ran (its outcome is result.json's status), 2 for a usage error or an "
     "invalid problem."}};

}  // namespace
}  // namespace ompl_kino_ro::cli
